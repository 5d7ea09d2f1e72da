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
# A target that is no regular file is written to, not replaced: a FIFO keeps
# being a FIFO and its reader gets the bytes; a device node (made here, as
# root: /dev/null itself was once replaced by a regular file) stays a device.
meshtex-convert -q "$SAMPLES/cube.obj" --output-format obj -o direct.obj
mkfifo out.fifo
cat out.fifo > from-fifo.obj & reader=$!
expect_status 0 "write into a FIFO" -- meshtex-convert -q "$SAMPLES/cube.obj" --output-format obj -o out.fifo --report fifo.json
wait "$reader"
[ -p out.fifo ] && cmp -s from-fifo.obj direct.obj && pass "the FIFO stays a FIFO and its reader gets the mesh" ||
  fail "FIFO: $(ls -l out.fifo), $(wc -c < from-fifo.obj) bytes"
if mknod null-device c 1 3 2>/dev/null; then
  expect_status 0 "write into a device" -- meshtex-convert -q "$SAMPLES/cube.obj" --output-format obj -o null-device --depfile null-device
  [ -c null-device ] && pass "the device stays a device" || fail "null-device became: $(ls -l null-device)"
else
  echo "not root: the device case is skipped"
fi
finish
