# meshtex-bake --from end to end: LOW is the sample cube with a fresh atlas,
# HIGH that cube subdivided and displaced by the sample bumps, both made by
# the programs themselves. Outputs by pattern and by one -o per map, usage
# errors, bad LOW, HIGH and cage files (exit 3, one line, no output), rays
# that all miss (exit 1, or --allow-misses and a mask counted by oiiotool),
# thread-count independence, the report, the depfile, --help, and albedo
# transferred from a texture file and from HIGH's own material.
source "$(dirname "$0")/lib/common.bash"
info() { oiiotool --info -v "$1" 2>/dev/null; }
# psnr_at_least FLOOR DESCRIPTION REFERENCE OTHER: meshtex-diff's PSNR.
psnr_at_least() {
  meshtex-diff "$3" "$4" --report psnr.json >/dev/null 2>&1
  local psnr; psnr=$(json_get psnr.json 'd["diff"]["psnr"]')
  python3 -c "import sys; sys.exit(0 if float('$psnr') >= $1 else 1)" && pass "$2: $psnr dB (floor $1)" ||
    fail "$2: $psnr dB, floor $1"
}

meshtex-atlas -q --replace "$SAMPLES/cube.obj" -o low.obj &&
  meshtex-displace -q --levels 4 --scheme bilinear --scale 0.05 --midlevel 0.5 --height "$SAMPLES/bumps.png" \
    low.obj -o high.obj || { fail "making LOW and HIGH"; finish; }
# A cage: LOW's vertices pushed out 10% from the cube's centre.
awk '/^v / {printf "v %.9g %.9g %.9g\n", 0.5 + ($2 - 0.5) * 1.1, 0.5 + ($3 - 0.5) * 1.1, 0.5 + ($4 - 0.5) * 1.1; next}
     {print}' low.obj > cage.obj

# Outputs: a {map} pattern, and one -o per map, the same images.
expect_status 0 "pattern" -- meshtex-bake low.obj --from high.obj --map normal,height,ao --ao-rays 16 --size 64 \
  -o 'p_{map}.png' --report r.json
for m in normal height ao; do
  [ -s "p_$m.png" ] || fail "no p_$m.png"
done
info p_normal.png | grep -q "64 x   64, 3 channel, uint8" && info p_height.png | grep -q "64 x   64, 1 channel" &&
  info p_ao.png | grep -q "64 x   64, 1 channel" && pass "pattern: one image per map" ||
  fail "pattern outputs: $(ls p_*)"
expect_status 0 "one -o per map" -- meshtex-bake low.obj --from high.obj --map normal,height,ao --ao-rays 16 --size 64 \
  -o n.png -o h.png -o a.png
cmp -s n.png p_normal.png && cmp -s h.png p_height.png && cmp -s a.png p_ao.png &&
  pass "one -o per map in --map order" || fail "-o per map differs from the pattern's"
expect_status 2 "too few -o" -- meshtex-bake low.obj --from high.obj --map normal,height -o x.png
expect_one_error_line meshtex-bake
grep -q "2 maps need one -o each (1 given)" err.txt && pass "says how many -o" || fail "$(cat err.txt)"
expect_status 2 "too many -o" -- meshtex-bake low.obj --from high.obj --map normal -o x.png -o y.png
expect_status 2 "unknown map" -- meshtex-bake low.obj --from high.obj --map normal,bumpiness -o 'x_{map}.png'
expect_one_error_line meshtex-bake
grep -q "'bumpiness'" err.txt && pass "names the map" || fail "$(cat err.txt)"
for flag in "--texture marble" "--ramp marble" "--gutter fold" "--tolerance 0.01" "--also-render p.png" \
            "--space object"; do
  expect_status 2 "$flag with --from" -- meshtex-bake low.obj --from high.obj $flag -o x.png
  grep -q -- "${flag%% *} excludes --from" err.txt || fail "$flag: $(cat err.txt)"
done
expect_status 2 "--map without --from" -- meshtex-bake low.obj --map height -o x.png
[ ! -e x.png ] && [ ! -e x_normal.png ] && pass "usage errors write nothing" || fail "an output was left behind"

# Bad input: exit 3, one line naming the file, nothing written.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
expect_status 3 "LOW without UVs" -- meshtex-bake nouv.obj --from high.obj -o x.png
expect_one_error_line meshtex-bake
grep -q "^meshtex-bake: error: nouv.obj: .*meshtex-atlas" err.txt && pass "names LOW and meshtex-atlas" ||
  fail "$(cat err.txt)"
