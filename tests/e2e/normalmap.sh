# meshtex-normalmap end to end: flat, ramp and tiling maps from 16-bit PNG
# and float PFM files, orientation, depths and formats, pipes, the report,
# one-line errors with the documented statuses.
source "$(dirname "$0")/lib/common.bash"

python3 - <<'PY'
import math, struct, zlib
def png16(path, w, h, f):
    raw = b''.join(b'\0' + b''.join(struct.pack('>H', round(65535 * f(i, j))) for i in range(w)) for j in range(h))
    chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 16, 0, 0, 0, 0))
                           + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
def pfm(path, w, h, f):
    data = b''.join(struct.pack('<f', f(i, j)) for j in reversed(range(h)) for i in range(w))
    open(path, 'wb').write(b'Pf\n%d %d\n-1.0\n' % (w, h) + data)
png16('flat.png', 16, 8, lambda i, j: 0.5)
png16('ramp_u.png', 16, 16, lambda i, j: i / 15)          # rises towards +u
png16('ramp_v.png', 16, 16, lambda i, j: (15 - j) / 15)   # rises towards +v (row 0 is the top)
pfm('waves.pfm', 64, 64, lambda i, j: 0.5 + 0.5 * math.sin(2 * math.pi * i / 16))
pfm('nan.pfm', 3, 2, lambda i, j: float('nan') if (i, j) == (2, 1) else 0.25)
PY
stats() { oiiotool "$1" --printstats 2>/dev/null | grep "Stats $2:" | sed 's/.*: //; s/ (of.*//'; }

expect_status 0 "flat map" -- meshtex-normalmap flat.png -o flat-n.png --report r.json
[ "$(stats flat-n.png Min)" = "128 128 255" ] && [ "$(stats flat-n.png Max)" = "128 128 255" ] &&
  pass "flat is (128, 128, 255)" || fail "flat: $(stats flat-n.png Min) .. $(stats flat-n.png Max)"
[ "$(json_get r.json 'd["normalmap"]["bits"]')" = 8 ] && pass "8 bits by default" || fail "report: $(cat r.json)"

expect_status 0 "ramp towards +u" -- meshtex-normalmap ramp_u.png --wrap clamp -o u.png
expect_status 0 "ramp towards +u, DirectX" -- meshtex-normalmap ramp_u.png --wrap clamp --y-down -o u-dx.png
for f in u.png u-dx.png; do
  red=$(stats $f Max | cut -d' ' -f1)
  [ "$red" -lt 128 ] && pass "$f: red below half" || fail "$f: red $red"
done
expect_status 0 "ramp towards +v" -- meshtex-normalmap ramp_v.png --wrap clamp -o v.png
expect_status 0 "ramp towards +v, DirectX" -- meshtex-normalmap ramp_v.png --wrap clamp --y-down -o v-dx.png
[ "$(stats v.png Max | cut -d' ' -f2)" -lt 128 ] && [ "$(stats v-dx.png Min | cut -d' ' -f2)" -gt 128 ] &&
  pass "green flips between OpenGL and DirectX" || fail "green: $(stats v.png Max) / $(stats v-dx.png Min)"

# A 16-texel wave of slope pi/16 * 2: depths and formats.
expect_status 0 "16-bit PNG" -- meshtex-normalmap waves.pfm -o w16.png --bits 16
oiiotool --info w16.png | grep -q "uint16" && pass "uint16 PNG" || fail "$(oiiotool --info w16.png)"
expect_status 0 "half EXR by default" -- meshtex-normalmap waves.pfm -o w.exr
oiiotool --info w.exr | grep -q "half" && pass "half EXR" || fail "$(oiiotool --info w.exr)"
expect_status 0 "float TIFF" -- meshtex-normalmap waves.pfm -o w.tif --bits 32
oiiotool --info w.tif | grep -q "float" && pass "float TIFF" || fail "$(oiiotool --info w.tif)"
cat waves.pfm | meshtex-normalmap --image-format png > piped.png && cmp -s piped.png <(meshtex-normalmap waves.pfm -o - --image-format png) &&
  pass "pipe" || fail "pipe"
