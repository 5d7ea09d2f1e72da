# meshtex's own PNG codec end to end: --png-level on the programs that write
# PNG, outputs checked by decoders that share none of its code (Python's
# zlib in tests/e2e/lib/png_check.py, pngcheck where installed, OpenImageIO's
# oiiotool), the same samples at every level, the same bytes for any
# --threads, and truncated or garbage PNG input as one error line, exit 3.
source "$(dirname "$0")/lib/common.bash"
check_png() { python3 "$MESHTEX_SOURCE/tests/e2e/lib/png_check.py" "$@"; }

# A 16-bit height map of 1200 x 500 (several bands of the parallel deflate
# in the 8-bit normal map: 3601 bytes a row).
python3 - <<'PY'
import math, struct, zlib
w, h = 1200, 500
rows = b''.join(b'\0' + b''.join(struct.pack('>H', int(32767 + 20000 * math.sin(i * 0.02 + j * 0.011)
                                                     + 3000 * math.sin(i * 0.3 - j * 0.2)) + (i * j) % 37)
                                 for i in range(w)) for j in range(h))
chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
open('height.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 16, 0, 0, 0, 0))
                               + chunk(b'IDAT', zlib.compress(rows, 6)) + chunk(b'IEND', b''))
PY

samples=""
for level in 0 1 2 6 12; do
  expect_status 0 "normal map at --png-level $level" -- meshtex-normalmap height.png --png-level $level -o n$level.png
  if summary=$(check_png n$level.png); then
    pass "level $level decodes with Python's zlib: $summary"
    [ "$(echo "$summary" | cut -d' ' -f5)" -gt 1 ] && pass "level $level: several IDAT bands" ||
      fail "level $level: one IDAT: $summary"
    samples="$samples $(echo "$summary" | cut -d' ' -f6)"
  else
    fail "level $level: Python's decoder refuses n$level.png"
  fi
done
[ "$(echo $samples | tr ' ' '\n' | sort -u | wc -l)" -eq 1 ] && pass "the same samples at every level" ||
  fail "samples differ between levels: $samples"
size0=$(stat -c %s n0.png) size12=$(stat -c %s n12.png)
[ "$size12" -lt "$size0" ] && pass "level 12 ($size12 bytes) is smaller than level 0 ($size0)" ||
  fail "level 12: $size12 bytes, level 0: $size0"
if command -v pngcheck >/dev/null; then
  pngcheck -q n0.png n2.png n12.png >pngcheck.txt 2>&1 && pass "pngcheck finds no error" ||
    fail "pngcheck: $(head -c 400 pngcheck.txt)"
else
  echo "skipped: pngcheck not installed (scripts/install-deps)"
fi
if command -v oiiotool >/dev/null; then
  oiiotool n2.png --printstats >stats.txt 2>&1 && grep -q "1200 x  500, 3 channel, .* png" stats.txt &&
    grep -q "Stats Max: .* (of 255)" stats.txt && pass "oiiotool reads it as 1200 x 500 RGB 8-bit" || fail "oiiotool: $(head -c 400 stats.txt)"
fi

# The bytes do not depend on the thread count.
for t in 1 2 3; do
  expect_status 0 "--threads $t" -- meshtex-normalmap height.png --threads $t -o t$t.png
done
cmp -s t1.png t2.png && cmp -s t1.png t3.png && pass "same bytes for 1, 2 and 3 threads" ||
  fail "bytes differ with the thread count"

# Every program that writes PNG takes the flag.
for program in meshtex-normalmap meshtex-bake meshtex-render meshtex-diff meshtex-pack; do
  $program --help >help.txt 2>&1
  grep -q -- "--png-level" help.txt && pass "$program --help lists --png-level" ||
    fail "$program has no --png-level"
done
expect_status 0 "render at --png-level 9" -- meshtex-render "$SAMPLES/cube.obj" --size 64x48 --png-level 9 -o r.png
check_png r.png >/dev/null && pass "render's PNG decodes" || fail "render's PNG does not decode"
expect_status 0 "bake with a preview at --png-level 1" -- \
  meshtex-bake "$SAMPLES/cube.obj" --size 64 --png-level 1 -o b.png --also-render p.png
check_png b.png p.png >/dev/null && pass "bake's texture and preview decode" || fail "bake's PNGs do not decode"

for bad in 13 -1 fast; do
  expect_status 2 "--png-level $bad is a usage error" -- meshtex-normalmap height.png --png-level $bad -o x.png
done

# Damaged input: one error line naming the file, exit 3, no output.
head -c 3000 n2.png >cut.png
{ head -c 33 n2.png; head -c 4000 /dev/urandom; } >garbage.png
printf '\x89PNG\r\n\x1a\n' >signature.png
for input in cut.png garbage.png signature.png; do
  expect_status 3 "$input" -- meshtex-normalmap $input -o x.png
  expect_one_error_line meshtex-normalmap
  grep -q "error: $input: " err.txt && pass "the error names $input" || fail "error: $(cat err.txt)"
done
[ ! -e x.png ] && pass "no output from a failed run" || fail "x.png written by a failed run"

finish
