# meshtex-uv: every projection from a file and from a pipe, the report's
# projection figures, and the usage and input errors.
source "$(dirname "$0")/lib/common.bash"
# A cube without UVs, a quad grid of a sphere-like octahedron and garbage.
cat > cube.obj <<'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
# An octahedron: two vertices on the y axis (poles), four faces on the seam side.
cat > octahedron.obj <<'OBJ'
v 0 1 0
v 1 0 0
v 0 0 -1
v -1 0 0
v 0 0 1
v 0 -1 0
f 1 2 3
f 1 3 4
f 1 4 5
f 1 5 2
f 6 3 2
f 6 4 3
f 6 5 4
f 6 2 5
OBJ

for map in sphere cylinder planar box; do
  expect_status 0 "--map $map from a file" -- meshtex-uv --map $map cube.obj -o $map.obj --report $map.json
  [ "$(json_get $map.json 'd["projection"]["map"]')" = $map ] || fail "$map: report map"
  [ "$(json_get $map.json 'd["counts"]["faces"]')" -ge 6 ] || fail "$map: report face count"
  json_get $map.json 'd["uv"]["triangles"] >= 12' | grep -q True || fail "$map: report distortion"
  [ "$(grep -c '^vt' $map.obj)" -gt 0 ] && pass "$map: output has UVs" || fail "$map: no vt in output"
  meshtex-uv -q --map $map --output-format obj < cube.obj > piped-$map.obj
  cmp -s piped-$map.obj $map.obj && pass "$map: pipe gives the same bytes" || fail "$map: pipe output differs"
done
[ "$(json_get box.json 'd["stages"]["project"]["wall_seconds"] >= 0')" = True ] || fail "report project stage"
for stage in read project measure write; do
  json_get box.json "'$stage' in d['stages']" | grep -q True || fail "report stage $stage"
done

expect_status 0 "sphere about y on an octahedron" -- \
  meshtex-uv --map sphere --center 0,0,0 --axis y --seam 1,0,0 octahedron.obj -o oct.obj --report oct.json
[ "$(json_get oct.json 'd["projection"]["pole_corners"]')" = 8 ] && pass "pole corners counted" ||
  fail "pole corners: $(json_get oct.json 'd["projection"]')"
[ "$(json_get oct.json 'd["projection"]["seam_faces"]')" = 2 ] && pass "seam faces counted" ||
  fail "seam faces: $(json_get oct.json 'd["projection"]')"
[ "$(json_get oct.json 'd["projection"]["axis"]')" = "[0.0, 1.0, 0.0]" ] || fail "report axis"
[ "$(json_get oct.json 'd["uv"]["spanning_faces"]')" = 0 ] && pass "no spanning faces" || fail "spanning faces"
[ "$(json_get oct.json 'd["uv"]["flipped_faces"]')" = 0 ] && pass "no flipped faces" || fail "flipped faces"
expect_status 0 "cylinder with planar caps" -- \
  meshtex-uv --map cylinder --axis 0,0,1 --caps planar --cap-angle 30 --height-range -1,2 cube.obj -o cyl.obj --report cyl.json
[ "$(json_get cyl.json 'd["projection"]["cap_faces"]')" = 2 ] && pass "cap faces counted" || fail "cap faces"
expect_status 0 "sphere pierced through the cube's top and bottom" -- \
  meshtex-uv --map sphere cube.obj -o pierced.obj --report pierced.json
[ "$(json_get pierced.json 'd["projection"]["pierced_faces"]')" = 2 ] && pass "pierced faces counted" || fail "pierced"
[ "$(json_get pierced.json 'd["counts"]["vertices"]')" = 10 ] || fail "pierce vertices"

# Usage errors: exit 2 with one error line.
expect_status 2 "missing --map" -- meshtex-uv cube.obj -o x.obj
expect_one_error_line meshtex-uv
expect_status 2 "unknown --map" -- meshtex-uv --map torus cube.obj -o x.obj
expect_status 2 "bad --axis" -- meshtex-uv --map sphere --axis 1,2 cube.obj -o x.obj
expect_one_error_line meshtex-uv
expect_status 2 "zero --axis" -- meshtex-uv --map cylinder --axis 0,0,0 cube.obj -o x.obj
expect_status 2 "bad --caps" -- meshtex-uv --map cylinder --caps round cube.obj -o x.obj
expect_status 2 "empty --height-range" -- meshtex-uv --map cylinder --height-range 1,1 cube.obj -o x.obj
expect_status 2 "existing UVs without --replace" -- meshtex-uv --map sphere sphere.obj -o x.obj
expect_one_error_line meshtex-uv
grep -q -- "--replace" err.txt && pass "the error names --replace" || fail "error does not name --replace"
[ -e x.obj ] && fail "an output was written on error"
expect_status 0 "existing UVs with --replace" -- meshtex-uv --map planar --replace sphere.obj -o replaced.obj

# Bad input: exit 3 with one error line naming the file.
head -c 3000 /dev/urandom | tr -d '\0' > garbage.obj
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n' > nan.obj
printf 'v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n' > point.obj
for bad in garbage.obj nan.obj point.obj; do
  expect_status 3 "bad input $bad" -- meshtex-uv --map sphere $bad -o x.obj
  expect_one_error_line meshtex-uv
  grep -q "$bad" err.txt || fail "$bad: error does not name the file"
done
finish
