# The program contract of meshtex(7) (man/meshtex.7): help, version, usage errors, the error
# format and exit statuses, shared by every program.
source "$(dirname "$0")/lib/common.bash"

for program in meshtex-info meshtex-convert; do
  expect_status 0 "$program --help" -- $program --help
  grep -q -- "--threads" out.txt || fail "$program --help lists no --threads"
  grep -q -- "--report" out.txt || fail "$program --help lists no --report"
  expect_status 0 "$program --version" -- $program --version
  grep -q "^$program [0-9.]* (OpenMesh 9.0, Draco 1.5.5, OpenImageIO " out.txt || fail "version line: $(cat out.txt)"
  expect_status 2 "$program unknown flag" -- $program --no-such-flag
  expect_one_error_line $program
  output=(); [ $program = meshtex-convert ] && output=(-o x.ply)
  expect_status 3 "$program missing input" -- $program does-not-exist.obj "${output[@]}"
  expect_one_error_line $program
  grep -q "does-not-exist.obj: cannot open" err.txt || fail "error names the file: $(cat err.txt)"
done

expect_status 2 "bad --threads value" -- meshtex-info --threads -3 "$SAMPLES/cube.obj"
expect_status 2 "unknown --output-format" -- meshtex-convert "$SAMPLES/cube.obj" --output-format xyz
expect_one_error_line meshtex-convert
expect_status 2 "standard output without a format" -- meshtex-convert "$SAMPLES/cube.obj"
expect_one_error_line meshtex-convert
expect_status 2 "report and payload both on standard output" -- meshtex-info "$SAMPLES/cube.obj" --report -
expect_one_error_line meshtex-info
expect_status 0 "report on standard output" -- meshtex-convert "$SAMPLES/cube.obj" -o cube.ply --report -
python3 -m json.tool out.txt >/dev/null && pass "report on stdout is JSON" || fail "report on stdout: $(head -c 200 out.txt)"
expect_status 2 "unknown output extension" -- meshtex-convert "$SAMPLES/cube.obj" -o out.xyz
printf 'this is not a mesh\x01\x02' > junk.bin
expect_status 5 "unrecognised input format" -- meshtex-info junk.bin
expect_one_error_line meshtex-info
expect_status 4 "output in a missing directory" -- meshtex-convert -q "$SAMPLES/cube.obj" -o no/such/dir/out.obj
expect_one_error_line meshtex-convert
mkdir adir
expect_status 4 "output is a directory" -- meshtex-convert "$SAMPLES/cube.obj" -o adir --output-format obj
expect_status 3 "input is a directory" -- meshtex-info adir

# -q silences warnings; without it the OFF writer warns about dropped UVs.
expect_status 0 "warning printed" -- meshtex-convert "$SAMPLES/cube.obj" -o cube.off
grep -q "^meshtex-convert: warning: cube.off: off cannot hold UVs: dropped$" err.txt || fail "warning line: $(cat err.txt)"
expect_status 0 "-vv prints stage times" -- meshtex-info -vv "$SAMPLES/cube.obj"
grep -q "^meshtex-info: debug: stage read: [0-9.]* s wall, [0-9.]* s cpu$" err.txt && pass "stage times" || fail "-vv: $(cat err.txt)"
expect_status 0 "-q silences warnings" -- meshtex-convert -q "$SAMPLES/cube.obj" -o cube2.off
[ -s err.txt ] && fail "-q printed: $(cat err.txt)"
finish
