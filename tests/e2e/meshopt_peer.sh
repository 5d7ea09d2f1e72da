# meshtex-convert --meshopt (EXT_meshopt_compression + KHR_mesh_quantization)
# read by an independent peer: glTF-Transform with meshoptimizer's own
# MeshoptDecoder (scripts/gltf-decompress.mjs, npm packages in .oracle/ from
# scripts/install-deps), which decodes, dequantises and bakes the node
# transform into a plain GLB. For each mesh, in GLB and glTF: the peer's
# counts equal our reader's; its plain GLB is within the quantisation error
# of the original, by meshtex-diff (positions within the report's
# max_position, UVs within the bound of the UV bits) and by the independent
# corner matcher (both also within the bounds of the bits); the Khronos
# validator finds it clean. A corrupted compressed buffer view is refused by
# both readers. gltfpack 0.18 and the validator cannot decode these files.
source "$(dirname "$0")/lib/common.bash"
HERE="$MESHTEX_SOURCE/tests/e2e/lib"
DATA=${MESHTEX_SHARED_DATA:-$MESHTEX_SOURCE/../shared/data}
ORACLE="$MESHTEX_SOURCE/.oracle"
PEER="$MESHTEX_SOURCE/scripts/gltf-decompress.mjs"
for package in @gltf-transform/core @gltf-transform/extensions @gltf-transform/functions meshoptimizer; do
  if ! command -v node >/dev/null || [ ! -f "$ORACLE/node_modules/$package/package.json" ]; then
    echo "skipped: no node or no $package in $ORACLE (run scripts/install-deps)"
    exit 77
  fi
done
PBITS=14 UVBITS=12
peer=(node "$PEER" "$ORACLE")  # an array: expect_status runs it under timeout

meshes=("$SAMPLES/cube.obj")
meshtex-uv -q --map sphere --replace "$SAMPLES/cube.obj" -o sphere.obj &&
  meshtex-subdivide -q --levels 2 sphere.obj -o smooth.obj && meshes+=("$SCRATCH/smooth.obj") ||
  fail "the sphere-mapped subdivided cube"
for name in bunny spot_triangulated; do
  if [ -f "$DATA/meshes/$name.obj" ]; then meshes+=("$DATA/meshes/$name.obj")
  else echo "skip: $DATA/meshes/$name.obj is absent"; fi
done

for mesh in "${meshes[@]}"; do
  n=$(basename "$mesh" .obj)
  # The triangulated reference for the corner matcher, and the plain GLB's size.
  meshtex-convert -q "$mesh" -o "$n.plain.glb" && meshtex-convert -q "$n.plain.glb" -o "$n.ref.obj" || fail "$n: plain GLB"
  for ext in glb gltf; do
    what="$n.$ext"
    expect_status 0 "$what: --meshopt" -- meshtex-convert -q "$mesh" -o "$n.mo.$ext" --meshopt \
      --meshopt-position-bits $PBITS --meshopt-uv-bits $UVBITS --report "$n.$ext.r.json"
    expect_status 0 "$what: the peer decodes it" -- "${peer[@]}" "$n.mo.$ext" "$n.$ext.peer.glb"
    cp out.txt "$n.$ext.peer.json"
    meshtex-info --json "$n.mo.$ext" >"$n.$ext.info.json" 2>/dev/null || fail "$what: meshtex-info"
    # The peer's counts of the decoded integers against our reader's: corners,
    # and distinct positions, UVs, normals (our reader welds equal values).
    python3 - "$n.$ext.peer.json" "$n.$ext.info.json" <<'PY' && pass "$what: peer and meshtex-info agree: $(cat "$n.$ext.peer.json")" ||
import json, sys
p, c = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))["counts"]
assert p["extensions"] == ["EXT_meshopt_compression", "KHR_mesh_quantization"], p
got = (p["indices"], p["distinct_positions"], p["distinct_uvs"], p["distinct_normals"])
want = (c["corners"], c["vertices"], c["uv_values"], c["normal_values"])
assert got == want, f"peer {got} vs meshtex-info {want}"
PY
      fail "$what: counts differ"
    # Tolerances: positions at the report's measured error (as floats), UVs
    # at the bound of the grid: half a step of 1/(2^bits - 1) per component
    # plus half a step of the 16-bit container it is rounded to.
    read -r maxpos maxuv uvbound <<<"$(python3 -c "
