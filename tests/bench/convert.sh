#!/usr/bin/env bash
# Conversion throughput of meshtex-convert against assimp and the Draco tools
# on the same generated files, in one run (these machines are shared and
# noisy: compare the ratios, not the absolute times). Prints a Markdown table
# of medians over RUNS runs: seconds, MB/s of the input, million triangles/s
# and peak memory.
# Usage: tests/bench/convert.sh [BUILD_DIR] [GRID_N] [RUNS]
set -euo pipefail
build=${1:-build}
n=${2:-1000}
runs=${3:-3}
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
triangles=$((2 * n * n))
"$bin/meshtex-bench-grid" "$n" "$work/grid.obj"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.ply"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.drc"

# median_run NAME INPUT COMMAND...: prints one table row.
median_run() {
  local name=$1 input=$2; shift 2
  local times=() mems=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >/dev/null 2>"$work/err.txt" ||
      { echo "| $name | failed: $(head -c 200 "$work/err.txt") |"; return; }
    read -r t m < "$work/time.txt"
    times+=("$t"); mems+=("$m")
  done
  local t m mb
  t=$(printf '%s\n' "${times[@]}" | sort -g | sed -n "$(( (runs + 1) / 2 ))p")
  m=$(printf '%s\n' "${mems[@]}" | sort -g | sed -n "$(( (runs + 1) / 2 ))p")
  mb=$(stat -c %s "$input")
  awk -v name="$name" -v t="$t" -v m="$m" -v mb="$mb" -v tri="$triangles" 'BEGIN {
    if (t < 0.005) t = 0.005
    printf "| %s | %.2f | %.0f | %.2f | %.0f |\n", name, t, mb / 1e6 / t, tri / 1e6 / t, m / 1024 }'
}

echo "Input: ${triangles} triangles with UVs; OBJ $(($(stat -c %s "$work/grid.obj") / 1000000)) MB," \
     "PLY $(($(stat -c %s "$work/grid.ply") / 1000000)) MB, DRC $(($(stat -c %s "$work/grid.drc") / 1000)) kB; median of $runs runs"
echo
echo "| conversion | seconds | input MB/s | Mtri/s | peak MiB |"
echo "|---|---|---|---|---|"
median_run "meshtex-convert OBJ -> PLY" "$work/grid.obj" "$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/m.ply"
command -v assimp >/dev/null &&
  median_run "assimp export OBJ -> PLY" "$work/grid.obj" assimp export "$work/grid.obj" "$work/a.ply"
median_run "meshtex-convert OBJ -> DRC" "$work/grid.obj" "$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/m.drc" --measure-error never
command -v draco_encoder >/dev/null &&
  median_run "draco_encoder OBJ -> DRC" "$work/grid.obj" draco_encoder -i "$work/grid.obj" -o "$work/d.drc"
median_run "meshtex-convert DRC -> OBJ" "$work/grid.drc" "$bin/meshtex-convert" -q "$work/grid.drc" -o "$work/m.obj"
command -v draco_decoder >/dev/null &&
  median_run "draco_decoder DRC -> OBJ" "$work/grid.drc" draco_decoder -i "$work/grid.drc" -o "$work/d.obj"
median_run "meshtex-convert PLY -> OBJ" "$work/grid.ply" "$bin/meshtex-convert" -q "$work/grid.ply" -o "$work/m2.obj"
command -v assimp >/dev/null &&
  median_run "assimp export PLY -> OBJ" "$work/grid.ply" assimp export "$work/grid.ply" "$work/a.obj"
median_run "meshtex-convert PLY -> DRC" "$work/grid.ply" "$bin/meshtex-convert" -q "$work/grid.ply" -o "$work/m2.drc" --measure-error never
median_run "meshtex-info OBJ (read + analyse)" "$work/grid.obj" "$bin/meshtex-info" "$work/grid.obj"
