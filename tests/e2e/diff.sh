# meshtex-diff end to end: exit 0 within tolerance and 1 over it, for meshes
# and images, the report, the difference image and the documented errors.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
awk '/^v /{ printf "v %.17g %s %s\n", $2 + 0.01, $3, $4; next } { print }' cube.obj > moved.obj

expect_status 0 "identical meshes" -- meshtex-diff cube.obj cube.obj
expect_status 1 "moved by 0.01" -- meshtex-diff cube.obj moved.obj --report r.json
python3 - r.json <<'PY' && pass "Hausdorff 0.01 reported" || fail "report: $(cat r.json)"
import json, sys
d = json.load(open(sys.argv[1]))["diff"]
assert abs(d["hausdorff"] - 0.01) < 1e-11 and d["passed"] is False and d["topology_matches"], d
PY
expect_status 0 "within --max-distance" -- meshtex-diff cube.obj moved.obj --max-distance 0.011
expect_status 0 "relative" -- meshtex-diff cube.obj moved.obj --max-distance 0.01 --relative
expect_status 1 "relative too tight" -- meshtex-diff cube.obj moved.obj --max-distance 0.001 --relative

expect_status 0 "identical images" -- meshtex-diff bumps.png bumps.png
oiiotool bumps.png --addc 0.01 -d uint16 -o brighter.png 2>/dev/null
expect_status 1 "brighter image" -- meshtex-diff bumps.png brighter.png --report i.json -o d.png --diff-scale 10
[ "$(json_get i.json 'd["diff"]["percent_over"] > 99')" = True ] && pass "nearly every texel over" || fail "report: $(cat i.json)"
[ -s d.png ] && pass "difference image" || fail "no difference image"
expect_status 0 "within --fail" -- meshtex-diff bumps.png brighter.png --fail 0.011
expect_status 0 "within --fail-percent" -- meshtex-diff bumps.png brighter.png --fail-percent 100
oiiotool bumps.png --resize 32x32 -o small.png 2>/dev/null
expect_status 3 "different sizes" -- meshtex-diff bumps.png small.png
expect_one_error_line meshtex-diff
grep -q "small.png" err.txt && pass "names the image" || fail "no name in: $(cat err.txt)"
expect_status 2 "image against mesh" -- meshtex-diff bumps.png cube.obj
expect_status 3 "missing file" -- meshtex-diff cube.obj no-such.obj
expect_status 2 "one input" -- meshtex-diff cube.obj

# UVs at the same surface point, whatever the topology. A sphere-mapped,
# subdivided cube (a seam, pole fans) through assimp: from the per-face
# texcoord PLY, assimp keeps one UV per vertex and faces on the seam take
# the far side's (they must fail); from the default PLY (vertices split at
# seams) every corner keeps its UV (it passes, to float32 rounding).
meshtex-uv -q --map sphere --replace cube.obj -o sphere.obj && meshtex-subdivide -q --levels 2 sphere.obj -o smooth.obj
meshtex-convert -q smooth.obj -o smooth.glb
expect_status 0 "UVs against a triangulated copy (other topology)" -- meshtex-diff smooth.obj smooth.glb --report uv.json
python3 - uv.json <<'PY' && pass "UV distance measured and zero" || fail "report: $(cat uv.json)"
import json, sys
d = json.load(open(sys.argv[1]))["diff"]
assert not d["topology_matches"] and d["uv"]["measured"] and d["uv"]["max"] < 1e-6 and d["uv"]["corners_over"] == 0, d
PY
# Materials: a packed asset against itself converted to OBJ + MTL agrees
# (the binding survives); against a pack without its normal map it fails,
# naming the slot.
meshtex-pack -q smooth.obj --base-color bumps.png --normal bumps.png --roughness 0.5 -o packed.glb
meshtex-pack -q smooth.obj --base-color bumps.png --roughness 0.5 -o no-normal.glb
meshtex-convert -q packed.glb -o packed.obj
validate_gltf "diff's GLBs" smooth.glb packed.glb no-normal.glb
expect_status 0 "materials kept through OBJ + MTL" -- meshtex-diff packed.glb packed.obj
expect_status 1 "a dropped normal map fails" -- meshtex-diff packed.glb no-normal.glb --report m.json
grep -q "^no-normal.glb: material 0: normal texture missing" out.txt && pass "names the slot" || fail "$(cat out.txt)"
json_get m.json 'd["diff"]["material_differences"]' | grep -q "normal texture missing" && pass "reported" ||
  fail "report: $(cat m.json)"
if command -v assimp >/dev/null; then
  # assimp's OBJ names a default material: dropped, so the UVs alone are compared.
  meshtex-convert -q smooth.obj --ply-face-uvs -o face-uvs.ply && assimp export face-uvs.ply face-uvs.obj >/dev/null
  sed -i '/^mtllib\|^usemtl/d' face-uvs.obj
  expect_status 1 "UVs ruined by assimp's reading of per-face texcoords fail" -- meshtex-diff smooth.obj face-uvs.obj
  grep -q "corners over 0.5: FAIL" out.txt && pass "UV corners over reported" || fail "$(cat out.txt)"
  meshtex-convert -q smooth.obj -o split.ply && assimp export split.ply split.obj >/dev/null
  sed -i '/^mtllib\|^usemtl/d' split.obj
  expect_status 0 "the seam-split PLY through assimp keeps its UVs" -- meshtex-diff smooth.obj split.obj
else
  echo "skipped: assimp (assimp-utils) is not installed"
fi
finish
