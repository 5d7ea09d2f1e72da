# meshtex-pack: finished assets that bind their textures, checked by the
# Khronos glTF-Validator (no errors, no warnings, no unused UVs or tangents)
# and by assimp (the materials it reads name the textures), in GLB, .gltf
# (embedded and --external) and OBJ + MTL, and the refusals.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .

# Real PNG and JPEG maps (the validator decodes them), made with Python.
python3 - <<'PY'
import struct, zlib
def png(path, w, h, pixel):
    rows = b''.join(b'\0' + b''.join(bytes(pixel(x, y)) for x in range(w)) for y in range(h))
    chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
                           + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))
png('albedo.png', 16, 16, lambda x, y: (200, 60, 30) if (x // 4 + y // 4) % 2 else (240, 240, 240))
png('normal.png', 16, 16, lambda x, y: (128, 64, 255))   # green below half: a tilt we can see flipped
png('orm.png', 16, 16, lambda x, y: (255, 128, 0))
PY
meshtex-normalmap bumps.png --mesh cube.obj --height-range 0.05 -o cube-normal.png -q || fail "normal map"

maps=(--base-color albedo.png --normal normal.png --occlusion orm.png --metallic-roughness orm.png)
expect_status 0 "pack GLB" -- meshtex-pack cube.obj "${maps[@]}" --roughness 0.5 --metallic 0 --material-name cube -o cube.glb --report r.json
[ "$(json_get r.json 'd["pack"]["textures"] == 4 and d["pack"]["tangents"]')" = True ] && pass "report" || fail "report: $(cat r.json)"
validate_gltf "packed GLB" --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT cube.glb
meshtex-info --json cube.glb >info.json && [ "$(json_get info.json 'd["attributes"]["tangent"]')" = True ] &&
  pass "GLB has tangents" || fail "no tangents: $(cat info.json)"

expect_status 0 "pack embedded glTF with emission" -- meshtex-pack cube.obj --base-color albedo.png --emissive albedo.png --emissive-factor 1,0.5,0 --emissive-strength 3 -o emb.gltf
validate_gltf "embedded glTF" --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT emb.gltf
grep -q KHR_materials_emissive_strength emb.gltf && pass "emissive strength extension" || fail "no KHR_materials_emissive_strength"
[ "$(ls | grep -c '^emb')" = 1 ] && pass "embedded glTF is one file" || fail "files: $(ls)"

mkdir -p ext
expect_status 0 "pack external glTF" -- meshtex-pack cube.obj "${maps[@]}" --external -o ext/cube.gltf
[ -f ext/cube.bin ] && [ -f ext/albedo.png ] && [ -f ext/normal.png ] && [ -f ext/orm.png ] &&
  pass "external .bin and images beside" || fail "ext holds: $(ls ext)"
cmp -s ext/albedo.png albedo.png && pass "images copied byte for byte" || fail "albedo.png changed"
grep -q base64 ext/cube.gltf && fail "external glTF embeds data" || pass "no base64 in the external glTF"
validate_gltf "external glTF" --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT ext/cube.gltf
expect_status 0 "external glTF reads back" -- meshtex-convert ext/cube.gltf -o back.glb
validate_gltf "external glTF converted to GLB" --forbid UNUSED_OBJECT back.glb

# A Y- normal map: the green channel flipped (64 -> 191), written under a new name.
mkdir -p dx
expect_status 0 "--normal-y-down" -- meshtex-pack cube.obj --normal normal.png --normal-y-down --external -o dx/cube.gltf
if command -v oiiotool >/dev/null; then
  oiiotool --stats dx/normal_y-up.png 2>&1 | grep -q 'Stats Avg: 128.00 191.00 255.00' && pass "green flipped" ||
    fail "green not flipped: $(oiiotool --stats dx/normal_y-up.png 2>&1 | grep Avg)"
else
  echo "skipped: oiiotool not installed (openimageio-tools)"
fi
cmp -s normal.png dx/normal.png && fail "the Y- map was written unflipped" || pass "the original name is not reused"
validate_gltf "flipped normal map glTF" dx/cube.gltf

# OBJ + MTL: the .mtl and images beside the OBJ.
mkdir -p objout
expect_status 0 "pack OBJ" -- meshtex-pack cube.obj "${maps[@]}" -o objout/cube.obj
[ -f objout/cube.mtl ] && grep -q '^mtllib cube.mtl' objout/cube.obj && grep -q '^usemtl' objout/cube.obj &&
  pass "OBJ refers to its .mtl" || fail "no mtllib/usemtl: $(head -5 objout/cube.obj)"
grep -q '^map_Kd albedo.png' objout/cube.mtl && pass "map_Kd" || fail "mtl: $(cat objout/cube.mtl)"
expect_status 0 "OBJ + MTL packs back to GLB" -- meshtex-convert objout/cube.obj -o fromobj.glb
validate_gltf "GLB from OBJ + MTL" --forbid UNUSED_OBJECT fromobj.glb

# Programs that rebuild faces keep the material; those that replace UVs warn.
expect_status 0 "subdivide an OBJ + MTL" -- meshtex-subdivide objout/cube.obj --levels 1 -o objout/sub.obj
[ -f objout/sub.mtl ] && [ "$(grep -c '^usemtl' objout/sub.obj)" = 1 ] && pass "subdivided faces keep the material" ||
  fail "subdivided: $(ls objout) $(grep -c '^usemtl' objout/sub.obj)"
expect_status 0 "subdivided OBJ to glTF" -- meshtex-convert objout/sub.obj -o sub.gltf
json_get sub.gltf 'all(p.get("material") == 0 for p in d["meshes"][0]["primitives"]) and "normalTexture" in d["materials"][0]' |
  grep -q True && pass "subdivided glTF binds the normal map" || fail "sub.gltf: $(head -c 600 sub.gltf)"
validate_gltf "subdivided, converted glTF (tangents computed)" --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT sub.gltf
expect_status 0 "new UVs on a textured mesh" -- meshtex-uv --map box --replace cube.glb -o box.glb
grep -q "no longer fit the new one" err.txt && pass "warns that the textures no longer fit" || fail "no warning: $(cat err.txt)"

expect_status 0 "an atlas on a textured OBJ" -- meshtex-atlas --replace objout/cube.obj -o objout/atlas.obj
grep -q "no longer fit the new one" err.txt && grep -q '^usemtl' objout/atlas.obj && [ -f objout/atlas.mtl ] &&
  pass "atlas warns and keeps the material" || fail "atlas: $(cat err.txt)"
expect_status 0 "displace a textured OBJ" -- meshtex-displace objout/cube.obj --height bumps.png --levels 1 --scale 0.01 -o objout/bumpy.obj
grep -q '^usemtl' objout/bumpy.obj && pass "displaced faces keep the material" || fail "no usemtl in bumpy.obj"

# Broken material data in a file is exit 3, one line naming the file.
python3 - emb.gltf <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["meshes"][0]["primitives"][0]["material"] = 9
json.dump(d, open("badmat.gltf", "w"))
PY
expect_status 3 "a primitive naming a missing material" -- meshtex-info badmat.gltf
grep -q "badmat.gltf: refers to /materials/9" err.txt && pass "names the file and the JSON pointer" || fail "message: $(cat err.txt)"
expect_one_error_line meshtex-info
mkdir -p badmtl && cp objout/cube.obj badmtl/ && printf 'newmtl material_0\nKd 0.5 0.5\n' > badmtl/cube.mtl
expect_status 3 "a truncated .mtl" -- meshtex-info badmtl/cube.obj
grep -q "badmtl/cube.mtl: 'Kd' has too few values (line 2)" err.txt && pass "names the .mtl and the line" || fail "message: $(cat err.txt)"
printf '\x89PNG\r\n\x1a\n\x00\x01\xff garbage' > badmtl/cube.mtl
expect_status 3 "a garbage .mtl" -- meshtex-info badmtl/cube.obj
grep -q "badmtl/cube.mtl" err.txt && pass "names the garbage .mtl" || fail "message: $(cat err.txt)"
rm badmtl/cube.mtl
expect_status 0 "a missing .mtl is a warning" -- meshtex-info badmtl/cube.obj
grep -q "warning: .*cube.mtl" err.txt && pass "warns about the missing .mtl" || fail "no warning: $(cat err.txt)"

# assimp reads the bindings: the materials name the textures.
if command -v assimp >/dev/null; then
  assimp info cube.glb >ai.txt 2>&1 && grep -q 'BaseColor' ai.txt && grep -q 'Normals' ai.txt &&
    pass "assimp: GLB material has base colour and normal textures" || fail "assimp info cube.glb: $(grep -A30 'Named Materials' ai.txt)"
  assimp info objout/cube.obj >ai-obj.txt 2>&1 && grep -q 'Diffuse' ai-obj.txt && grep -q '\$tex.file' ai-obj.txt &&
    pass "assimp: OBJ material has a diffuse texture" || fail "assimp info cube.obj: $(grep -A30 'Named Materials' ai-obj.txt)"
else
  echo "skipped: assimp not installed (assimp-utils)"
fi

# Refusals: no UVs (exit 3 naming the mesh), non-PNG/JPEG (5), bad flags (2).
meshtex-convert cube.obj -o nouv.stl -q
expect_status 3 "normal map on a mesh without UVs" -- meshtex-pack nouv.stl --normal normal.png -o x.glb
grep -q "nouv.stl: the mesh has no UVs" err.txt && pass "names the mesh" || fail "message: $(cat err.txt)"
expect_one_error_line meshtex-pack
printf 'P2\n1 1\n255\n0\n' > grey.pgm
expect_status 5 "an image that is not PNG or JPEG" -- meshtex-pack cube.obj --base-color grey.pgm -o x.glb
grep -q "grey.pgm" err.txt && pass "names the image" || fail "message: $(cat err.txt)"
expect_status 2 "an output that holds no materials" -- meshtex-pack cube.obj -o x.ply
expect_status 2 "--external with GLB" -- meshtex-pack cube.obj --external -o x.glb
expect_status 2 "--metallic out of range" -- meshtex-pack cube.obj --metallic 1.5 -o x.glb
grep -q -- "--metallic must be in" err.txt && pass "names the flag" || fail "message: $(cat err.txt)"
expect_status 2 "--normal-y-down without --normal" -- meshtex-pack cube.obj --normal-y-down -o x.glb
[ -e x.glb ] && fail "a refused run wrote x.glb" || pass "refused runs write nothing"
finish
