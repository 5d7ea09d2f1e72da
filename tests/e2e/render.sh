# meshtex-render end to end: the sample cube textured and in every debug
# view, formats, determinism across thread counts, the report and depfile,
# a golden image compared with a tolerance, one-line errors with the
# documented statuses.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
stats() { oiiotool "$1" --printstats 2>/dev/null | grep "Stats $2:" | sed 's/.*: //; s/ (of.*//'; }
pixel() { oiiotool "$1" --cut "1x1+$2+$3" -d uint8 -o px.png 2>/dev/null && stats px.png Min; }  # pixel FILE X Y: "R G B"

expect_status 0 "textured cube" -- meshtex-render cube.obj --albedo bumps.png --size 256x256 --samples 2 -o cube.png --report r.json --depfile r.d
oiiotool --info cube.png | grep -q "256 x  256, 3 channel, uint8 png" && pass "256x256 RGB 8-bit PNG" || fail "$(oiiotool --info cube.png)"
[ "$(json_get r.json 'd["render"]["triangles"]')" = 12 ] && pass "12 triangles" || fail "report: $(cat r.json)"
[ "$(json_get r.json 'd["render"]["fragments"]')" -gt 5000 ] && pass "fragments counted" || fail "report: $(cat r.json)"
json_get r.json '"render" in d["stages"] and "mipmap" in d["stages"]' | grep -q True && pass "stages timed" || fail "stages: $(cat r.json)"
[ "$(head -n1 r.d)" = "cube.png: cube.obj bumps.png" ] && pass "depfile names mesh and texture" || fail "depfile: $(cat r.d)"
# The corners are background: neutral grey 128 by default, or as asked.
[ "$(pixel cube.png 0 0)" = "128 128 128" ] &&
  pass "grey background" || fail "corner: $(pixel cube.png 0 0)"
expect_status 0 "background colour" -- meshtex-render cube.obj --size 64x48 --background 10,200,30 -o bg.png
[ "$(pixel bg.png 0 0)" = "10 200 30" ] &&
  pass "background 10,200,30" || fail "corner: $(pixel bg.png 0 0)"

# The golden image: a tolerance, so the last bit may change and a real
# change fails.
meshtex-diff -q "$SAMPLES/golden/cube-render.png" cube.png --fail 0.02 --fail-percent 0.5 && pass "matches the golden image" ||
  fail "differs from samples/golden/cube-render.png"
expect_status 0 "another view" -- meshtex-render cube.obj --albedo bumps.png --size 256x256 --samples 2 --view 120,40 -o turned.png
meshtex-diff -q "$SAMPLES/golden/cube-render.png" turned.png --fail 0.02 --fail-percent 0.5 >/dev/null 2>&1 &&
  fail "a different view matched the golden image" || pass "a different view fails the comparison"

for sampler in nearest bilinear trilinear anisotropic; do
  expect_status 0 "sampler $sampler" -- meshtex-render cube.obj --albedo bumps.png --size 128x128 --sampler $sampler --wrap mirror -o s-$sampler.png
done
cmp -s s-nearest.png s-trilinear.png && fail "nearest equals trilinear" || pass "samplers differ"
expect_status 0 "uv checker" -- meshtex-render cube.obj --uv-checker=8 --size 128x128 -o checker.png
expect_status 0 "normals" -- meshtex-render cube.obj --normals --size 128x128 --view 0,0 -o normals.png
# Looking straight at the +z face: its normal (0, 0, 1) is (128, 128, 255).
[ "$(pixel normals.png 64 64)" = "128 128 255" ] &&
  pass "+z normal is (128, 128, 255)" || fail "centre: $(pixel normals.png 64 64)"
expect_status 0 "wireframe" -- meshtex-render cube.obj --wireframe --size 128x128 -o wire.png
expect_status 0 "plain" -- meshtex-render cube.obj --samples 1 --size 128x128 -o plain.png
[ "$(stats wire.png Min | cut -d' ' -f1)" -lt "$(stats plain.png Min | cut -d' ' -f1)" ] && pass "wireframe draws dark lines" ||
  fail "wire min $(stats wire.png Min), plain $(stats plain.png Min)"
expect_status 0 "supersampled" -- meshtex-render cube.obj --samples 2 --size 128x128 -o aa.png
cmp -s aa.png plain.png && fail "--samples 2 changed nothing" || pass "--samples 2 smooths the edges"
expect_status 0 "EXR in linear light" -- meshtex-render cube.obj --size 32x32 -o lin.exr
oiiotool --info lin.exr | grep -q "half" && pass "half EXR" || fail "$(oiiotool --info lin.exr)"
cat cube.obj | meshtex-render --size 64x64 --image-format png > piped.png && cmp -s piped.png <(meshtex-render cube.obj --size 64x64 -o - --image-format png) &&
  pass "pipes" || fail "pipes"

