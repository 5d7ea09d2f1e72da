#!/usr/bin/env bash
# Threads where they help: each program's stages with --threads 1 and
# --threads 2, from the per-stage wall_seconds and cpu_seconds (process CPU
# time, every thread) of its --report. Programs: meshtex-bake (spot at
# 1024, 4 x 4 samples), meshtex-render (spot at 2048, 4 x 4 samples),
# meshtex-check (a million-triangle grid as binary PLY), meshtex-normalmap
# (a 4096 x 4096 16-bit height PNG to an 8-bit PNG and to a float EXR, and
# over spot's UVs),
# meshtex-convert (the grid OBJ to PLY, PLY to OBJ, PLY to GLB with the
# error measured). Every output is compared between the two thread counts:
# they must be the same bytes. Rows for stages that take under 0.05 s are
# left out. Medians of RUNS runs; prints Markdown. On a machine shared with
# other work the walls only bound the speed-up from below: CPU 2T near
# twice wall 2T is what says both cores worked. Takes about four minutes
# on 2 cores.
# Usage: tests/bench/threads.sh [BUILD_DIR] [RUNS]   (default build 3)
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
spot=$data/meshes/spot_triangulated.obj
if [[ ! -f $spot ]]; then
  echo "$spot not found: threads benchmark skipped (set MESHTEX_SHARED_DATA)."
  exit 0
fi
for tool in meshtex-bench-grid meshtex-bench-png; do
  if [[ ! -x $bin/$tool ]]; then
    echo "$bin/$tool not built (configure with -DMESHTEX_BENCHMARKS=ON): threads benchmark skipped."
    exit 0
  fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

echo "## Threads: 1 against 2, $(date -u +%Y-%m-%d), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
"$bin/meshtex-atlas" -q "$spot" --replace -o spot.ply
"$bin/meshtex-bench-grid" 708 grid.obj >/dev/null
"$bin/meshtex-convert" -q grid.obj -o grid.ply
"$bin/meshtex-bench-png" 4096 1 --write-height height.png >/dev/null

echo "| program | input | stage | wall 1T (s) | wall 2T (s) | speed-up | CPU 2T (s) |"
echo "|---|---|---|---|---|---|---|"
# measure LABEL INPUT OUTPUT PROGRAM ARGS...: runs the program $runs times
# with --threads 1 and 2 (output OUTPUT, report beside it), prints a row per
# stage, and says whether the outputs of the two thread counts differ.
measure() {
  local label=$1 input=$2 output=$3
  shift 3
  for threads in 1 2; do
    for run in $(seq "$runs"); do
      "$@" --threads "$threads" -o "$threads.$output" --report "r$threads.$run.json" -q >/dev/null ||
        { echo "failed: $* --threads $threads" >&2; exit 1; }
    done
  done
  python3 - "$label" "$input" "$runs" <<'PYTHON'
import json, statistics, sys
label, input, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
def stages(threads):
    reports = [json.load(open(f"r{threads}.{run}.json"))["stages"] for run in range(1, runs + 1)]
    return {name: (statistics.median(r[name]["wall_seconds"] for r in reports),
                   statistics.median(r[name]["cpu_seconds"] for r in reports)) for name in reports[0]}
one, two = stages(1), stages(2)
for name, (wall1, _) in one.items():
    wall2, cpu2 = two[name]
    if max(wall1, wall2) < 0.05:
        continue
    print(f"| {label} | {input} | {name} | {wall1:.3f} | {wall2:.3f} | {wall1 / wall2:.2f}x | {cpu2:.3f} |")
PYTHON
  cmp -s "1.$output" "2.$output" || echo "| $label | $input | OUTPUT DIFFERS between 1 and 2 threads | | | | |"
}

measure meshtex-bake "spot, 1024, 4x4" bake.png "$bin/meshtex-bake" spot.ply --size 1024 --samples 4
measure meshtex-render "spot, 2048, 4x4" render.png "$bin/meshtex-render" spot.ply --size 2048 --samples 4
measure meshtex-check "grid, 1M triangles (PLY)" check.txt "$bin/meshtex-check" grid.ply
measure meshtex-normalmap "4096² 16-bit PNG" normal.png "$bin/meshtex-normalmap" height.png
measure meshtex-normalmap "4096² 16-bit PNG to 32-bit EXR" normal.exr "$bin/meshtex-normalmap" height.png --bits 32
measure meshtex-normalmap "spot, 4096² height" mesh-normal.png "$bin/meshtex-normalmap" height.png --mesh spot.ply
measure meshtex-convert "grid OBJ to PLY" grid.ply "$bin/meshtex-convert" grid.obj
measure meshtex-convert "grid PLY to OBJ" grid.obj "$bin/meshtex-convert" grid.ply
measure meshtex-convert "grid PLY to GLB" grid.glb "$bin/meshtex-convert" grid.ply
