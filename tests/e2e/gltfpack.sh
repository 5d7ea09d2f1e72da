# glTF written by gltfpack (Debian's gltfpack 0.18) read back within the
# quantisation error gltfpack used, and meshtex-convert --meshopt output
# within the error of its own bits: the default output (KHR_mesh_quantization
# with KHR_texture_transform for the UVs), -cc (EXT_meshopt_compression with
# the octahedral filter on normals) and -noq (float). Errors are measured by
# an independent corner matcher (lib/corner_error.py) against the mesh
# gltfpack was given. Bounds from the bit counts (-vp 14, -vt 12, -vn 8):
# positions sqrt(3)/2 * extent / (2^14 - 1); UVs sqrt(2)/2 * uv range /
# (2^12 - 1); normals sqrt(3) / 127 (snorm8, renormalised) and 4 / 127 for
# the octahedral filter. Peers: gltfpack 0.18 and assimp 5.2.5 refuse every
# file that requires EXT_meshopt_compression (gltfpack its own -cc output,
# with the same exit status as ours); the Khronos validator, where installed,
# checks ours (it reports EXT_meshopt_compression as unsupported, an info,
# and validates the rest).
source "$(dirname "$0")/lib/common.bash"
command -v gltfpack >/dev/null || { echo "skip: gltfpack is not installed (scripts/install-deps)"; exit 0; }
HERE="$MESHTEX_SOURCE/tests/e2e/lib"
DATA=${MESHTEX_SHARED_DATA:-$MESHTEX_SOURCE/../shared/data}
VALIDATOR="$MESHTEX_SOURCE/.oracle/node_modules/gltf-validator"

meshes=("cube $SAMPLES/cube.obj")
for name in spot_triangulated punctured-torus; do
  if [ -f "$DATA/meshes/$name.obj" ]; then meshes+=("$name $DATA/meshes/$name.obj")
  else echo "skip: $DATA/meshes/$name.obj is absent"; fi
done

# within NAME JSON BOUNDS-PYTHON: the corner_error JSON's errors within bounds
# computed from its extents (e = position_extent, t = uv_extent).
within() {
  python3 - "$2" "$3" <<'PY' && pass "$1: $(cat "$2")" || fail "$1: $(cat "$2") over bounds $3"
import json, math, sys
d = json.load(open(sys.argv[1]))
e, t = d["position_extent"], d["uv_extent"]
pos, uv, normal = eval(sys.argv[2])
ok = d["unmatched_faces"] == 0 and d["max_position"] <= pos and d["max_uv"] <= uv and d["max_normal"] <= normal
sys.exit(0 if ok else 1)
PY
}

validate() {  # validate FILE: 0 errors and 0 warnings from the Khronos glTF-Validator
  [ -d "$VALIDATOR" ] && command -v node >/dev/null || { echo "skip: no glTF-Validator in .oracle"; return; }
  node -e '
    const v = require(process.argv[1]);
    v.validateBytes(new Uint8Array(require("fs").readFileSync(process.argv[2]))).then(r => {
      console.log(JSON.stringify(r.issues.messages.map(m => m.code + " " + m.pointer)));
      process.exit(r.issues.numErrors + r.issues.numWarnings ? 1 : 0);
    }, e => { console.error(e); process.exit(2); });' "$VALIDATOR" "$1" >val.txt 2>&1 &&
    pass "validator: $1: $(cat val.txt)" || fail "validator: $1: $(cat val.txt)"
}