meshtex-convert -q high.obj -o high.ply && meshtex-convert -q high.obj -o high.glb || fail "converting HIGH"
python3 -c "import random, sys; open(sys.argv[1], 'wb').write(random.Random(16).randbytes(3000))" garbage.bin
for ext in obj ply glb; do
  head -c 3000 "high.$ext" > "truncated.$ext"
  cp garbage.bin "garbage.$ext"
  for kind in truncated garbage; do
    expect_status 3 "HIGH $kind $ext" -- meshtex-bake low.obj --from "$kind.$ext" -o x.png
    expect_one_error_line meshtex-bake
    grep -q "^meshtex-bake: error: $kind.$ext: " err.txt || fail "does not name $kind.$ext: $(cat err.txt)"
  done
done
awk '/^v / && !done {print "v nan 0.5 0.5"; done = 1; next} {print}' high.obj > nan.obj
expect_status 3 "HIGH with a NaN vertex (OBJ)" -- meshtex-bake low.obj --from nan.obj -o x.png
expect_one_error_line meshtex-bake
# The same NaN in binary PLY, which has no text to refuse.
python3 - high.ply nan.ply <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], 'rb').read())
at = data.index(b'end_header\n') + len(b'end_header\n')
assert b'property double x' in data[:at]
data[at:at + 8] = struct.pack('<d', float('nan'))   # the first vertex's x
open(sys.argv[2], 'wb').write(data)
PY
expect_status 3 "HIGH with a NaN vertex (PLY)" -- meshtex-bake low.obj --from nan.ply -o x.png
expect_one_error_line meshtex-bake
grep -q "nan.ply: non-finite" err.txt && pass "says non-finite" || fail "$(cat err.txt)"
awk '/^f / && !done {done = 1; next} {print}' cage.obj > cage5.obj
expect_status 3 "cage with a face less" -- meshtex-bake low.obj --from high.obj --cage cage5.obj -o x.png
expect_one_error_line meshtex-bake
grep -q "^meshtex-bake: error: cage5.obj: .*topology" err.txt && pass "names the cage" || fail "$(cat err.txt)"
expect_status 3 "HIGH as the cage" -- meshtex-bake low.obj --from high.obj --cage high.obj -o x.png
grep -q "^meshtex-bake: error: high.obj: .*topology" err.txt && pass "names the cage" || fail "$(cat err.txt)"
expect_status 3 "missing HIGH" -- meshtex-bake low.obj --from none.obj -o x.png
[ ! -e x.png ] && pass "bad input writes nothing" || fail "x.png was left behind"

# A cage that works: its rays reach the corners LOW's face normals miss.
expect_status 0 "cage" -- meshtex-bake low.obj --from high.obj --cage cage.obj --size 64 -o c.png --report c.json
plain=$(json_get r.json 'd["transfer"]["missed_texels"]') caged=$(json_get c.json 'd["transfer"]["missed_texels"]')
[ "$(json_get c.json 'd["transfer"]["cage"]')" = True ] && [ "$caged" -lt "$plain" ] &&
  pass "cage: $caged missed texels against $plain without" || fail "cage: $caged missed, $plain without"

# Every ray missing: HIGH moved 100 units away.
awk '/^v / {printf "v %.9g %s %s\n", $2 + 100, $3, $4; next} {print}' high.obj > far.obj
expect_status 1 "every ray misses" -- meshtex-bake low.obj --from far.obj --map normal,height --size 64 -o 'f_{map}.png'
expect_one_error_line meshtex-bake
grep -q "far.obj: 2752 of 2752 covered texels (100%) had no hit" err.txt && grep -q -- "--allow-misses" err.txt &&
  pass "the miss figure and the way out" || fail "$(cat err.txt)"
[ ! -e f_normal.png ] && [ ! -e f_height.png ] && pass "no output when every ray missed" || fail "output left"
expect_status 0 "--allow-misses" -- meshtex-bake low.obj --from far.obj --map normal,height --size 64 \
  -o 'f_{map}.png' --allow-misses --miss-mask mask.png --report f.json
[ "$(json_get f.json 'd["transfer"]["miss_percent"]')" = 100.0 ] && pass "miss_percent 100" || fail "$(cat f.json)"
# The mask's 255 texels, counted by OpenImageIO, are the missed texels.
count_255() { oiiotool --dumpdata "$1" | awk '/^ *Pixel/ {n[$4]++} END {for (v in n) print v, n[v]}' | sort; }
count_255 mask.png > mask-values.txt
missed=$(json_get f.json 'd["transfer"]["missed_texels"]')
[ "$(awk '$1 == 255 {print $2}' mask-values.txt)" = "$missed" ] && [ "$(wc -l <mask-values.txt)" -eq 2 ] &&
  pass "mask: $missed texels of 255, the rest 0" || fail "mask values: $(cat mask-values.txt), missed $missed"
expect_status 0 "a mask with some misses" -- meshtex-bake low.obj --from high.obj --size 64 -o m.png \
  --miss-mask mask2.png --report m.json
