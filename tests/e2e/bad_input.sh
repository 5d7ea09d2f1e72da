# Bad input of every format ends with one error line and exit 3 within two
# seconds: empty files, files truncated at many lengths, garbage.
source "$(dirname "$0")/lib/common.bash"
check_bad() {  # check_bad FILE DESCRIPTION [ALLOW_SUCCESS]
  timeout 2 meshtex-info --json "$1" >/dev/null 2>err.txt
  local got=$?
  if [ "$got" -eq 3 ]; then
    [ "$(wc -l <err.txt)" -eq 1 ] && grep -q "^meshtex-info: error: $1: " err.txt || fail "$2: error format: $(head -c 300 err.txt)"
  elif [ "$got" -eq 0 ] && [ -n "${3:-}" ]; then
    :  # a truncation that happens to leave a valid file
  else
    fail "$2: exit $got: $(head -c 300 err.txt)"
  fi
}
: > empty.obj
check_bad empty.obj "empty file"
formats=$(mesh_formats) || exit 1
for format in $formats; do
  meshtex-convert -q "$SAMPLES/cube.obj" -o good.$format
  [ $format = ply ] && meshtex-convert -q --ascii "$SAMPLES/cube.obj" -o good-ascii.ply
  size=$(stat -c %s good.$format)
  for cut in 1 2 3 4 5 8 12 16 20 40 64 80 84 100 $((size / 3)) $((size / 2)) $((size - 10)) $((size - 1)); do
    [ "$cut" -lt "$size" ] || continue
    head -c "$cut" good.$format > cut.$format
    check_bad cut.$format "$format cut at $cut bytes" allow
  done
  # Garbage after a valid beginning.
  { head -c $((size / 2)) good.$format; head -c 2000 /dev/urandom; } > garbage.$format
  check_bad garbage.$format "$format with garbage" allow
  pass "$format: truncations and garbage"
done
head -c 5000 /dev/urandom > random.bin
timeout 2 meshtex-info random.bin >/dev/null 2>err.txt; got=$?
{ [ $got -eq 3 ] || [ $got -eq 5 ]; } && pass "random bytes: exit $got" || fail "random bytes: exit $got"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n' > huge.ply
check_bad huge.ply "absurd PLY count"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_hea' > trunc-header.ply
check_bad trunc-header.ply "PLY header cut inside end_header"
printf 'OFF\n999999999 999999999 0\n0 0 0\n' > huge.off
check_bad huge.off "absurd OFF count"
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n' > nan.obj
check_bad nan.obj "NaN coordinate"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > range.obj
check_bad range.obj "index out of range"
finish
