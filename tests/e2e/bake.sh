# meshtex-bake end to end: grey data and ramped colour in PNG, EXR and TIFF
# depths, the report, pipes, thread-count independence, the preview, the
# render agreement with meshtex-render --solid, and one-line errors with the
# documented statuses and no partial output.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" .
info() { oiiotool --info -v "$1" 2>/dev/null; }

expect_status 0 "default bake" -- meshtex-bake cube.obj -o grey.png --size 256 --report r.json
info grey.png | grep -q "256 x  256, 1 channel, uint8" && pass "256x256 grey uint8" || fail "$(info grey.png | head -2)"
[ "$(json_get r.json 'd["bake"]["samples"]')" = 2 ] && pass "2x2 samples by default" || fail "report: $(cat r.json)"
[ "$(json_get r.json 'd["bake"]["texture"]')" = "marble(p)" ] && pass "marble by default" || fail "report: $(cat r.json)"
[ "$(json_get r.json 'd["bake"]["covered_texels"] + d["bake"]["gutter_texels"] + d["bake"]["filled_texels"]')" = 65536 ] &&
  pass "every texel accounted for" || fail "report: $(cat r.json)"
python3 -c "import json,sys; e=json.load(open('r.json'))['bake']['error_estimate']; sys.exit(0 if 0 < e < 0.05 else 1)" &&
  pass "error estimate reported" || fail "estimate: $(cat r.json)"

expect_status 0 "ramped colour PNG" -- meshtex-bake cube.obj --texture wood --ramp wood --size 128x64 -o wood.png
info wood.png | grep -q "128 x   64, 3 channel, uint8" && pass "128x64 RGB" || fail "$(info wood.png | head -2)"
expect_status 0 "half EXR by default" -- meshtex-bake cube.obj --ramp marble --size 64 -o m.exr
info m.exr | grep -q "half" && pass "half EXR" || fail "$(info m.exr | head -3)"
expect_status 0 "float EXR" -- meshtex-bake cube.obj --size 64 --bits 32 -o g.exr
info g.exr | grep -q "float" && pass "float EXR" || fail "$(info g.exr | head -3)"
expect_status 0 "16-bit PNG" -- meshtex-bake cube.obj --size 64 --bits 16 -o g16.png
info g16.png | grep -q "uint16" && pass "uint16 PNG" || fail "$(info g16.png | head -3)"
# Scalar data is unclamped in float files: 4 + x spans 3.5 .. 4.5 on the cube.
expect_status 0 "unclamped data" -- meshtex-bake cube.obj --texture '4 + x' --size 64 --bits 32 -o big.exr
max=$(oiiotool big.exr --printstats 2>/dev/null | grep "Stats Max" | awk '{print $3}')
python3 -c "import sys; sys.exit(0 if float('$max') > 4.4 else 1)" && pass "EXR keeps values above 1 ($max)" || fail "max $max"

expect_status 0 "tolerance" -- meshtex-bake cube.obj --size 128 --tolerance 0.001 -o t.png --report t.json
python3 -c "import json,sys; b=json.load(open('t.json'))['bake']; sys.exit(0 if b['error_estimate'] <= 0.001 and b['samples'] >= 2 else 1)" &&
  pass "tolerance met: $(json_get t.json 'd["bake"]["samples"]')x, estimate $(json_get t.json 'd["bake"]["error_estimate"]')" ||
  fail "tolerance: $(cat t.json)"

meshtex-bake --threads 1 cube.obj --size 200x120 --ramp granite --texture granite -o a.png &&
  meshtex-bake --threads 2 cube.obj --size 200x120 --ramp granite --texture granite -o b.png
cmp -s a.png b.png && pass "identical for 1 and 2 threads" || fail "thread count changed the output"
cat cube.obj | meshtex-bake --size 64 --image-format png > piped.png && meshtex-bake cube.obj --size 64 -o file.png &&
  cmp -s piped.png file.png && pass "pipe in and out" || fail "pipe"
expect_status 0 "depfile" -- meshtex-bake cube.obj --size 32 -o d.png --depfile d.d
[ "$(head -n1 d.d)" = "d.png: cube.obj" ] && pass "depfile names the mesh" || fail "depfile: $(cat d.d)"

expect_status 0 "preview" -- meshtex-bake cube.obj --size 128 --ramp marble -o pm.png --also-render preview.png
info preview.png | grep -q "512 x  512, 3 channel" && pass "512x512 preview" || fail "$(info preview.png | head -2)"

# The bake rendered as an albedo against the texture evaluated per pixel.
meshtex-bake cube.obj --ramp marble --texture 'marble(p, 1, 4, 2, 3)' -o cube-m.png &&
  meshtex-render cube.obj --albedo cube-m.png --samples 4 --sampler anisotropic --size 256x256 -o via-bake.png &&
  meshtex-render cube.obj --solid 'marble(p, 1, 4, 2, 3)' --solid-ramp marble --samples 4 --size 256x256 -o direct.png &&
  meshtex-diff via-bake.png direct.png --report diff.json >/dev/null 2>&1
psnr=$(json_get diff.json 'd["diff"]["psnr"]')
python3 -c "import sys; sys.exit(0 if float('$psnr') > 35 else 1)" && pass "render of the bake vs --solid: $psnr dB" ||
  fail "render agreement $psnr dB"

# Errors: one line, documented status, no output left behind.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
expect_status 3 "mesh without UVs" -- meshtex-bake nouv.obj -o x.png
expect_one_error_line meshtex-bake
grep -q "nouv.obj" err.txt && grep -q "UV" err.txt && pass "names the file and the UVs" || fail "$(cat err.txt)"
expect_status 2 "bad expression" -- meshtex-bake cube.obj --texture 'marble(p) + * 2' -o x.png
expect_one_error_line meshtex-bake
grep -q "column 13" err.txt && pass "names the column" || fail "$(cat err.txt)"
expect_status 2 "unknown texture" -- meshtex-bake cube.obj --texture marbel -o x.png
expect_status 2 "bad ramp" -- meshtex-bake cube.obj --ramp '0:ff00' -o x.png
expect_one_error_line meshtex-bake
expect_status 2 "8-bit EXR" -- meshtex-bake cube.obj --bits 8 -o x.exr
expect_status 2 "bad size" -- meshtex-bake cube.obj --size 0x4 -o x.png
expect_status 2 "samples out of range" -- meshtex-bake cube.obj --samples 17 -o x.png
expect_status 2 "samples with tolerance" -- meshtex-bake cube.obj --samples 2 --tolerance 0.01 -o x.png
expect_status 2 "render: bad --solid expression" -- meshtex-render cube.obj --solid 'sin(x' -o x.png
expect_one_error_line meshtex-render
grep -q "column" err.txt && pass "render names the column" || fail "$(cat err.txt)"
expect_status 2 "render: --solid with --albedo" -- meshtex-render cube.obj --solid marble --albedo grey.png -o x.png
head -c 200 cube.obj > truncated.obj
expect_status 3 "truncated mesh" -- meshtex-bake truncated.obj --size 32 -o x.png
expect_one_error_line meshtex-bake
head -c 3000 /dev/urandom > garbage.obj
expect_status 3 "garbage mesh" -- meshtex-bake garbage.obj --size 32 -o x.png
expect_status 3 "missing mesh" -- meshtex-bake none.obj -o x.png
[ ! -e x.png ] && [ ! -e x.exr ] && pass "no partial output" || fail "an output was left behind"
finish
