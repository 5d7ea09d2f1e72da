# meshtex-atlas: a valid atlas from a file and a pipe, the report's figures,
# the same bytes for any thread count, the large shared meshes, and the usage
# and input errors.
source "$(dirname "$0")/lib/common.bash"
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

expect_status 0 "cube atlas" -- meshtex-atlas cube.obj -o cube-atlas.obj --report cube.json
[ "$(json_get cube.json "d['atlas']['charts']")" = 6 ] && pass "6 charts" || fail "charts: $(json_get cube.json "d['atlas']")"
[ "$(json_get cube.json "d['atlas']['flipped'] + d['atlas']['overlapping_texels'] + d['atlas']['bad_angle_vertices']")" = 0 ] \
  && pass "validated" || fail "validation: $(json_get cube.json "d['atlas']")"
json_get cube.json "d['atlas']['utilisation'] > 0.5 and abs(d['atlas']['stretch']['l2'] - 1) < 1e-9" | grep -q True \
  && pass "utilisation and stretch" || fail "figures: $(json_get cube.json "d['atlas']")"
[ "$(grep -c '^vt ' cube-atlas.obj)" = 24 ] && pass "24 UVs (4 per side)" || fail "vt count $(grep -c '^vt ' cube-atlas.obj)"

# Pipes, and the same bytes whatever the thread count.
cat cube.obj | meshtex-atlas --output-format obj > piped.obj && cmp -s piped.obj cube-atlas.obj \
  && pass "pipe gives the same bytes" || fail "pipe output differs"

# Existing UVs need --replace; options out of range; unreadable input.
expect_status 2 "UVs without --replace" -- meshtex-atlas cube-atlas.obj -o again.obj
expect_one_error_line meshtex-atlas
[ -e again.obj ] && fail "output written on a usage error" || pass "no output on a usage error"
expect_status 0 "--replace" -- meshtex-atlas --replace cube-atlas.obj -o again.obj
expect_status 2 "resolution too small" -- meshtex-atlas --resolution 8 cube.obj -o bad.obj
expect_status 2 "density that does not fit" -- meshtex-atlas --texel-density 1e6 cube.obj -o bad.obj
expect_one_error_line meshtex-atlas
expect_status 2 "merge stretch below 1" -- meshtex-atlas --merge-stretch 0.5 cube.obj -o bad.obj
expect_one_error_line meshtex-atlas
expect_status 2 "too many ARAP iterations" -- meshtex-atlas --arap-iterations 101 cube.obj -o bad.obj
expect_one_error_line meshtex-atlas
json_get cube.json "d['atlas']['seam_texels'] > 0 and d['atlas']['merges'] == 0" | grep -q True \
  && pass "seam length, no merges of the cube's sides" || fail "seams: $(json_get cube.json "d['atlas']")"
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n' > line.obj
expect_status 3 "only zero-area faces" -- meshtex-atlas line.obj -o bad.obj
expect_one_error_line meshtex-atlas
meshtex-convert cube.obj -o cube.ply && head -c 250 cube.ply > truncated.ply
expect_status 3 "truncated file" -- meshtex-atlas truncated.ply -o bad.obj
expect_one_error_line meshtex-atlas
head -c 300 /dev/urandom > garbage.obj
expect_status 3 "garbage file" -- meshtex-atlas garbage.obj -o bad.obj
[ -e bad.obj ] && fail "partial output left" || pass "no partial output"

# The shared meshes, the large ones included: a valid atlas each, identical
# for 1 and 2 threads.
DATA=${MESHTEX_SHARED_DATA:-}
if [ -n "$DATA" ] && [ -d "$DATA/meshes" ]; then
  for mesh in "$DATA"/meshes/*.obj; do
    name=$(basename "$mesh" .obj)
    if timeout 120 meshtex-atlas --replace --threads 2 "$mesh" -o "$name-2.obj" --report "$name.json" 2>err.txt; then
      pass "$name: $(json_get "$name.json" "'%d charts, %.1f %% used, L2 %.3f' % (d['atlas']['charts'], 100 * d['atlas']['utilisation'], d['atlas']['stretch']['l2'])")"
    else
      fail "$name: $(head -c 300 err.txt)"
      continue
    fi
    case $name in spot_triangulated|teapot)
      meshtex-atlas --replace --threads 1 "$mesh" -o "$name-1.obj" && cmp -s "$name-1.obj" "$name-2.obj" \
        && pass "$name: same bytes on 1 and 2 threads" || fail "$name: output depends on the thread count";;
    esac
  done
else
  echo "no shared data: large meshes skipped"
fi
finish