meshtex-normalmap --threads 1 waves.pfm -o a.png && meshtex-normalmap --threads 2 waves.pfm -o b.png
cmp -s a.png b.png && pass "identical for 1 and 2 threads" || fail "thread count changed the output"
expect_status 0 "depfile" -- meshtex-normalmap waves.pfm -o d.png --depfile d.d
[ "$(head -n1 d.d)" = "d.png: waves.pfm" ] && pass "depfile names the height map" || fail "depfile: $(cat d.d)"

# Mesh mode on the sample cube (UVs with seams): a map, the tangents it was
# baked in, and the documented refusals.
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
expect_status 0 "mesh mode" -- meshtex-normalmap bumps.png --mesh cube.obj --height-range 0.05 -o cube-n.png --write-tangents cube-t.glb --report m.json
[ "$(json_get m.json 'd["normalmap"]["space"]')" = tangent ] && pass "tangent space by default" || fail "report: $(cat m.json)"
[ "$(json_get m.json 'd["normalmap"]["covered_texels"]')" -gt 1000 ] && pass "layout covered" || fail "covered: $(cat m.json)"
validate_gltf "tangents GLB" cube-t.glb
meshtex-info --json cube-t.glb > t.json
[ "$(json_get t.json 'd["attributes"]["tangent"]')" = True ] && pass "tangents written" || fail "no tangents: $(cat t.json)"
expect_status 0 "object space" -- meshtex-normalmap bumps.png --mesh cube.obj --space object -o cube-o.png
cmp -s cube-n.png cube-o.png && fail "object space equals tangent space" || pass "object space differs"
meshtex-normalmap --threads 1 bumps.png --mesh cube.obj -o m1.png && meshtex-normalmap --threads 2 bumps.png --mesh cube.obj -o m2.png
cmp -s m1.png m2.png && pass "mesh mode identical for 1 and 2 threads" || fail "thread count changed the mesh-mode output"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
expect_status 3 "mesh without UVs" -- meshtex-normalmap bumps.png --mesh nouv.obj -o x.png
expect_one_error_line meshtex-normalmap
grep -q "nouv.obj" err.txt && pass "names the mesh" || fail "no mesh name in: $(cat err.txt)"
expect_status 2 "space without a mesh" -- meshtex-normalmap bumps.png --space object -o x.png
expect_status 2 "tangents in object space" -- meshtex-normalmap bumps.png --mesh cube.obj --space object --write-tangents t.glb -o x.png
expect_status 2 "texel size with a mesh" -- meshtex-normalmap bumps.png --mesh cube.obj --texel-size 2 -o x.png
expect_status 2 "negative padding" -- meshtex-normalmap bumps.png --mesh cube.obj --padding -1 -o x.png

expect_status 3 "NaN height" -- meshtex-normalmap nan.pfm -o x.png
expect_one_error_line meshtex-normalmap
grep -q "nan.pfm.*texel (2, 1)" err.txt && pass "names the image and texel" || fail "no texel in: $(cat err.txt)"
expect_status 3 "missing image" -- meshtex-normalmap no-such.png -o x.png
expect_one_error_line meshtex-normalmap
[ ! -e x.png ] && pass "no partial output" || fail "x.png written"
expect_status 2 "8 bits in EXR" -- meshtex-normalmap waves.pfm -o x.exr --bits 8
expect_one_error_line meshtex-normalmap
expect_status 2 "float in PNG" -- meshtex-normalmap waves.pfm -o x.png --bits 32
expect_status 2 "size and texel size" -- meshtex-normalmap waves.pfm -o x.png --extent 2 --texel-size 1
expect_status 2 "zero texel size" -- meshtex-normalmap waves.pfm -o x.png --texel-size 0
expect_status 2 "standard output without a format" -- meshtex-normalmap waves.pfm
expect_status 2 "unknown filter" -- meshtex-normalmap waves.pfm -o x.png --filter laplace
expect_status 2 "channel the image lacks" -- meshtex-normalmap waves.pfm -o x.png --channel 2
finish