position="math.sqrt(3) / 2 * e / (2**14 - 1) * 1.001 + 1e-6"
uv="math.sqrt(2) / 2 * t / (2**12 - 1) * 1.001 + 1e-6"
for entry in "${meshes[@]}"; do
  read -r name path <<<"$entry"
  # The reference: the mesh triangulated by meshtex (float32 values), so
  # gltfpack and meshtex triangulate nothing differently; a material that
  # samples the UVs, or gltfpack drops them.
  meshtex-convert -q "$path" -o ref.glb && meshtex-convert -q ref.glb -o ref.obj || { fail "$name: reference"; continue; }
  printf 'newmtl m\nmap_Kd albedo.png\n' >m.mtl
  { echo "mtllib m.mtl"; echo "usemtl m"; grep -v '^mtllib\|^usemtl' ref.obj; } >in.obj
  for mode in default cc noq; do
    flags=(); [ $mode = cc ] && flags=(-cc); [ $mode = noq ] && flags=(-noq)
    gltfpack -i in.obj -o $name.$mode.glb "${flags[@]}" >/dev/null 2>&1 || { fail "$name: gltfpack $mode"; continue; }
    expect_status 0 "$name: meshtex-info reads gltfpack $mode" -- meshtex-info $name.$mode.glb
    meshtex-convert -q $name.$mode.glb -o $name.$mode.obj || { fail "$name: convert gltfpack $mode"; continue; }
    python3 "$HERE/corner_error.py" ref.obj $name.$mode.obj >$name.$mode.json
    case $mode in
      default) within "$name: gltfpack default" $name.$mode.json "$position, $uv, math.sqrt(3) / 127" ;;
      cc) within "$name: gltfpack -cc" $name.$mode.json "$position, $uv, 4 / 127" ;;
      noq) within "$name: gltfpack -noq" $name.$mode.json "1e-6, 1e-6, 1e-6" ;;
    esac
    echo "measured: $name gltfpack $mode: $(stat -c %s $name.$mode.glb) bytes"
  done

  # Ours at gltfpack's bits: positions on the same grid, UVs on a grid of
  # 1/(2^12 - 1) plus the 16-bit container's rounding, normals octahedral.
  meshtex-convert -q ref.glb -o $name.ours.glb --meshopt --report $name.report.json 2>err.txt || { fail "$name: --meshopt"; continue; }
  meshtex-convert -q $name.ours.glb -o $name.ours.obj && python3 "$HERE/corner_error.py" ref.obj $name.ours.obj >$name.ours.json
  within "$name: --meshopt" $name.ours.json "$position, math.sqrt(2) * (0.5 / 4095 + 0.5 / 32767) + 1e-6, 4 / 127"
  json_get $name.report.json "d['error']['max_position'] <= $(python3 -c "import json,math; e=json.load(open('$name.ours.json'))['position_extent']; print($position)")" |
    grep -q True && pass "$name: --report's max_position within the bound" || fail "$name: --report error $(json_get $name.report.json "d['error']")"
  echo "measured: $name --meshopt: $(stat -c %s $name.ours.glb) bytes, plain GLB $(stat -c %s ref.glb) bytes; report $(json_get $name.report.json "d['error']")"
  validate $name.ours.glb
  gltfpack -i $name.cc.glb -o x.glb >/dev/null 2>&1; theirs=$?
  gltfpack -i $name.ours.glb -o x.glb >/dev/null 2>&1; ours=$?
  [ $ours -eq $theirs ] && pass "$name: gltfpack treats ours as its own -cc output (exit $ours)" ||
    fail "$name: gltfpack exits $ours on ours, $theirs on its own -cc output"
done

# Damaged compressed data: the first stream's codec header byte (the BIN
# chunk starts at 20 + JSON length + 8) cleared.
python3 - spot_triangulated.cc.glb cube.cc.glb <<'PY'
import struct, sys
for path in sys.argv[1:]:
    try:
        data = bytearray(open(path, "rb").read())
    except FileNotFoundError:
        continue
    length = struct.unpack_from("<I", data, 12)[0]
    data[28 + length] = 0
    open("damaged.glb", "wb").write(data)
    break
PY
expect_status 3 "damaged meshopt data" -- meshtex-info damaged.glb
expect_one_error_line meshtex-info
grep -q "damaged.glb" err.txt && pass "the error names the file" || fail "error does not name the file: $(cat err.txt)"
head -c $(($(stat -c %s cube.cc.glb) / 2)) cube.cc.glb >truncated.glb
expect_status 3 "truncated -cc GLB" -- meshtex-info truncated.glb
expect_status 2 "--meshopt with an OBJ output" -- meshtex-convert "$SAMPLES/cube.obj" -o x.obj --meshopt
finish