# Bump versus normal map: the normals rendered from --bump h.png and from
# meshtex-normalmap's bake of the same h.png (in the tangent frames it wrote)
# agree closely.
meshtex-normalmap bumps.png --mesh cube.obj --height-range 0.5 -o cube-n.png --write-tangents cube-t.glb -q
expect_status 0 "normal map" -- meshtex-render cube-t.glb --normal-map cube-n.png --normals --size 128x128 -o nm.png
expect_status 0 "bump map" -- meshtex-render cube-t.glb --bump bumps.png --bump-scale 0.5 --normals --size 128x128 -o bump.png
expect_status 0 "flat" -- meshtex-render cube-t.glb --normals --size 128x128 -o flat.png
psnr() { meshtex-diff "$1" "$2" 2>/dev/null | sed -n 's/.*psnr \([0-9.]*\) dB.*/\1/p'; }
python3 -c "import sys; sys.exit(not float(sys.argv[1]) > 38)" "$(psnr nm.png bump.png)" && pass "bump and normal map agree: $(psnr nm.png bump.png) dB" ||
  fail "bump vs normal map: $(psnr nm.png bump.png) dB"
python3 -c "import sys; sys.exit(not float(sys.argv[1]) < 32)" "$(psnr flat.png bump.png)" && pass "the bumps show: $(psnr flat.png bump.png) dB from flat" ||
  fail "bump barely differs from flat: $(psnr flat.png bump.png) dB"
expect_status 0 "normal map, DirectX" -- meshtex-render cube-t.glb --normal-map cube-n.png --y-down --normals --size 128x128 -o nm-dx.png
cmp -s nm.png nm-dx.png && fail "--y-down changed nothing" || pass "--y-down flips green"
expect_status 0 "sky reflection" -- meshtex-render cube.obj --reflect 0.5 --size 64x64 -o sky.png
oiiotool --pattern fill:top=0.1,0.2,0.9:bottom=0.9,0.5,0.1 128x64 3 -d uint8 -o env.png
oiiotool --pattern constant:color=0.2,0.8,0.2 64x48 3 -d uint8 -o cross.png
expect_status 0 "latitude-longitude environment" -- meshtex-render cube.obj --reflect 1 --environment env.png --size 64x64 -o env-r.png --depfile env.d
grep -q "env.png" env.d && pass "depfile names the environment" || fail "depfile: $(cat env.d)"
expect_status 0 "cube cross environment" -- meshtex-render cube.obj --reflect 1 --environment cross.png --size 64x64 --view 0,0 -o cross-r.png
[ "$(pixel cross-r.png 32 32)" = "51 204 51" ] && pass "a mirror shows the constant cross" || fail "mirror centre: $(pixel cross-r.png 32 32)"
oiiotool --pattern constant:color=0.5 50x30 3 -d uint8 -o odd.png
expect_status 3 "environment of another shape" -- meshtex-render cube.obj --reflect 1 --environment odd.png -o x.png
expect_one_error_line meshtex-render
expect_status 3 "bump map on a mesh without UVs" -- meshtex-render nouv.obj --bump bumps.png -o x.png

# Specular and shininess maps, shadows, refraction, the environment as
# background, seams and contact sheets.
oiiotool --pattern constant:color=0 16x16 3 -d uint8 -o black.png
# A black shininess map is exponent 2: a broad highlight over every lit face.
expect_status 0 "shininess map" -- meshtex-render cube.obj --shininess black.png --size 128x128 -o broad.png
cmp -s broad.png plain.png && fail "--shininess changed nothing" || pass "--shininess changes the highlight"
expect_status 0 "black specular map" -- meshtex-render cube.obj --shininess black.png --specular black.png --size 128x128 -o spec-black.png --depfile spec.d
grep -q "cube.obj black.png" spec.d && pass "depfile names the maps" || fail "depfile: $(cat spec.d)"
cmp -s spec-black.png broad.png && fail "a black specular map left the highlight" || pass "a black specular map removes the highlight"
[ "$(stats spec-black.png Max | cut -d' ' -f1)" -lt "$(stats broad.png Max | cut -d' ' -f1)" ] && pass "and darkens it" ||
  fail "max $(stats spec-black.png Max) vs $(stats broad.png Max)"