some=$(json_get m.json 'd["transfer"]["missed_texels"]')
[ "$some" -gt 0 ] && [ "$(count_255 mask2.png | awk '$1 == 255 {print $2}')" = "$some" ] &&
  pass "mask: $some texels of 255" || fail "mask2: $(count_255 mask2.png), missed $some"

# Thread counts change nothing, ambient occlusion included.
for t in 1 2; do
  meshtex-bake -q --threads $t low.obj --from high.obj --map normal,ao,height --size 96 --samples 2 --ao-rays 16 \
    -o "t${t}_{map}.png" || fail "--threads $t"
done
for m in normal ao height; do
  cmp -s "t1_$m.png" "t2_$m.png" && pass "$m: identical for 1 and 2 threads" || fail "$m: thread count changed it"
done

# The report has every key the man page documents.
python3 - r.json <<'PY' && pass "report keys" || fail "report: $(cat r.json)"
import json, sys
t = json.load(open(sys.argv[1]))['transfer']
keys = """width height samples max_distance ao_distance ao_rays cage covered_texels gutter_texels filled_texels
          missed_texels missed_samples miss_percent overlapping_texels degenerate_uv_triangles primary_rays
          secondary_rays rays_per_second probe_texels refinement float_spacing""".split()
missing = [k for k in keys if k not in t]
missing += [f"maps/{m}/{k}" for m in ("normal", "height", "ao")
            for k in "file bits min max normalised error_estimate".split() if k not in t['maps'][m]]
if missing: sys.exit(print("missing:", missing))
assert t['maps']['height']['normalised'] is True and t['maps']['normal']['normalised'] is False
assert t['primary_rays'] > 0 and t['secondary_rays'] > 0 and t['width'] == 64
PY

# The depfile names LOW, HIGH, the cage and every texture read.
meshtex-bake -q low.obj --texture 'marble(p, 1, 2, 2, 3)' --ramp marble --size 128 -o tex.png || fail "texture"
expect_status 0 "depfile" -- meshtex-bake low.obj --from high.obj --cage cage.obj --map albedo,detail \
  --from-texture albedo=tex.png --from-texture detail=a.png --size 32 -o 'd_{map}.png' --depfile d.d
for f in low.obj high.obj cage.obj tex.png a.png; do
  head -n1 d.d | tr ' ' '\n' | grep -qx "$f" || fail "depfile lacks $f: $(head -n1 d.d)"
done
head -n1 d.d | grep -q "^d_albedo.png d_detail.png:" && pass "depfile: $(head -n1 d.d)" || fail "depfile: $(head -n1 d.d)"

# --help names every transfer flag.
meshtex-bake --help > help.txt
for flag in --from --map --from-texture --cage --max-distance --relative --ao-rays --ao-distance --y-down \
            --bitangent --miss-mask --allow-misses; do
  grep -q -- "$flag " help.txt || fail "--help lacks $flag"
done
pass "--help names the transfer flags"

# Albedo: the texture through HIGH's UVs (LOW's, subdivided) onto LOW's
# layout, so LOW rendered with the transfer looks as with the texture
# itself (texel by texel, the gutters differ: they come from HIGH's hits).
expect_status 0 "albedo from --from-texture" -- meshtex-bake low.obj --from high.obj --map albedo \
  --from-texture albedo=tex.png --size 128 -o albedo.png
info albedo.png | grep -q "128 x  128, 3 channel, uint8" && pass "RGB albedo" || fail "$(info albedo.png | head -2)"
meshtex-render -q low.obj --albedo tex.png --size 256 -o with-texture.png &&
  meshtex-render -q low.obj --albedo albedo.png --size 256 -o with-transfer.png || fail "renders"
psnr_at_least 35 "render with the transferred albedo vs the texture" with-texture.png with-transfer.png
{ echo "mtllib high.mtl"; echo "usemtl rock"; grep -v "^mtllib\|^usemtl" high.obj; } > high-mtl.obj
printf 'newmtl rock\nKd 1 1 1\nmap_Kd tex.png\n' > high.mtl
expect_status 0 "albedo from HIGH's material" -- meshtex-bake low.obj --from high-mtl.obj --map albedo --size 128 \
  -o albedo-mtl.png --depfile m.d
cmp -s albedo.png albedo-mtl.png && pass "material's map_Kd = --from-texture" || fail "material albedo differs"
head -n1 m.d | grep -q "high.mtl" && head -n1 m.d | grep -q "tex.png" && pass "depfile names the .mtl and map" ||
  fail "$(head -n1 m.d)"
expect_status 3 "albedo without a texture" -- meshtex-bake low.obj --from high.obj --map albedo -o x.png
expect_one_error_line meshtex-bake
grep -q "high.obj: .*--from-texture albedo=FILE" err.txt && pass "says how to give one" || fail "$(cat err.txt)"
finish
