# meshtex-convert --draco writes KHR_draco_mesh_compression in glTF and GLB:
# read back by assimp (assimp-utils 5.2.5, its own glTF parser over libdraco)
# within Draco's quantisation bounds at the default bits (positions 11, UVs
# 10: sqrt(3)/2 * extent / (2^11 - 1) and sqrt(2)/2 * uv range / (2^10 - 1);
# normals 8: 4/127), as measured by the independent corner matcher, and
# validated by the Khronos validator where installed. gltfpack 0.18 has no
# Draco decoder ("file requires Draco mesh compression support").
source "$(dirname "$0")/lib/common.bash"
HERE="$MESHTEX_SOURCE/tests/e2e/lib"
DATA=${MESHTEX_SHARED_DATA:-$MESHTEX_SOURCE/../shared/data}
VALIDATOR="$MESHTEX_SOURCE/.oracle/node_modules/gltf-validator"
mesh="$SAMPLES/cube.obj"
[ -f "$DATA/meshes/punctured-torus.obj" ] && mesh="$DATA/meshes/punctured-torus.obj" ||
  echo "skip: $DATA/meshes/punctured-torus.obj is absent, using the sample cube"

meshtex-convert -q "$mesh" -o ref.glb && meshtex-convert -q ref.glb -o ref.obj || fail "reference"
validate_gltf "the plain reference GLB" ref.glb
for ext in glb gltf; do
  expect_status 0 "--draco writes $ext" -- meshtex-convert ref.glb -o d.$ext --draco --report r.$ext.json
  expect_status 0 "meshtex-info reads the Draco $ext" -- meshtex-info d.$ext
  echo "measured: --draco $ext $(stat -c %s d.$ext) bytes (plain GLB $(stat -c %s ref.glb)); report $(json_get r.$ext.json "d['error']")"
done
if command -v assimp >/dev/null; then
  if assimp export d.glb assimp.obj >/dev/null 2>&1; then
    python3 "$HERE/corner_error.py" ref.obj assimp.obj >e.json
    python3 - e.json <<'PY' && pass "assimp reads it within Draco's bounds: $(cat e.json)" || fail "assimp read: $(cat e.json)"
import json, math, sys
d = json.load(open(sys.argv[1]))
ok = (d["unmatched_faces"] == 0 and d["max_position"] <= math.sqrt(3) / 2 * d["position_extent"] / 2047 * 1.001 + 1e-6
      and d["max_uv"] <= math.sqrt(2) / 2 * d["uv_extent"] / 1023 * 1.001 + 1e-6 and d["max_normal"] <= 4 / 127)
sys.exit(0 if ok else 1)
PY
  else fail "assimp cannot read the Draco GLB"; fi
else echo "skip: assimp is not installed"; fi
if [ -d "$VALIDATOR" ] && command -v node >/dev/null; then
  node -e '
    const v = require(process.argv[1]);
    v.validateBytes(new Uint8Array(require("fs").readFileSync(process.argv[2]))).then(r => {
      console.log(JSON.stringify(r.issues.messages.map(m => m.code + " " + m.pointer)));
      process.exit(r.issues.numErrors + r.issues.numWarnings ? 1 : 0);
    });' "$VALIDATOR" d.glb >val.txt 2>&1 && pass "validator: $(cat val.txt)" || fail "validator: $(cat val.txt)"
else echo "skip: no glTF-Validator in .oracle"; fi
validate_gltf "the --draco .gltf" d.gltf
expect_status 2 "--draco with an OBJ output" -- meshtex-convert "$SAMPLES/cube.obj" -o x.obj --draco
expect_status 2 "--draco with --meshopt" -- meshtex-convert "$SAMPLES/cube.obj" -o x.glb --draco --meshopt
finish
