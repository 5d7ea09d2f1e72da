# Several UV sets end to end: meshtex-atlas --uv-set 1 adds a lightmap set
# and keeps the first; the glTF-Validator accepts the result; assimp and
# gltfpack read both sets back (the second compared by meshtex-diff
# --uv-set 1); a bake over set 1 equals a bake over the same atlas as set 0;
# meshtex-pack binds an occlusion map to set 1; formats with one set warn.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" .

meshtex-uv --map sphere --replace cube.obj -o sphere.obj -q || fail "sphere UVs"
expect_status 0 "atlas writes a second UV set" -- meshtex-atlas sphere.obj --uv-set 1 -o two.glb --report r.json
[ "$(json_get r.json 'd["atlas"]["uv_set"]')" = 1 ] && pass "report names the set" || fail "report: $(cat r.json)"
meshtex-info --json two.glb >info.json
[ "$(json_get info.json 'd["counts"]["uv_sets"]')" = 2 ] && pass "two UV sets" || fail "info: $(cat info.json)"
validate_gltf "two UV sets" two.glb
expect_status 0 "set 0 is the sphere map still" -- meshtex-diff sphere.obj two.glb --uv-set 0 --max-distance 1e-6
expect_status 1 "set counts differ" -- meshtex-diff two.glb sphere.obj
expect_status 3 "set 2 does not exist" -- meshtex-bake two.glb --uv-set 2 --size 32 -o none.png
expect_one_error_line meshtex-bake
grep -qx "meshtex-bake: error: two.glb: has 2 UV sets: --uv-set 2 names none (0 to 1)" err.txt &&
  pass "names the file and the sets" || fail "message: $(cat err.txt)"
[ -e none.png ] && fail "output written on error" || pass "no output on error"

# The same atlas made as set 0 of the same mesh.
expect_status 0 "atlas as set 0" -- meshtex-atlas --replace sphere.obj -o one.glb
meshtex-bake two.glb --uv-set 1 --size 64 -o over-set-1.png -q || fail "bake over set 1"
meshtex-bake one.glb --size 64 -o over-set-0.png -q || fail "bake over set 0"
cmp -s over-set-1.png over-set-0.png && pass "bake over set 1 = bake over that atlas as set 0" ||
  fail "bakes over the same atlas differ"
meshtex-bake two.glb --size 64 -o over-sphere.png -q || fail "bake over set 0"
cmp -s over-sphere.png over-set-1.png && fail "--uv-set 1 baked over set 0" || pass "set 0 bakes another image"

# An ambient occlusion map on the lightmap set.
python3 - <<'PY'
import struct, zlib
rows = b''.join(b'\0' + b''.join(bytes([255 - 8 * x, 255 - 8 * y, 255]) for x in range(16)) for y in range(16))
chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
open('ao.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 16, 16, 8, 2, 0, 0, 0))
                           + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))
PY
expect_status 0 "pack AO on set 1" -- meshtex-pack two.glb --base-color ao.png --occlusion ao.png --occlusion-uv-set 1 -o asset.glb
json_get_glb() {  # json_get_glb GLB EXPRESSION: json_get on the GLB's JSON chunk
  python3 "$MESHTEX_SOURCE/tests/e2e/lib/glb_json.py" "$1" > "$1.json" && json_get "$1.json" "$2"
}
[ "$(json_get_glb asset.glb 'd["materials"][0]["occlusionTexture"].get("texCoord")')" = 1 ] &&
  [ "$(json_get_glb asset.glb 'd["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].get("texCoord", 0)')" = 0 ] &&
  pass "occlusion on TEXCOORD_1, base colour on TEXCOORD_0" || fail "texCoords: $(json_get_glb asset.glb 'd["materials"]')"
validate_gltf "AO on the lightmap set" --forbid UNUSED_OBJECT asset.glb
expect_status 3 "pack onto a missing set" -- meshtex-pack sphere.obj --occlusion ao.png --occlusion-uv-set 1 -o bad.glb
grep -q "^meshtex-pack: error: sphere.obj: has 1 UV sets: ao.png cannot be bound to UV set 1" err.txt &&
  pass "names the map and the set" || fail "message: $(cat err.txt)"

