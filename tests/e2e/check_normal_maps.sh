# meshtex-check on normal-mapped assets: the tangents meshtex-pack --normal
# writes (MikkTSpace) pass TANGENT_NOT_MIKKTSPACE on a cube and a revolved
# vase; the same GLB with one vertex's tangent turned, or with every tangent
# recomputed by another method (lib/gltf_tangents.py), fails at the face
# where the frames differ most, by that angle. NORMAL_MAP_GREEN_FLIPPED:
# meshtex-normalmap --y-down maps (image and mesh mode) packed as they are
# are flagged, the same packed with --normal-y-down (flipped) and the
# default maps are not, and a flat map stays silent either way.
source "$(dirname "$0")/lib/common.bash"
TANGENTS="$MESHTEX_SOURCE/tests/e2e/lib/gltf_tangents.py"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" "$SAMPLES/vase.profile" .
meshtex-revolve -q vase.profile -o vase.obj || fail "revolve"
for mesh in cube vase; do
  meshtex-normalmap -q bumps.png --mesh $mesh.obj -o $mesh-normal.png &&
    meshtex-pack -q $mesh.obj --normal $mesh-normal.png -o $mesh.glb || fail "pack $mesh"
  expect_status 0 "$mesh packed with MikkTSpace tangents" -- meshtex-check --fail-on warning --only TANGENT_NOT_MIKKTSPACE $mesh.glb
done

# reported FILE EXPECTED.json: meshtex-check's TANGENT_NOT_MIKKTSPACE face and
# angle are those gltf_tangents.py measured.
reported() {
  meshtex-check --format json -o report.json "$1"
  python3 - report.json "$2" <<'PY'
import json, re, sys
report, want = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
found = [m for m in report["files"][0]["issues"]["messages"] if m["code"] == "TANGENT_NOT_MIKKTSPACE"]
assert len(found) == 1, found
face = int(found[0]["pointer"].split("/")[2])
angle = float(re.search(r"the most ([0-9.e+-]+) degrees", found[0]["message"]).group(1))
assert face in want["faces"], (face, want)
assert abs(angle - want["angle"]) <= 0.005 * want["angle"], (angle, want)
print(f"face {face}, {angle} degrees")
PY
}
python3 "$TANGENTS" rotate:200:25 vase.glb turned.glb >turned.json || fail "turn"
expect_status 1 "a turned tangent fails" -- meshtex-check --fail-on warning --only TANGENT_NOT_MIKKTSPACE turned.glb
out=$(reported turned.glb turned.json) && pass "turned tangent: $out" || fail "turned: $out"
python3 "$TANGENTS" first-face vase.glb first-face.glb >first-face.json || fail "first-face tangents"
out=$(reported first-face.glb first-face.json) && pass "first-face tangents: $out" || fail "first-face: $out"
expect_status 0 "--tangent-angle above the difference" -- \
  meshtex-check --fail-on warning --only TANGENT_NOT_MIKKTSPACE --tangent-angle 30 turned.glb

# Green down where glTF means up.
only_green=(--fail-on warning --only NORMAL_MAP_GREEN_FLIPPED)
for mode in image mesh; do
  mesh_flag=(); [ $mode = mesh ] && mesh_flag=(--mesh cube.obj)
  meshtex-normalmap -q bumps.png "${mesh_flag[@]}" -o up-$mode.png &&
    meshtex-normalmap -q bumps.png "${mesh_flag[@]}" --y-down -o down-$mode.png || fail "normal maps ($mode)"
  meshtex-pack -q cube.obj --normal up-$mode.png -o up-$mode.glb &&
    meshtex-pack -q cube.obj --normal down-$mode.png -o down-$mode.glb &&
    meshtex-pack -q cube.obj --normal down-$mode.png --normal-y-down -o fixed-$mode.glb || fail "pack ($mode)"
  expect_status 0 "$mode map, green up" -- meshtex-check "${only_green[@]}" up-$mode.glb
  expect_status 1 "$mode map baked --y-down, packed as it is" -- meshtex-check "${only_green[@]}" down-$mode.glb
  grep -q "warning NORMAL_MAP_GREEN_FLIPPED /materials/0/normalTexture: " out.txt && pass "at the material's normalTexture" ||
    fail "$(cat out.txt)"
  expect_status 0 "$mode map baked --y-down, packed with --normal-y-down" -- meshtex-check "${only_green[@]}" fixed-$mode.glb
done
python3 - <<'PY'
import struct, zlib
chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
rows = b''.join(b'\0' + bytes([128]) * 16 for _ in range(16))
open('flat.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 16, 16, 8, 0, 0, 0, 0))
                         + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))
PY
meshtex-normalmap -q flat.png --y-down -o flat-down.png && meshtex-pack -q cube.obj --normal flat-down.png -o flat.glb || fail "flat"
expect_status 0 "a flat map does not tell: silent" -- meshtex-check "${only_green[@]}" flat.glb
validate_gltf "the packed normal-mapped assets" --forbid UNUSED_MESH_TANGENT $(ls *.glb | grep -v "^turned\|^first-face")
finish
