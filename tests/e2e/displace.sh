# meshtex-displace end to end: file and pipe input and output, heights from
# 16-bit PNG and float PFM files, the report's figures, one-line errors with
# the documented statuses.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" .

# Height maps written here with Python's standard library, as 16-bit PNG
# and float PFM (rows stored bottom to top): ramps whose texel (i, j) holds
# i / 3, a constant 0.5 (exact only in float), one NaN at texel (2, 1).
python3 - <<'PY'
import struct, zlib
def png16(path, w, h, f):
    raw = b''.join(b'\0' + b''.join(struct.pack('>H', round(65535 * f(i, j))) for i in range(w)) for j in range(h))
    chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 16, 0, 0, 0, 0))
                           + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
def pfm(path, w, h, f):
    data = b''.join(struct.pack('<f', f(i, j)) for j in reversed(range(h)) for i in range(w))
    open(path, 'wb').write(b'Pf\n%d %d\n-1.0\n' % (w, h) + data)
png16('ramp.png', 4, 2, lambda i, j: i / 3)
pfm('ramp.pfm', 4, 2, lambda i, j: i / 3)
pfm('half.pfm', 2, 2, lambda i, j: 0.5)
pfm('nan.pfm', 3, 2, lambda i, j: float('nan') if (i, j) == (2, 1) else 0.25)
PY
# A unit square with UV = xy, its corners on the centres of texels 0 and 3.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0.125 0\nvt 0.875 0\nvt 0.875 1\nvt 0.125 1\nf 1/1 2/2 3/3 4/4\n' > square.obj

z_values() { grep '^v ' "$1" | awk '{print $4}' | tr '\n' ' '; }
for map in ramp.png ramp.pfm; do
  expect_status 0 "square displaced by $map" -- meshtex-displace square.obj --height $map --scale 3 -o sq.obj --report r.json
  [ "$(z_values sq.obj)" = "0 3 3 0 " ] && pass "$map: heights at texel centres" || fail "$map: z = $(z_values sq.obj)"
  [ "$(json_get r.json 'd["displace"]["max_displacement"]')" = 3.0 ] && pass "max displacement" || fail "max: $(json_get r.json 'd["displace"]')"
  [ "$(json_get r.json 'd["displace"]["displacement_bound"]')" = 3.0 ] && pass "bound" || fail "bound: $(json_get r.json 'd["displace"]')"
done
# z = 3x: normal (-3, 0, 1) / sqrt(10)
grep -q '^vn -0.9486832980505138 0 0.31622776601683794$' sq.obj && pass "normals recomputed for the slope" || fail "normals: $(grep '^vn' sq.obj | head -1)"

expect_status 0 "cube, midlevel and report" -- meshtex-displace cube.obj --height half.pfm --midlevel 0.25 --scale 0.4 -o c.obj --report c.json
[ "$(json_get c.json 'd["displace"]["max_displacement"]')" = 0.1 ] && pass "0.4 * (0.5 - 0.25)" || fail "max: $(json_get c.json 'd["displace"]')"
[ "$(json_get c.json 'd["displace"]["seam_vertices"]')" = 6 ] && pass "cube seam vertices" || fail "seams: $(json_get c.json 'd["displace"]')"
[ "$(json_get c.json 'd["counts"]["faces"]')" = 6 ] && pass "faces" || fail "faces"
meshtex-info --json c.obj > info.json
[ "$(json_get info.json 'd["topology"]["boundary_edges"]')" = 0 ] && pass "still closed" || fail "a crack opened"

expect_status 0 "levels 2 first" -- meshtex-displace --levels 2 cube.obj --height half.pfm -o c2.obj --report c2.json
[ "$(json_get c2.json 'd["counts"]["faces"]')" = 96 ] && pass "96 faces" || fail "faces: $(json_get c2.json 'd["counts"]')"
expect_status 3 "loop scheme on quads" -- meshtex-displace --levels 1 --scheme loop cube.obj --height half.pfm -o x.obj
expect_one_error_line meshtex-displace
grep -q "face 0" err.txt && pass "names the face" || fail "no face in: $(cat err.txt)"
expect_status 0 "mesh normals" -- meshtex-displace --normals mesh cube.obj --height half.pfm -o n.obj

expect_status 0 "tolerance" -- meshtex-displace --tolerance 0.003 cube.obj --height ramp.pfm --scale 0.1 -o t.obj --report t.json
python3 - t.json <<'PY' && pass "tolerance met, estimated, fewer faces than uniform" || fail "tolerance report: $(cat t.json)"
import json, sys
d = json.load(open(sys.argv[1]))
s, c = d["displace"], d["counts"]
assert s["tolerance_met"] and 0 < s["max_error"] <= s["tolerance"] == 0.003, s
assert c["faces"] <= s["uniform_faces"], (c, s)
PY
meshtex-info --json t.obj > tinfo.json
[ "$(json_get tinfo.json 'd["topology"]["boundary_edges"]')" = 0 ] && pass "tolerance output closed" || fail "a crack opened"
expect_status 1 "face budget stops the tolerance" -- meshtex-displace --tolerance 1e-5 --max-faces 2000 cube.obj --height ramp.pfm --scale 0.1 -o budget.obj --report b.json
[ "$(json_get b.json 'd["displace"]["budget_exceeded"] and not d["displace"]["tolerance_met"] and d["counts"]["faces"] <= 2000')" = True ] \
  && pass "report: over budget, within it" || fail "budget report: $(cat b.json)"