import json, math, sys
e = json.load(open(sys.argv[1]))['error']
print(e['max_position'] * 1.001 + 1e-6, e['max_uv'], math.sqrt(2) * (0.5 / (2**$UVBITS - 1) + 0.5 / 65535) * 1.001)
" "$n.$ext.r.json")"
    expect_status 0 "$what: meshtex-diff against the peer's GLB (positions $maxpos, UVs $uvbound)" -- \
      meshtex-diff "$mesh" "$n.$ext.peer.glb" --max-distance "$maxpos" --resolution 1 --max-uv-distance "$uvbound"
    echo "measured: $what diff: $(cat out.txt)"
    validate_gltf "$what: the peer's plain GLB" "$n.$ext.peer.glb"
    # The independent corner matcher on the peer's decode: within the bounds
    # of the bits, as is the report's own figure.
    meshtex-convert -q "$n.$ext.peer.glb" -o "$n.$ext.peer.obj" &&
      python3 "$HERE/corner_error.py" "$n.ref.obj" "$n.$ext.peer.obj" >"$n.$ext.e.json" || fail "$what: corner matcher"
    python3 - "$n.$ext.e.json" "$n.$ext.r.json" $PBITS "$uvbound" <<'PY' && pass "$what: peer's decode within the bounds: $(cat "$n.$ext.e.json")" ||
import json, math, sys
d, r = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))["error"]
pbound = math.sqrt(3) / 2 * d["position_extent"] / (2 ** int(sys.argv[3]) - 1) * 1.001 + 1e-6
uvbound = float(sys.argv[4])
assert d["unmatched_faces"] == 0, d
assert d["max_position"] <= pbound and r["max_position"] <= pbound, (d, r, pbound)
assert d["max_uv"] <= uvbound and r["max_uv"] <= uvbound, (d, r, uvbound)
PY
      fail "$what: $(cat "$n.$ext.e.json") against the report $(json_get "$n.$ext.r.json" "d['error']")"
    echo "measured: $what --meshopt $(stat -c %s "$n.mo.$ext") bytes, plain GLB $(stat -c %s "$n.plain.glb");" \
      "peer's largest position difference $(json_get "$n.$ext.e.json" "d['max_position']"), UV $(json_get "$n.$ext.e.json" "d['max_uv']")"
  done
done

# A corrupted compressed stream: every byte of one compressed buffer view
# (the first vertex stream, then the index stream) inverted. Both readers
# refuse it: meshtex with exit 3 and one error line, the peer with exit 1.
meshtex-convert -q "$SAMPLES/cube.obj" -o cube.glb --meshopt || fail "cube.glb"
for which in vertex index; do
  python3 - cube.glb "corrupt-$which.glb" $which <<'PY' || fail "corrupting the $which stream"
import json, struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
n = struct.unpack_from("<I", b, 12)[0]
views = [v["extensions"]["EXT_meshopt_compression"] for v in json.loads(b[20:20 + n])["bufferViews"]
         if "EXT_meshopt_compression" in v.get("extensions", {})]
view = [v for v in views if (v["mode"] == "ATTRIBUTES") == (sys.argv[3] == "vertex")][0]
assert view["buffer"] == 0  # the GLB's BIN chunk, after its 8-byte header
start = 20 + n + 8 + view["byteOffset"]
for i in range(start, start + view["byteLength"]):
    b[i] ^= 0xFF
open(sys.argv[2], "wb").write(b)
PY
  expect_status 3 "meshtex-info refuses the corrupted $which stream" -- meshtex-info "corrupt-$which.glb"
  expect_one_error_line meshtex-info
  expect_status 1 "the peer refuses the corrupted $which stream" -- "${peer[@]}" "corrupt-$which.glb" "corrupt-$which.peer.glb"
  grep -q "^gltf-decompress: error: corrupt-$which.glb: " err.txt && pass "peer: $(cat err.txt)" || fail "peer: $(cat err.txt)"
  [ ! -e "corrupt-$which.peer.glb" ] && pass "the peer wrote nothing" || fail "the peer wrote corrupt-$which.peer.glb"
done
# Truncated: the peer fails rather than writing a partial mesh.
head -c 200 cube.glb >truncated.glb
expect_status 1 "the peer refuses a truncated GLB" -- "${peer[@]}" truncated.glb truncated.peer.glb
finish