# Peers read both sets of the packed asset (gltfpack drops UV sets that no
# material samples, so the asset binds one texture to each).
if command -v assimp >/dev/null; then
  assimp export asset.glb assimp.gltf >/dev/null 2>&1 || fail "assimp export"
  grep -q TEXCOORD_1 assimp.gltf && pass "assimp keeps TEXCOORD_1" || fail "assimp lost TEXCOORD_1"
  # assimp adds a default material and rebinds the occlusion to set 0: the
  # surfaces and set 1's UVs are compared, not the materials.
  meshtex-diff asset.glb assimp.gltf --uv-set 1 --report d.json -q >/dev/null 2>&1
  [ "$(json_get d.json 'd["diff"]["hausdorff"] < 1e-6 and d["diff"]["uv"]["corners_over"] == 0 and d["diff"]["uv"]["max"] < 1e-6')" = True ] &&
    pass "assimp's set 1 matches ours" || fail "assimp's set 1: $(cat d.json)"
else
  echo "assimp not installed: skipped"
fi
if command -v gltfpack >/dev/null; then
  gltfpack -i asset.glb -o packed.glb -noq >/dev/null 2>&1 || fail "gltfpack"
  expect_status 0 "gltfpack's set 1 matches ours" -- meshtex-diff asset.glb packed.glb --uv-set 1 --max-distance 1e-5
else
  echo "gltfpack not installed: skipped"
fi

# A normal map on the lightmap set: meshtex-pack computes the MikkTSpace
# frames over set 1, which meshtex-check recomputes over the set the map
# samples; the same tangents bound to set 0 are not MikkTSpace frames there.
meshtex-normalmap "$SAMPLES/bumps.png" --mesh two.glb --uv-set 1 --height-range 0.05 -o n1.png -q ||
  fail "normal map over set 1"
expect_status 0 "pack a normal map on set 1" -- meshtex-pack two.glb --normal n1.png --uv-set 1 -o n1.glb
[ "$(json_get_glb n1.glb 'd["materials"][0]["normalTexture"].get("texCoord")')" = 1 ] &&
  pass "normal map on TEXCOORD_1" || fail "texCoord: $(json_get_glb n1.glb 'd["materials"]')"
meshtex-check n1.glb --only TANGENT_NOT_MIKKTSPACE --format json -o c1.json
[ "$(json_get c1.json 'len(d["files"][0]["issues"]["messages"])')" = 0 ] && pass "its tangents are MikkTSpace over set 1" ||
  fail "findings: $(cat c1.json)"
python3 - <<'PY'
import json, struct
b = bytearray(open('n1.glb', 'rb').read())
n = struct.unpack('<I', b[12:16])[0]
d = json.loads(b[20:20 + n])
del d['materials'][0]['normalTexture']['texCoord']   # the same tangents, the map on set 0
text = json.dumps(d, separators=(',', ':')).encode()
text += b' ' * (n - len(text))                       # same length: the BIN chunk stays in place
assert len(text) == n
open('n0.glb', 'wb').write(bytes(b[:20]) + text + bytes(b[20 + n:]))
PY
meshtex-check n0.glb --only TANGENT_NOT_MIKKTSPACE --format json -o c0.json
[ "$(json_get c0.json 'len(d["files"][0]["issues"]["messages"])')" = 1 ] && pass "set 1's frames bound to set 0 are flagged" ||
  fail "findings: $(cat c0.json)"
meshtex-check two.glb --uv-set 1 --only UV_MISSING --format json -o u1.json
meshtex-check sphere.obj --uv-set 1 --only UV_MISSING --format json -o u2.json
[ "$(json_get u1.json 'len(d["files"][0]["issues"]["messages"])')" = 0 ] && [ "$(json_get u2.json 'len(d["files"][0]["issues"]["messages"])')" = 1 ] &&
  pass "meshtex-check --uv-set 1: UV_MISSING only where set 1 is missing" || fail "UV_MISSING: $(cat u1.json u2.json)"

# Formats that hold one set say what they drop; PLY and OM keep both.
meshtex-convert two.glb -o two.obj 2>err.txt || fail "convert to OBJ"
grep -q "obj holds one UV set: UV sets 1 to 1 dropped" err.txt && pass "OBJ warns" || fail "OBJ: $(cat err.txt)"
for format in ply om drc; do
  meshtex-convert two.glb -o two.$format -q || fail "convert to $format"
  expect_status 0 "$format keeps set 1" -- meshtex-diff two.glb two.$format --uv-set 1 --max-distance 1e-4 --max-uv-distance 2
done
grep -a -q "property double s1" two.ply && pass "PLY names set 1 s1 t1" || fail "no s1 in the PLY"

validate_gltf "the atlas GLB and the normal map on set 1" one.glb n1.glb
finish
