# Every program over a corpus of hard and broken inputs, made here: what
# the input causes is never a usage error (exit 2 is only for what the user
# typed), never a crash or an internal error, and every error line has the
# contract's shape "meshtex-VERB: error: FILE: message", naming the file
# (input or output) it is about. Messages about flags spell the flag as
# typed. The corpus holds the cases a mutation sweep found: coordinates
# whose squares overflow, an extent beyond double's range, values beyond
# float32 for float32 formats, faces that all repeat a vertex, faces that
# are all collinear, NaN, garbage, truncation and emptiness.
source "$(dirname "$0")/lib/common.bash"

# --- the corpus -----------------------------------------------------------
printf 'v 1e200 0 0\nv 0 1e200 0\nv 0 0 1e200\nv 1e200 1e200 1e200\nf 1 2 3\nf 1 3 4\nf 1 2 4\n' > squares-overflow.obj
printf 'v 1e308 0 0\nv -1e308 1e308 0\nv 0 0 1e308\nf 1 2 3\n' > extent-overflow.obj
printf 'v 1e300 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n' > beyond-float32.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 2 3 3\n' > repeated-vertex.obj
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n' > collinear.obj
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n' > nan.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > index-range.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1e300\nf 1/1 2/2 3/3\n' > uv-beyond-float32.obj
: > empty.obj
head -c 3000 /dev/urandom > garbage.obj
meshtex-convert -q "$SAMPLES/cube.obj" -o cube.ply && head -c 150 cube.ply > truncated.ply
head -c 2000 /dev/urandom > garbage.png
corpus="squares-overflow.obj extent-overflow.obj beyond-float32.obj repeated-vertex.obj collinear.obj nan.obj
        index-range.obj uv-beyond-float32.obj empty.obj garbage.obj truncated.ply missing.obj"
printf '0.5 0\n1 0.5\n0.5 1\n' > profile.txt
oiiotool --pattern constant:color=0.5 8x8 1 -o height.png 2>/dev/null || cp "$SAMPLES/bumps.png" height.png

# --- the checks -----------------------------------------------------------
# check_run PROGRAM INPUTS -- ARGS...: runs it (stderr to err.txt); INPUTS is
# a space-separated list of the files that an error may name.
check_run() {
  local program=$1 names=$2; shift 3
  rm -f out.glb
  timeout 30 "$@" >out.txt 2>err.txt
  local status=$? label="$program ${*:2}"
  case $status in
    0|1) [ -f out.glb ] && cp out.glb "written/$checked.glb" ;;
    2) fail "$label: exit 2 (usage) for a problem of the input: $(head -c 300 err.txt)"; return ;;
    3|4|5)
      if [ "$program" = meshtex-check ]; then
        # meshtex-check reports an unreadable input as a finding of that file.
        grep -q "^$2: [0-9]* error" out.txt || fail "$label: exit $status, no finding for $2: $(head -c 300 out.txt)"
        checked=$((checked + 1)); return
      fi
      local last; last=$(grep "^$program: error: " err.txt | tail -1)
      local named=""
      for name in $names '<stdout>'; do
        [[ "$last" == "$program: error: $name: "* ]] && named=$name
      done
      [ -n "$named" ] || fail "$label: exit $status, error names none of ($names): $(head -c 300 err.txt)" ;;
    *) fail "$label: exit $status (crash, signal or internal error): $(head -c 300 err.txt)"; return ;;
  esac
  local stray
  stray=$(grep -v "^$program: \(error\|warning\): " err.txt | head -1)
  [ -z "$stray" ] || fail "$label: a line not in the contract's shape: $stray"
  grep "^$program: \(error\|warning\): " err.txt | grep -v "^$program: [a-z]*: [^ ]*: " |
    grep -q . && fail "$label: a diagnostic without a file: $(grep -v "^$program: [a-z]*: [^ ]*: " err.txt | head -1)"
  checked=$((checked + 1))
}

checked=0
mkdir -p written   # every GLB a run wrote, for the glTF-Validator at the end
for input in $corpus; do
  for output in obj ply stl glb drc; do
    check_run meshtex-convert "$input out.$output" -- meshtex-convert "$input" -o out.$output
  done
  check_run meshtex-info "$input" -- meshtex-info "$input"
  check_run meshtex-uv "$input out.obj" -- meshtex-uv "$input" --map sphere -o out.obj --replace
  check_run meshtex-uv "$input out.obj" -- meshtex-uv "$input" --map cylinder -o out.obj --replace
  check_run meshtex-uv "$input out.glb" -- meshtex-uv "$input" --map planar -o out.glb --replace
  check_run meshtex-atlas "$input out.obj" -- meshtex-atlas "$input" -o out.obj --replace --resolution 64
  check_run meshtex-subdivide "$input out.stl" -- meshtex-subdivide "$input" --levels 1 -o out.stl
  check_run meshtex-displace "$input height.png out.obj" -- meshtex-displace "$input" --height height.png -o out.obj
  check_run meshtex-bake "$input out.png" -- meshtex-bake "$input" --size 16 -o out.png
  check_run meshtex-render "$input out.png" -- meshtex-render "$input" --size 32x32 -o out.png
  check_run meshtex-check "$input" -- meshtex-check "$input"
  check_run meshtex-diff "$input" -- meshtex-diff "$input" "$SAMPLES/cube.obj"
  check_run meshtex-diff "$input" -- meshtex-diff "$SAMPLES/cube.obj" "$input"
  check_run meshtex-normalmap "height.png $input out.png out.glb" -- \
    meshtex-normalmap height.png --mesh "$input" -o out.png --write-tangents out.glb
