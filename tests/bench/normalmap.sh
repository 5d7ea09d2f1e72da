#!/usr/bin/env bash
# meshtex-normalmap (image-only mode) in two parts.
# Kernel (meshtex-bench-normalmap, tests/bench/normalmap_peers.cpp): speed
# per filter and output depth at each size on one and two threads, angular
# error against analytic plane waves per filter and depth, and NVTT 2.0's
# conversion in process (when the build found libnvtt-dev), one thread
# each, medians of 3 runs.
# Whole process: the wave of wavelength 16 as a 16-bit grey PNG (height
# range 16), converted by meshtex-normalmap --threads 1 (PNG out, 8 bits)
# and by NVTT's nvcompress (Debian libnvtt-bin; single-threaded, its
# library links no thread library) like for like, `nvcompress -tonormal
# -rgb -nomips` (uncompressed RGBA DDS, no mip chain), and with its default
# `nvcompress -tonormal` (BC1 and a full mip chain: more work, a quarter of
# the bytes, not the same output; for reference only). Medians of RUNS
# process runs at every size; output sizes beside. Then each filter and
# depth as a whole process at the first size (PNG for 8 and 16 bits, EXR
# for 32): seconds and output size, beside the kernel's error for the
# same filter and depth. Every ratio is the peer's time over meshtex's
# (above 1: meshtex faster). Prints Markdown.
# Usage: tests/bench/normalmap.sh [BUILD_DIR] [RUNS] [SIZES...]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
shift 2 2>/dev/null || shift $#
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(1024 4096 8192)
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "## Kernel"
echo
"$bin/meshtex-bench-normalmap" "${sizes[@]}"
echo

nvcompress=$(command -v nvcompress || true)
median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }
# seconds COMMAND...: median wall seconds of RUNS runs.
seconds() {
  local times=()
  for _ in $(seq "$runs"); do
    local start end
    start=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    end=$(date +%s.%N)
    times+=("$(echo "$end - $start" | bc -l)")
  done
  printf '%s\n' "${times[@]}" | median
}

echo "## Whole process"
echo
[[ -n $nvcompress ]] || echo "nvcompress not on PATH (Debian libnvtt-bin): its rows skipped."
echo "16-bit grey PNG of the wave (wavelength 16) in; medians of $runs runs; one thread each."
echo
echo "| size | tool | seconds | output | output MB | ratio (peer / meshtex) |"
echo "|---|---|---|---|---|---|"
for n in "${sizes[@]}"; do
  "$bin/meshtex-bench-normalmap" --write-height "$n" 16 "$work/h.png"
  ours=$(seconds "$bin/meshtex-normalmap" -q --threads 1 "$work/h.png" --height-range 16 -o "$work/m.png")
  printf '| %d | meshtex-normalmap --threads 1 | %.3f | PNG RGB 8-bit | %.2f | 1.00 |\n' "$n" "$ours" \
    "$(echo "$(stat -c %s "$work/m.png") / 1000000" | bc -l)"
  if [[ -n $nvcompress ]]; then
    t=$(seconds "$nvcompress" -tonormal -rgb -nomips "$work/h.png" "$work/n.dds")
    printf '| %d | nvcompress -tonormal -rgb -nomips (like for like) | %.3f | DDS RGBA 8-bit | %.2f | %.2f |\n' "$n" "$t" \
      "$(echo "$(stat -c %s "$work/n.dds") / 1000000" | bc -l)" "$(echo "$t / $ours" | bc -l)"
    t=$(seconds "$nvcompress" -tonormal "$work/h.png" "$work/d.dds")
    printf '| %d | nvcompress -tonormal (default: BC1 + mips; not the same output) | %.3f | DDS BC1, mips | %.2f | %.2f |\n' \
      "$n" "$t" "$(echo "$(stat -c %s "$work/d.dds") / 1000000" | bc -l)" "$(echo "$t / $ours" | bc -l)"
  fi
done

n=${sizes[0]}
echo
echo "### Filters and depths, whole process at ${n}x${n} (one thread; error from the kernel's table at wavelength 16)"
echo
echo "| filter | output bits | seconds | output | output kB |"
echo "|---|---|---|---|---|"
"$bin/meshtex-bench-normalmap" --write-height "$n" 16 "$work/h.png"
for filter in central4 central scharr sobel forward; do
  for bits in 8 16 32; do
    out=$work/m.png format=PNG
    [[ $bits == 32 ]] && out=$work/m.exr format=EXR
    t=$(seconds "$bin/meshtex-normalmap" -q --threads 1 "$work/h.png" --height-range 16 --filter "$filter" \
      --bits "$bits" -o "$out")
    printf '| %s | %d | %.3f | %s | %d |\n' "$filter" "$bits" "$t" "$format" "$(( $(stat -c %s "$out") / 1000 ))"
  done
done