expect_status 0 "best effort" -- meshtex-displace --tolerance 1e-5 --max-faces 2000 --best-effort cube.obj --height ramp.pfm --scale 0.1 -o best.obj
expect_status 2 "tolerance with nearest" -- meshtex-displace --tolerance 0.01 --filter nearest cube.obj --height ramp.pfm -o x.obj
expect_one_error_line meshtex-displace
expect_status 2 "tolerance with levels" -- meshtex-displace --tolerance 0.01 --levels 1 cube.obj --height ramp.pfm -o x.obj
expect_status 2 "tolerance with mesh normals" -- meshtex-displace --tolerance 0.01 --normals mesh cube.obj --height ramp.pfm -o x.obj
expect_status 2 "relative without a tolerance" -- meshtex-displace --tolerance-relative cube.obj --height ramp.pfm -o x.obj

expect_status 0 "depfile" -- meshtex-displace square.obj --height ramp.png -o d.obj --depfile d.d
[ "$(head -n1 d.d)" = "d.obj: square.obj ramp.png" ] && pass "depfile names the mesh and the image" || fail "depfile: $(cat d.d)"
cat square.obj | meshtex-displace --height ramp.png --output-format ply > piped.ply && [ -s piped.ply ] && pass "pipe" || fail "pipe"
meshtex-displace --threads 1 cube.obj --height ramp.png -o a.obj && meshtex-displace --threads 2 cube.obj --height ramp.png -o b.obj
cmp -s a.obj b.obj && pass "identical for 1 and 2 threads" || fail "thread count changed the output"

printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
expect_status 3 "mesh without UVs" -- meshtex-displace nouv.obj --height ramp.png -o x.obj
expect_one_error_line meshtex-displace
grep -q "nouv.obj" err.txt && pass "names the mesh" || fail "no mesh name in: $(cat err.txt)"
expect_status 3 "NaN height" -- meshtex-displace square.obj --height nan.pfm -o x.obj
expect_one_error_line meshtex-displace
grep -q "nan.pfm.*texel (2, 1)" err.txt && pass "names the image and texel" || fail "no texel in: $(cat err.txt)"
expect_status 3 "mesh normals absent" -- meshtex-displace --normals mesh square.obj --height ramp.png -o x.obj
expect_one_error_line meshtex-displace
head -c 60 ramp.png > corrupt.png
expect_status 3 "corrupt PNG" -- meshtex-displace square.obj --height corrupt.png -o x.obj
# libpng prints its own "libpng error" lines first; ours is the last (a
# sanitizer build appends its suppression summary, which starts with dashes).
sed '/^-----/,$d' err.txt | tail -n 1 | grep -q "^meshtex-displace: error: corrupt.png: " && pass "last line is ours" || fail "corrupt PNG: $(cat err.txt)"
expect_status 3 "missing image" -- meshtex-displace square.obj --height no-such.png -o x.obj
expect_one_error_line meshtex-displace
[ ! -e x.obj ] && pass "no partial output" || fail "x.obj written"

expect_status 2 "no --height" -- meshtex-displace square.obj -o x.obj
expect_status 2 "unknown filter" -- meshtex-displace square.obj --height ramp.png --filter sinc -o x.obj
expect_status 2 "unknown wrap" -- meshtex-displace square.obj --height ramp.png --wrap border -o x.obj
expect_status 2 "levels out of range" -- meshtex-displace --levels 11 square.obj --height ramp.png -o x.obj
expect_status 2 "channel the image lacks" -- meshtex-displace --channel 1 square.obj --height ramp.png -o x.obj
expect_one_error_line meshtex-displace
# An 8-bit map works but warns that it bands; a 16-bit one does not.
python3 - <<'PY'
import struct, zlib
raw = b''.join(b'\0' + bytes(64 * i for i in range(4)) for j in range(2))
chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
open('ramp8.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 4, 2, 8, 0, 0, 0, 0))
                              + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
PY
expect_status 0 "8-bit height map" -- meshtex-displace square.obj --height ramp8.png -o sq8.obj
grep -q "^meshtex-displace: warning: ramp8.png: an 8-bit height map bands" err.txt && pass "8-bit warns" || fail "no banding warning: $(cat err.txt)"
expect_status 0 "16-bit height map" -- meshtex-displace square.obj --height ramp.png -o sq16.obj
[ ! -s err.txt ] && pass "16-bit is quiet" || fail "16-bit warned: $(cat err.txt)"
finish
