#!/usr/bin/env bash
# Image I/O: meshtex's PNG codec at every --png-level beside OpenImageIO's
# PNG (meshtex-bench-png, in process), then whole processes on one
# 4096 x 4096 16-bit height PNG: meshtex-normalmap to an 8-bit PNG (all
# cores and one thread) against NVTT 2.0's `nvcompress -tonormal` (Debian
# libnvtt-bin; one thread, it has no option for more), both as nvcompress
# runs by default (BC1 with mipmaps) and like for like (-rgb -nomips: one
# uncompressed level), with output sizes beside OpenImageIO's default PNG of
# the same map; last, whether OpenImageIO's threads speed up its TIFF and
# EXR writers. Ratios are peer time over meshtex time. Medians of RUNS runs;
# prints Markdown. Takes about three minutes on 2 cores.
# Usage: tests/bench/png.sh [BUILD_DIR] [SIZE] [RUNS]   (default build 4096 5)
set -euo pipefail
build=${1:-build}
size=${2:-4096}
runs=${3:-5}
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

echo "## Image I/O, $(date -u +%Y-%m-%d), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo
"$bin/meshtex-bench-png" "$size" "$runs" --write-height height.png
echo

# wall and CPU (user + system) seconds of one run of a command, as "W C".
run_once() {
  /usr/bin/time -f "%e %U %S" -o t.txt "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
  awk '{printf "%s %.2f\n", $1, $2 + $3}' t.txt
}
# median_of COMMAND...: "W C", the medians over $runs runs.
median_of() {
  for _ in $(seq "$runs"); do run_once "$@"; done >runs.txt
  echo "$(cut -d' ' -f1 runs.txt | sort -g | sed -n "$(((runs + 1) / 2))p") $(cut -d' ' -f2 runs.txt | sort -g | sed -n "$(((runs + 1) / 2))p")"
}
size_mb() { awk -v b="$(stat -c %s "$1")" 'BEGIN {printf "%.2f", b / 1e6}'; }

echo "### Whole process: $size x $size 16-bit height PNG to a normal map, median of $runs"
echo
read -r ours_wall ours_cpu < <(median_of "$bin/meshtex-normalmap" height.png -o ours.png)
read -r one_wall one_cpu < <(median_of "$bin/meshtex-normalmap" height.png --threads 1 -o ours1.png)
oiiotool ours.png -o oiio.png   # OpenImageIO's default PNG of the same map
echo "| program | output | size (MB) | wall (s) | CPU (s) | peer wall / meshtex wall |"
echo "|---|---|---|---|---|---|"
echo "| meshtex-normalmap | 8-bit PNG, --png-level 2 | $(size_mb ours.png) | $ours_wall | $ours_cpu | |"
same=$(cmp -s ours.png ours1.png && echo "the same bytes" || echo "DIFFERENT BYTES")
echo "| meshtex-normalmap --threads 1 | $same | $(size_mb ours1.png) | $one_wall | $one_cpu | |"
echo "| (OpenImageIO's default PNG of it) | 8-bit PNG, libpng level 6 | $(size_mb oiio.png) | | | |"
if command -v nvcompress >/dev/null; then
  read -r nv_wall nv_cpu < <(median_of nvcompress -tonormal height.png nv.dds)
  read -r nvr_wall nvr_cpu < <(median_of nvcompress -tonormal -rgb -nomips height.png nvrgb.dds)
  ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", a / b}'; }
  echo "| nvcompress -tonormal | BC1 DDS with mipmaps | $(size_mb nv.dds) | $nv_wall | $nv_cpu | $(ratio "$nv_wall" "$ours_wall") (one thread: $(ratio "$nv_wall" "$one_wall")) |"
  echo "| nvcompress -tonormal -rgb -nomips | 8-bit BGRA DDS | $(size_mb nvrgb.dds) | $nvr_wall | $nvr_cpu | $(ratio "$nvr_wall" "$ours_wall") (one thread: $(ratio "$nvr_wall" "$one_wall")) |"
else
  echo
  echo "nvcompress not installed (Debian libnvtt-bin; scripts/install-deps): no peer rows."
fi
echo

echo "### OpenImageIO's TIFF and EXR writers with 1 and 2 threads (oiiotool --threads), median of $runs"
echo
"$bin/meshtex-normalmap" height.png -o map.tif
"$bin/meshtex-normalmap" height.png -o map.exr
echo "| output | size (MB) | 1 thread: wall (s) | CPU (s) | 2 threads: wall (s) | CPU (s) |"
echo "|---|---|---|---|---|---|"
for f in map.tif map.exr; do
  read -r w1 c1 < <(median_of oiiotool --threads 1 "$f" -o "copy.${f##*.}")
  read -r w2 c2 < <(median_of oiiotool --threads 2 "$f" -o "copy.${f##*.}")
  echo "| ${f##*.} ($(oiiotool --info "$f" | sed 's/.*channel, //')) | $(size_mb "$f") | $w1 | $c1 | $w2 | $c2 |"
done
