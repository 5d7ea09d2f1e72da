# Damaged images, as a mutation sweep makes them: every PNG, TIFF, EXR and
# JPEG read gives either a result (exit 0; a library may accept a flipped
# byte it cannot detect) or exit 3 with exactly one line on stderr in the
# contract's shape "meshtex-normalmap: error: FILE: message", never a
# second library line before ours (libpng's "libpng error: ..." was one),
# a crash or a hang. The corpus is made here from a seeded generator, so a
# failure names a file that the same seed makes again.
source "$(dirname "$0")/lib/common.bash"

meshtex-normalmap -q "$SAMPLES/bumps.png" -o source.png || fail "make source.png"
meshtex-normalmap -q "$SAMPLES/bumps.png" --bits 16 -o source16.png || fail "make source16.png"
meshtex-normalmap -q "$SAMPLES/bumps.png" -o source.tif || fail "make source.tif"
meshtex-normalmap -q "$SAMPLES/bumps.png" -o source.exr || fail "make source.exr"
have_jpeg=0
oiiotool "$SAMPLES/bumps.png" -o source.jpg 2>/dev/null && have_jpeg=1

# mutate SOURCE PREFIX COUNT SEED: COUNT copies of SOURCE with 1-8 random
# bytes set, every fifth also cut short.
mutate() {
  python3 - "$@" <<'EOF'
import random, sys
source, prefix, count, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
random.seed(seed)
data = open(source, 'rb').read()
ext = source.rsplit('.', 1)[1]
for i in range(count):
    b = bytearray(data)
    for _ in range(random.randint(1, 8)):
        b[random.randrange(8, len(b))] = random.randrange(256)
    if i % 5 == 0:
        b = b[:random.randrange(8, len(b))]
    open(f'{prefix}{i}.{ext}', 'wb').write(b)
EOF
}

mutate source.png m8- 30 1
mutate source16.png m16- 20 2
mutate source.tif mt- 20 3
mutate source.exr me- 20 4
[ $have_jpeg = 1 ] && mutate source.jpg mj- 20 5
head -c 300 source.png > cut.png
head -c 2000 /dev/urandom > garbage.png

checked=0 rejected=0
for f in m8-*.png m16-*.png mt-*.tif me-*.exr mj-*.jpg cut.png garbage.png; do
  [ -f "$f" ] || continue
  checked=$((checked + 1))
  rm -f out.png
  timeout 20 meshtex-normalmap "$f" -o out.png >out.txt 2>err.txt
  status=$?
  case $status in
    0) ;;
    3) rejected=$((rejected + 1))
       lines=$(wc -l <err.txt)
       if [ "$lines" -ne 1 ] || ! grep -q "^meshtex-normalmap: error: $f: " err.txt; then
         fail "$f: want one 'meshtex-normalmap: error: $f: ...' line, got $lines: $(head -c 400 err.txt)"
       fi
       [ -e out.png ] && fail "$f: exit 3 left out.png behind" ;;
    124) fail "$f: no answer within 20 s" ;;
    *) fail "$f: exit $status: $(head -c 400 err.txt)" ;;
  esac
done
# The sweep has to have exercised the error path, or it proves nothing.
[ $rejected -ge $((checked / 2)) ] && pass "$checked damaged images: $rejected rejected with one error line, the rest read" ||
  fail "only $rejected of $checked damaged images were rejected: the corpus does not damage them"
finish
