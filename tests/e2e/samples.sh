# The sample pipeline (set-up command 1) builds every target.
source "$(dirname "$0")/lib/common.bash"
command -v make >/dev/null || { echo "make not installed: skipped"; exit 77; }
make -s -C "$SAMPLES" BIN="$MESHTEX_BIN" OUT="$SCRATCH/out" > make.txt 2>&1 || fail "sample pipeline: $(tail -5 make.txt)"
grep -q "sample outputs are in $SCRATCH/out" make.txt && pass "pipeline ran" || fail "no output line: $(cat make.txt)"
for f in cube.ply cube.off cube.stl cube.om cube.drc cube.glb cube.gltf cube-from-glb.obj cube.info.json \
         vase.obj vase.info.txt vase-cylinder.obj cube-sphere.glb cube-box.obj cube-smooth.obj cube-limit.glb cube-bumpy.obj \
         cube-fine.obj cube-bumpy-fine.obj bumps-normal.png cube-render.png cube-atlas-normal.png cube-asset.glb \
         cube-detail-normal.png cube-detail-ao.png cube-detail-render.png; do
  [ -s "out/$f" ] && pass "$f" || fail "missing $f"
done
validate_gltf "the pipeline's glTF outputs" out/cube.glb out/cube.gltf out/cube-sphere.glb out/cube-limit.glb
validate_gltf "the finished asset" --forbid UNUSED_OBJECT --forbid UNUSED_MESH_TANGENT out/cube-asset.glb
# The CI recipe: outputs against the committed references, with tolerances.
make -s -C "$SAMPLES" BIN="$MESHTEX_BIN" OUT="$SCRATCH/out" check > check.txt 2>&1 && pass "make check" ||
  fail "make check: $(tail -5 check.txt)"
grep -c "PASS" check.txt | grep -qx 5 && pass "all five references compared" || fail "check output: $(cat check.txt)"
# A regression fails the recipe: a reference that differs by a texel.
cp -r "$SAMPLES" samples-copy
oiiotool samples-copy/golden/bumps-normal.png --addc 0.02 -o samples-copy/golden/bumps-normal.png 2>/dev/null
make -s -C samples-copy BIN="$MESHTEX_BIN" OUT="$SCRATCH/out" check > bad.txt 2>&1 && fail "a changed reference passed" ||
  pass "a changed reference fails make check"
# A second make does nothing: the depfiles and timestamps are right.
make -C "$SAMPLES" BIN="$MESHTEX_BIN" OUT="$SCRATCH/out" 2>&1 | grep -q "meshtex-" && fail "second make rebuilt" || pass "second make is a no-op"
finish