done
for image in garbage.png missing.png; do
  check_run meshtex-normalmap "$image" -- meshtex-normalmap "$image" -o out.png
  check_run meshtex-displace "$image" -- meshtex-displace "$SAMPLES/cube.obj" --height "$image" -o out.obj
  check_run meshtex-render "$image" -- meshtex-render "$SAMPLES/cube.obj" --albedo "$image" -o out.png
  check_run meshtex-check "$image" -- meshtex-check "$image"
done
for profile in profile.txt empty.obj garbage.obj missing.obj; do
  check_run meshtex-revolve "$profile out.obj" -- meshtex-revolve "$profile" -o out.obj
done
[ "$checked" -gt 180 ] && pass "$checked runs over the corpus keep the contract" || fail "only $checked runs checked"
written=$(ls written)
[ -n "$written" ] && validate_gltf "the $(echo $written | wc -w) GLBs the corpus runs wrote" written/*.glb ||
  fail "no run wrote a GLB"

# The specific outcomes of the cases the sweep found.
expect_status 0 "cylinder on coordinates whose squares overflow" -- meshtex-uv squares-overflow.obj --map cylinder -o out.obj
grep -q nan out.obj && fail "NaN in the UVs: $(grep -m1 nan out.obj)" || pass "finite UVs"
expect_status 3 "sphere on an extent beyond double's range" -- meshtex-uv extent-overflow.obj --map sphere -o out.obj
grep -q "^meshtex-uv: error: extent-overflow.obj: the mesh's extent overflows" err.txt && pass "names the quantity" ||
  fail "message: $(cat err.txt)"
for output in stl glb gltf drc; do
  expect_status 5 "a value beyond float32 into $output" -- meshtex-convert beyond-float32.obj -o out.$output
  grep -q "^meshtex-convert: error: out.$output: .* stores float32, which cannot hold vertex 0's x = 1e+300$" err.txt &&
    pass "$output: one message naming the input vertex" || fail "$output: $(cat err.txt)"
done
expect_status 5 "a UV beyond float32 into glb" -- meshtex-convert uv-beyond-float32.obj -o out.glb
grep -q "cannot hold UV value 2's component 1 = 1e+300" err.txt && pass "names the UV value" || fail "$(cat err.txt)"
expect_status 3 "drc of faces that all repeat a vertex" -- meshtex-convert repeated-vertex.obj -o out.drc
grep -q "^meshtex-convert: error: out.drc: every face repeats a vertex position" err.txt && pass "says why" ||
  fail "$(cat err.txt)"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 1 2\nf 2 4 3\n' > some-repeated.obj
expect_status 0 "drc of a mesh with one face repeating a vertex" -- meshtex-convert some-repeated.obj -o out.drc
grep -q "warning: out.drc: drc cannot hold faces that repeat a vertex position: 1 of 2 dropped" err.txt &&
  pass "dropped with a warning" || fail "$(cat err.txt)"
expect_status 3 "sphere on collinear faces" -- meshtex-uv collinear.obj --map sphere -o out.obj
grep -q "^meshtex-uv: error: collinear.obj: every face has zero area" err.txt && pass "says why" || fail "$(cat err.txt)"

# Usage errors about a flag's value spell the flag as typed.
expect_flag() {  # expect_flag FLAG-AND-VALUE -- COMMAND...
  local typed=$1; shift 2
  expect_status 2 "$typed" -- "$@"
  grep -q "error: $typed: " err.txt && pass "spelled '$typed'" || fail "$typed: $(cat err.txt)"
}
expect_flag "--samples 3" -- meshtex-render "$SAMPLES/cube.obj" --samples 3 -o out.png
expect_flag "--fov 0" -- meshtex-render "$SAMPLES/cube.obj" --fov 0 -o out.png
expect_flag "--size 0x8" -- meshtex-render "$SAMPLES/cube.obj" --size 0x8 -o out.png
expect_flag "--views 0" -- meshtex-render "$SAMPLES/cube.obj" --views 0 -o out.png
expect_flag "--refract 20" -- meshtex-render "$SAMPLES/cube.obj" --refract 20 --environment height.png -o out.png
finish
