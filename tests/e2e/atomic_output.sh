# A failing run leaves an existing output untouched and no temporary files;
# writing over the input is safe.
source "$(dirname "$0")/lib/common.bash"
echo "precious" > out.ply
printf 'v 0 0 0\nf 1 2 3\n' > broken.obj
expect_status 3 "bad input" -- meshtex-convert broken.obj -o out.ply
[ "$(cat out.ply)" = "precious" ] && pass "existing output untouched" || fail "output was damaged"
[ -z "$(ls -A | grep tmp)" ] && pass "no temporary files left" || fail "left: $(ls -A)"
cp "$SAMPLES/cube.obj" self.obj
expect_status 0 "convert over its own input" -- meshtex-convert self.obj -o self.obj
meshtex-info self.obj | grep -q "^faces *6 " && pass "self-overwrite kept the mesh" || fail "self-overwrite broke the mesh"
touch -d '2000-01-01' out.ply
expect_status 0 "good run replaces output" -- meshtex-convert "$SAMPLES/cube.obj" -o out.ply
head -c 3 out.ply | grep -q ply && pass "output replaced" || fail "output not replaced"
finish