expect_status 0 "shadows" -- meshtex-render cube.obj --shadows --shadow-size 512 --size 128x128 -o shadows.png
expect_status 0 "refraction" -- meshtex-render cube.obj --refract 1.5 --environment env.png --size 64x64 -o glass.png
expect_status 0 "environment background" -- meshtex-render cube.obj --background environment --environment cross.png --size 64x64 -o envbg.png
[ "$(pixel envbg.png 0 0)" = "51 204 51" ] && pass "the background shows the constant environment" || fail "corner: $(pixel envbg.png 0 0)"
expect_status 0 "sky background and refraction" -- meshtex-render cube.obj --refract 1 --background environment --size 64x64 -o sky-bg.png
expect_status 0 "seams" -- meshtex-render cube.obj --show-seams --size 128x128 -o seams.png
[ "$(stats seams.png Max | cut -d' ' -f1)" -gt "$(stats seams.png Max | cut -d' ' -f2)" ] && pass "seams in magenta" ||
  fail "seams max $(stats seams.png Max)"
expect_status 0 "contact sheet" -- meshtex-render cube.obj --views 4 --gutter 2 --size 64x48 -o sheet.png --report sheet.json
oiiotool --info sheet.png | grep -q "130 x   98" && pass "2 x 2 cells of 64x48, 2 px apart" || fail "$(oiiotool --info sheet.png)"
[ "$(json_get sheet.json 'd["render"]["views"]')" = 4 ] && pass "views reported" || fail "report: $(cat sheet.json)"
expect_status 0 "the sheet's second view alone" -- meshtex-render cube.obj --view 120,20 --size 64x48 -o view120.png
oiiotool sheet.png --cut 64x48+66+0 -o cell1.png
oiiotool cell1.png view120.png --diff >/dev/null 2>&1 && pass "cell 1 equals --view 120,20" || fail "cell 1 differs from --view 120,20"
expect_status 3 "missing environment" -- meshtex-render cube.obj --refract 1.5 --environment no-such.exr -o x.png
expect_one_error_line meshtex-render
expect_status 3 "missing specular map" -- meshtex-render cube.obj --specular no-such.png -o x.png
expect_one_error_line meshtex-render
expect_status 3 "seams on a mesh without UVs" -- meshtex-render nouv.obj --show-seams -o x.png
expect_one_error_line meshtex-render

for view in "--albedo bumps.png --sampler anisotropic" "--uv-checker=4 --wireframe --samples 2" \
            "--shadows --specular bumps.png --show-seams --samples 2" "--refract 1.3 --background environment"; do
  meshtex-render --threads 1 cube.obj $view --size 200x150 -o t1.png && meshtex-render --threads 2 cube.obj $view --size 200x150 -o t2.png
  cmp -s t1.png t2.png && pass "identical for 1 and 2 threads ($view)" || fail "thread count changed the output ($view)"
done

# Bad flags: exit 2 with one error line, before any input is read (the mesh
# here does not exist).
for flags in "--size 0x10" "--size 12y" "--size 10x10x" "--view 10" "--view 0,91" "--fov 0" "--fov 180" "--distance 0" \
             "--background 1,2" "--background 0,0,256" "--sampler cubic" "--wrap border" "--uv-checker=0" "--samples 3" \
             "--normals --uv-checker=4" "--albedo bumps.png --normals" "--no-such-flag" \
             "--bump bumps.png --normal-map bumps.png" "--y-down" "--bump-scale 2" "--environment env.png" \
             "--reflect 1.5" "--reflect -1" "--size 16384x100 --samples 4" "--refract 0" "--refract 11" \
             "--reflect 0.5 --refract 1.5" "--shadows --shadow-size 8" "--shadow-size 512" "--views 0" "--views 65" \
             "--gutter 3" "--views 4 --gutter -1" "--background environment,1" "--background 1,2,3,4" \
             "--views 64 --size 8192x8192"; do
  expect_status 2 "bad flags: $flags" -- meshtex-render no-such.obj $flags -o x.png
  expect_one_error_line meshtex-render
done
expect_status 2 "no output format" -- meshtex-render cube.obj
expect_status 3 "missing mesh" -- meshtex-render no-such.obj -o x.png
expect_one_error_line meshtex-render
expect_status 3 "missing texture" -- meshtex-render cube.obj --albedo no-such.png -o x.png
expect_one_error_line meshtex-render
expect_status 3 "texture on a mesh without UVs" -- meshtex-render nouv.obj --albedo bumps.png -o x.png
grep -q "nouv.obj" err.txt && pass "names the mesh" || fail "no mesh name in: $(cat err.txt)"
expect_status 0 "no UVs needed without a texture" -- meshtex-render nouv.obj --size 32x32 -o nouv.png
[ ! -e x.png ] && pass "no partial output" || fail "x.png written"
validate_gltf "the tangent GLB" cube-t.glb
finish
