#!/usr/bin/env bash
# meshtex-check on a generated mesh of about a million triangles with UVs
# and normals (meshtex-bench-grid writes the surface's exact normals, shared
# by index), all default rules (the UV overlap raster test at 1024
# included), on one thread and on all: the check stage's own time (from
# --report) and the whole process, beside the Khronos glTF-Validator
# (gltf-validator 2.0.0-dev.3.10, the reference implementation compiled from
# Dart to JavaScript, run by Node.js) validating the same mesh as GLB: its
# validateBytes call (kernel) and its whole Node process. The validator is
# taken from .oracle/ (scripts/install-deps) or installed by npm into the
# work directory; without either its rows are skipped with a message.
# The two check different things (the validator: the glTF container and its
# accessors; meshtex-check: the mesh's geometry, UVs and normals), so both
# tools' findings are printed after the table. ratio = validator seconds /
# meshtex-check seconds on one thread and the GLB (above 1: meshtex faster).
# Medians of RUNS runs; compare ratios, not absolute times.
# Usage: tests/bench/check.sh [BUILD_DIR] [GRID_N] [RUNS]
set -euo pipefail
build=${1:-build}
n=${2:-708}
runs=${3:-5}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/meshtex-bench-grid" "$n" "$work/grid.obj"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.ply"
"$bin/meshtex-convert" -q "$work/grid.obj" -o "$work/grid.glb"
triangles=$((2 * n * n))
normals=$(grep -c '^vn ' "$work/grid.obj" || true)

median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }
stage() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stages']['check'][sys.argv[2]])" "$work/r.json" "$1"; }

# check_row LABEL ARGS...: median stage and process seconds of meshtex-check.
check_row() {
  local label=$1; shift
  local stages=() cpu=() total=()
  for _ in $(seq "$runs"); do
    local start end
    start=$(date +%s.%N)
    "$bin/meshtex-check" -q "$@" --report "$work/r.json" -o "$work/out.txt" || [ $? -eq 1 ]
    end=$(date +%s.%N)
    stages+=("$(stage wall_seconds)")
    cpu+=("$(stage cpu_seconds)")
    total+=("$(echo "$end - $start" | bc -l)")
  done
  stage_s=$(printf '%s\n' "${stages[@]}" | median)
  whole_s=$(printf '%s\n' "${total[@]}" | median)
  printf '| %s | %.3f | %.3f | %.3f | %.2f | |\n' "$label" "$stage_s" "$(printf '%s\n' "${cpu[@]}" | median)" \
    "$whole_s" "$(echo "$triangles / 1000000 / $stage_s" | bc -l)"
}

echo "Input: $triangles triangles with UVs and $normals normals (PLY $(($(stat -c %s "$work/grid.ply") / 1000000)) MB," \
     "GLB $(($(stat -c %s "$work/grid.glb") / 1000000)) MB); median of $runs runs"
echo
echo "| run | check stage s | stage CPU s | whole process s | Mtri/s (stage) | ratio (validator / meshtex) |"
echo "|---|---|---|---|---|---|"
check_row "meshtex-check, 1 thread" --threads 1 "$work/grid.ply"
check_row "meshtex-check, all threads" "$work/grid.ply"
check_row "meshtex-check, 1 thread, no UV_OVERLAP" --threads 1 --ignore UV_OVERLAP "$work/grid.ply"
check_row "meshtex-check, 1 thread, GLB" --threads 1 "$work/grid.glb"
ours_stage=$stage_s ours_whole=$whole_s
cp "$work/out.txt" "$work/meshtex-findings.txt"
startups=()
for _ in $(seq "$runs"); do
  start=$(date +%s.%N); "$bin/meshtex-check" --version >/dev/null; end=$(date +%s.%N)
  startups+=("$(echo "$end - $start" | bc -l)")
done
printf '| meshtex-check --version (start-up only) | | | %.3f | | |\n' "$(printf '%s\n' "${startups[@]}" | median)"

# The glTF-Validator on the same GLB, where Node.js and the package are there.
modules=""
if [[ -f $source_dir/.oracle/node_modules/gltf-validator/package.json ]]; then
  modules=$source_dir/.oracle/node_modules
elif command -v npm >/dev/null &&
     (cd "$work" && npm install --no-save --silent gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1); then
  modules=$work/node_modules
fi
if [[ -n $modules ]] && command -v node >/dev/null; then
  cat > "$work/validate.cjs" <<'JS'
const fs = require("fs");
const validator = require(process.argv[2] + "/gltf-validator");
(async () => {
  const bytes = new Uint8Array(fs.readFileSync(process.argv[3]));
  const start = process.hrtime.bigint();
  const report = await validator.validateBytes(bytes, {maxIssues: 1000});
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  const codes = {};
  for (const m of report.issues.messages) codes[m.code] = (codes[m.code] || 0) + 1;
  const i = report.issues;
  console.log(seconds, i.numErrors, i.numWarnings, i.numInfos, i.numHints,
              Object.entries(codes).map(([c, k]) => `${c}x${k}`).join(",") || "-");
})();
JS
  times=() totals=()
  for _ in $(seq "$runs"); do
    start=$(date +%s.%N)
    read -r t errors warnings infos hints codes < <(node "$work/validate.cjs" "$modules" "$work/grid.glb")
    end=$(date +%s.%N)
    times+=("$t"); totals+=("$(echo "$end - $start" | bc -l)")
  done
  s=$(printf '%s\n' "${times[@]}" | median)
  t=$(printf '%s\n' "${totals[@]}" | median)
  printf '| glTF-Validator 2.0.0-dev.3.10 (Node.js), GLB: validateBytes / whole process | %.3f | | %.3f | %.2f | %.2f / %.2f |\n' \
    "$s" "$t" "$(echo "$triangles / 1000000 / $s" | bc -l)" "$(echo "$s / $ours_stage" | bc -l)" \
    "$(echo "$t / $ours_whole" | bc -l)"
  echo
  echo "glTF-Validator findings on the GLB: $errors errors, $warnings warnings, $infos infos, $hints hints (codes: ${codes//,/, })."
else
  echo
  echo "(glTF-Validator not run: neither .oracle/ nor npm could provide gltf-validator, or node is missing)"
fi
echo
echo "meshtex-check findings on the GLB (1 thread):"
echo
sed -e "s|$work/||g" -e 's/^/    /' "$work/meshtex-findings.txt"
