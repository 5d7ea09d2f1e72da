# Depfiles as GNU Make reads them (GCC's -MD -MP form): a phony rule per
# prerequisite, so a deleted or renamed input makes the target out of date
# instead of stopping Make with "No rule to make target"; names with a
# space, '$' and '#' escaped; --depfile-target for programs writing to
# standard output.
source "$(dirname "$0")/lib/common.bash"
command -v make >/dev/null || { echo "skipped: GNU Make is not installed"; exit 0; }
cp "$SAMPLES/cube.obj" cube.obj
cp "$SAMPLES/bumps.png" 't $x#1.png'
printf 'mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n' > tri.obj
printf 'newmtl a\nKd 1 0 0\n' > m.mtl

# Standard output: a usage error naming --depfile-target, then the rule for
# the name given.
expect_status 2 "depfile of standard output without a target" -- meshtex-info tri.obj --depfile i.d
grep -q -- "--depfile-target" err.txt && pass "the error says to give --depfile-target" || fail "error: $(cat err.txt)"
[ -e i.d ] && fail "depfile written without a target"
expect_status 0 "depfile of standard output with --depfile-target" -- \
  meshtex-info tri.obj --depfile i.d --depfile-target info.txt
[ "$(cat i.d)" = "$(printf 'info.txt: tri.obj m.mtl\n\ntri.obj:\n\nm.mtl:')" ] && pass "rule and phony prerequisites" ||
  fail "depfile: $(cat i.d)"

cat > Makefile <<MAKE
BIN := $MESHTEX_BIN
all: info.txt r.png
info.txt: tri.obj
	\$(BIN)/meshtex-info -q \$< --depfile info.d --depfile-target \$@ > \$@
r.png: cube.obj
	\$(BIN)/meshtex-render -q \$< --albedo 't \$\$x#1.png' --size 16x16 -o \$@ --depfile r.d
-include info.d r.d
MAKE
make >make.log 2>&1 && pass "first make" || fail "first make: $(cat make.log)"
grep -q 't\\ \$\$x\\#1.png' r.d && pass "space, \$ and # escaped" || fail "r.d: $(cat r.d)"
make >make.log 2>&1 && ! grep -q meshtex- make.log && pass "second make is a no-op (Make parsed the escaped names)" ||
  fail "second make: $(cat make.log)"
sleep 1
touch 't $x#1.png'
make >make.log 2>&1 && grep -q meshtex-render make.log && ! grep -q meshtex-info make.log &&
  pass "a touched texture rebuilds the render only" || fail "make after touch: $(cat make.log)"
rm m.mtl
make >make.log 2>&1 && pass "make after deleting an input" || fail "make after deleting m.mtl: $(cat make.log)"
grep -q "No rule to make target" make.log && fail "Make stopped: $(cat make.log)"
grep -q meshtex-info make.log && pass "the deleted input's target was rebuilt" || fail "not rebuilt: $(cat make.log)"
head -n1 info.d | grep -q "info.txt: tri.obj" && pass "depfile rewritten" || fail "info.d: $(cat info.d)"
finish
