#!/usr/bin/env bash
# meshtex-check on a generated mesh of about a million triangles with UVs
# and normals, all default rules (the UV overlap raster test at 1024
# included), on one thread and on all: the check stage's own time (from
# --report) and the whole process, beside the Khronos glTF-Validator (npm
# gltf-validator, the reference implementation compiled from Dart to
# JavaScript, run by Node.js) validating the same mesh as GLB, where npm can
# install it. Medians of RUNS runs; compare ratios, not absolute times.
# Usage: tests/bench/check.sh [BUILD_DIR] [GRID_N] [RUNS]
set -euo pipefail
build=${1:-build}
n=${2:-708}
runs=${3:-5}
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/meshtex-bench-grid" "$n" "$work/grid.obj"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.ply"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.glb"
triangles=$((2 * n * n))

median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }

# check_row LABEL ARGS...: median stage and process seconds of meshtex-check.
check_row() {
  local label=$1; shift
  local stage=() cpu=() total=()
  for _ in $(seq "$runs"); do
    local start end
    start=$(date +%s.%N)
    "$bin/meshtex-check" -q "$@" --report "$work/r.json" -o "$work/out.txt" || [ $? -eq 1 ]
    end=$(date +%s.%N)
    stage+=("$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stages']['check']['wall_seconds'])" "$work/r.json")")
    cpu+=("$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stages']['check']['cpu_seconds'])" "$work/r.json")")
    total+=("$(echo "$end - $start" | bc -l)")
  done
  local s c t
  s=$(printf '%s\n' "${stage[@]}" | median)
  c=$(printf '%s\n' "${cpu[@]}" | median)
  t=$(printf '%s\n' "${total[@]}" | median)
  printf '| %s | %.3f | %.3f | %.3f | %.2f |\n' "$label" "$s" "$c" "$t" "$(echo "$triangles / 1000000 / $s" | bc -l)"
}

echo "Input: $triangles triangles with UVs and normals (PLY $(($(stat -c %s "$work/grid.ply") / 1000000)) MB); median of $runs runs"
echo
echo "| run | check stage s | stage CPU s | whole process s | Mtri/s (stage) |"
echo "|---|---|---|---|---|"
check_row "meshtex-check, 1 thread" --threads 1 "$work/grid.ply"
check_row "meshtex-check, all threads" "$work/grid.ply"
check_row "meshtex-check, 1 thread, GLB" --threads 1 "$work/grid.glb"
check_row "meshtex-check, 1 thread, no UV_OVERLAP" --threads 1 --ignore UV_OVERLAP "$work/grid.ply"
startups=()
for _ in $(seq "$runs"); do
  start=$(date +%s.%N); "$bin/meshtex-check" --version >/dev/null; end=$(date +%s.%N)
  startups+=("$(echo "$end - $start" | bc -l)")
done
printf '| meshtex-check --version (start-up only) | | %.3f | | |\n' \
  "$(printf '%s\n' "${startups[@]}" | median)"

# The glTF-Validator on the same GLB, where Node.js and the registry are there.
if command -v npm >/dev/null && (cd "$work" && npm install --no-save --silent gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1); then
  cat > "$work/validate.mjs" <<'JS'
import fs from "fs";
import validator from "gltf-validator";
const bytes = new Uint8Array(fs.readFileSync(process.argv[2]));
const start = process.hrtime.bigint();
const report = await validator.validateBytes(bytes, {maxIssues: 1000});
const seconds = Number(process.hrtime.bigint() - start) / 1e9;
console.log(seconds, report.issues.numErrors, report.issues.numWarnings);
JS
  times=() totals=()
  for _ in $(seq "$runs"); do
    start=$(date +%s.%N)
    read -r t _ _ < <(cd "$work" && node validate.mjs grid.glb)
    end=$(date +%s.%N)
    times+=("$t"); totals+=("$(echo "$end - $start" | bc -l)")
  done
  s=$(printf '%s\n' "${times[@]}" | median)
  t=$(printf '%s\n' "${totals[@]}" | median)
  printf '| glTF-Validator 2.0.0-dev.3.10 (Node.js), GLB | %.3f | | %.3f | %.2f |\n' "$s" "$t" \
    "$(echo "$triangles / 1000000 / $s" | bc -l)"
else
  echo "(glTF-Validator not run: npm could not install gltf-validator)"
fi
