#!/usr/bin/env bash
# Conversion throughput of meshtex-convert against assimp and the Draco tools
# on the same generated grid (meshtex-bench-grid: positions, UVs and normals
# shared by index), in one run (these machines are shared and noisy: compare
# the ratios, not the absolute times). Prints Markdown tables of medians over
# RUNS runs: seconds, MB/s of the input, million triangles/s, peak memory,
# output size, and the peer's time over meshtex's (above 1: meshtex faster).
#
# Like for like:
#   PLY: assimp writes binary PLY with the same vertices only when told:
#     `assimp export IN OUT.ply -fplyb -jiv` (binary, join identical
#     vertices); without -jiv it writes one vertex per corner. assimp writes
#     float properties, meshtex double ones: the sizes column shows it.
#   DRC: meshtex-convert links the same libdraco that draco_encoder and
#     draco_decoder are built from, with the same defaults (position 11, UV
#     10 and normal 8 bits, level 7), so these rows compare the OBJ parsing
#     and writing around the one codec, not two codecs. The error column is
#     the same measure for both outputs: meshtex-diff's Hausdorff distance to
#     the input, over the bounding-box diagonal (meshtex-convert's own
#     --measure-error is off while timing).
# Then the speed against error of the Draco position bits (both encoders at
# -qp / --draco-position-bits B): size, seconds and measured error.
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
have_assimp=$(command -v assimp || true)
have_draco=$(command -v draco_encoder || true)
[[ -n $have_assimp ]] || echo "assimp not on PATH (Debian assimp-utils): its rows skipped."
[[ -n $have_draco ]] || echo "draco_encoder not on PATH (Debian draco): its rows skipped."

median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }

# timed NAME INPUT OUTPUT COMMAND...: median seconds and peak KiB of RUNS
# runs into $work/last ("seconds kib"), or "failed".
timed() {
  local input=$1 output=$2; shift 2
  local times=() mems=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >/dev/null 2>"$work/err.txt" ||
      { echo "failed: $(head -c 200 "$work/err.txt")" > "$work/last"; return; }
    read -r t m < "$work/time.txt"
    times+=("$t"); mems+=("$m")
  done
  echo "$(printf '%s\n' "${times[@]}" | median) $(printf '%s\n' "${mems[@]}" | median)" > "$work/last"
}

# error OUTPUT: Hausdorff distance of OUTPUT to the grid / bbox diagonal.
error() {
  "$bin/meshtex-diff" -q "$work/grid.obj" "$1" --report "$work/diff.json" >/dev/null 2>&1 || true
  python3 -c "import json,sys; d=json.load(open(sys.argv[1]))['diff']; print('%.3g' % (d['hausdorff'] / d['diagonal']))" \
    "$work/diff.json"
}

# row NAME INPUT OUTPUT REFERENCE_SECONDS ERROR: one table row from $work/last.
row() {
  local name=$1 input=$2 output=$3 reference=$4 err=$5
  if [[ $(cat "$work/last") == failed* ]]; then echo "| $name | $(cat "$work/last") |||||||"; return; fi
  read -r t m < "$work/last"
  awk -v name="$name" -v t="$t" -v m="$m" -v mb="$(stat -c %s "$input")" -v out="$(stat -c %s "$output")" \
      -v tri="$triangles" -v ref="$reference" -v err="$err" 'BEGIN {
    if (t < 0.005) t = 0.005
    r = ref == "" ? "1.00" : sprintf("%.2f", t / ref)
    printf "| %s | %.2f | %.0f | %.2f | %.0f | %.2f | %s | %s |\n", name, t, mb / 1e6 / t, tri / 1e6 / t,
      m / 1024, out / 1e6, r, err }'
}

# pair LABEL INPUT EXT ERRORS MESHTEX_ARGS -- PEER_NAME PEER_COMMAND (with OUT for the output)
pair() {
  local label=$1 input=$2 ext=$3 errors=$4; shift 4
  local ours=() peer_name peer=()
  while [[ $1 != -- ]]; do ours+=("$1"); shift; done
  shift; peer_name=$1; shift
  timed "$input" "$work/m.$ext" "$bin/meshtex-convert" -q "$input" -o "$work/m.$ext" "${ours[@]}"
  local reference err=""
  reference=$(cut -d' ' -f1 < "$work/last")
  [[ $errors == yes ]] && err=$(error "$work/m.$ext")
  row "meshtex-convert $label" "$input" "$work/m.$ext" "" "$err"
  [[ -n $peer_name ]] || return 0
  local command=()
  for word in "$@"; do command+=("${word//OUT/$work/p.$ext}"); done
  timed "$input" "$work/p.$ext" "${command[@]}"
  [[ $errors == yes ]] && err=$(error "$work/p.$ext")
  row "$peer_name $label" "$input" "$work/p.$ext" "$reference" "$err"
}

echo "Input: ${triangles} triangles with UVs and normals; OBJ $(($(stat -c %s "$work/grid.obj") / 1000000)) MB," \
     "PLY $(($(stat -c %s "$work/grid.ply") / 1000000)) MB, DRC $(($(stat -c %s "$work/grid.drc") / 1000)) kB; median of $runs runs." \
     "ratio = peer seconds / meshtex seconds; error = Hausdorff distance to the input / bbox diagonal (DRC only)."
echo
echo "| conversion | seconds | input MB/s | Mtri/s | peak MiB | output MB | ratio (peer / meshtex) | error |"
echo "|---|---|---|---|---|---|---|---|"
pair "OBJ -> PLY" "$work/grid.obj" ply no -- "${have_assimp:+assimp export -fplyb -jiv}" \
  assimp export "$work/grid.obj" OUT -fplyb -jiv
pair "PLY -> OBJ" "$work/grid.ply" obj no -- "${have_assimp:+assimp export -jiv}" \
  assimp export "$work/grid.ply" OUT -jiv
pair "OBJ -> DRC" "$work/grid.obj" drc yes --measure-error never -- "${have_draco:+draco_encoder (same libdraco)}" \
  draco_encoder -i "$work/grid.obj" -o OUT
pair "DRC -> OBJ" "$work/grid.drc" obj no -- "${have_draco:+draco_decoder (same libdraco)}" \
  draco_decoder -i "$work/grid.drc" -o OUT
pair "PLY -> DRC" "$work/grid.ply" drc yes --measure-error never -- ""
timed "$work/grid.obj" "$work/grid.obj" "$bin/meshtex-info" "$work/grid.obj"
row "meshtex-info OBJ (read + analyse)" "$work/grid.obj" "$work/grid.obj" "" ""

echo
echo "### Draco position bits: size and error against time (OBJ -> DRC)"
echo
echo "| position bits | tool | seconds | output kB | error |"
echo "|---|---|---|---|---|"
for bits in 8 10 11 12 14 16; do
  timed "$work/grid.obj" "$work/m.drc" "$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/m.drc" \
    --measure-error never --draco-position-bits "$bits"
  echo "| $bits | meshtex-convert | $(cut -d' ' -f1 < "$work/last") | $(($(stat -c %s "$work/m.drc") / 1000)) | $(error "$work/m.drc") |"
  if [[ -n $have_draco ]]; then
    timed "$work/grid.obj" "$work/p.drc" draco_encoder -i "$work/grid.obj" -o "$work/p.drc" -qp "$bits"
    echo "| $bits | draco_encoder | $(cut -d' ' -f1 < "$work/last") | $(($(stat -c %s "$work/p.drc") / 1000)) | $(error "$work/p.drc") |"
  fi
done
