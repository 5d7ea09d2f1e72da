# Damaged Draco data that libdraco would decode for seconds (issue 21) is
# refused by the programs with the decode budget's one error line and exit
# 3, for a .drc file and for a GLB's KHR_draco_mesh_compression primitive,
# and no output is left; the good files still read.
#
# The damage: box.obj as meshtex-convert writes it has the int32 count of UV
# orientations (libdraco's portable texture-coordinate predictor) at byte
# 297, 42 (in the GLB's Draco data, which starts at its "DRACO" magic and
# holds one vertex per corner point, at byte 337); set to 2^31 - 1 it makes
# libdraco allocate 256 MiB and loop 2^31 times.
source "$(dirname "$0")/lib/common.bash"
DATA=${MESHTEX_SHARED_DATA:-$MESHTEX_SOURCE/../shared/data}
if [ ! -f "$DATA/meshes/box.obj" ]; then echo "skip: $DATA/meshes/box.obj is absent"; exit 77; fi

meshtex-convert -q "$DATA/meshes/box.obj" -o box.drc || fail "box.drc"
meshtex-convert -q "$DATA/meshes/box.obj" --draco -o box.glb || fail "box.glb"
expect_status 0 "the good .drc reads" -- meshtex-info box.drc
expect_status 0 "the good Draco GLB reads" -- meshtex-info box.glb

python3 - <<'PY' || fail "patching the orientation count"
import struct
drc = bytearray(open("box.drc", "rb").read())
assert struct.unpack_from("<i", drc, 297)[0] == 42, "box.drc's layout changed: find the UV orientation count again"
glb = bytearray(open("box.glb", "rb").read())
start = glb.find(b"DRACO")
assert struct.unpack_from("<i", glb, start + 337)[0] == 42, "box.glb's layout changed: find the count again"
for data, at in ((drc, 297), (glb, start + 337)):
    struct.pack_into("<i", data, at, 2**31 - 1)
open("slow.drc", "wb").write(drc)
open("slow.glb", "wb").write(glb)
PY
size=$(stat -c %s slow.drc)

expect_status 3 "meshtex-info refuses the damaged .drc" -- meshtex-info slow.drc
expect_one_error_line meshtex-info
grep -qx "meshtex-info: error: slow.drc: Draco: decoding exceeded its budget of 0.5 s of CPU time for a file of $size bytes: the file is damaged" err.txt &&
  pass "names the file, the budget and the size" || fail "message: $(cat err.txt)"

expect_status 3 "meshtex-convert refuses it" -- meshtex-convert slow.drc -o out.obj
[ ! -e out.obj ] && pass "no output written" || fail "out.obj was written"

expect_status 3 "meshtex-info refuses the damaged GLB" -- meshtex-info slow.glb
expect_one_error_line meshtex-info
grep -q "^meshtex-info: error: slow.glb: Draco: decoding exceeded its budget of 0.5 s of CPU time for Draco data of [0-9]* bytes: the file is damaged (/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression)$" err.txt &&
  pass "names the primitive" || fail "message: $(cat err.txt)"
finish
