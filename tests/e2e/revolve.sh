# meshtex-revolve end to end: a profile from a file and from standard input,
# every output format, one-line errors for bad profiles (exit 3) and flags
# (exit 2), the report's figures and the depfile.
source "$(dirname "$0")/lib/common.bash"

cat > sphere.profile <<'EOF'
# a unit sphere, pole to pole
0 -1
0.7071067811865476, -0.7071067811865476
1 0
0.7071067811865476 0.7071067811865476
0 1
EOF

expect_status 0 "revolve a file" -- meshtex-revolve sphere.profile -o sphere.obj --segments 8
[ "$(grep -c '^v ' sphere.obj)" -eq $((2 + 3 * 8)) ] && pass "vertex count" || fail "vertices: $(grep -c '^v ' sphere.obj)"
[ "$(grep -c '^f ' sphere.obj)" -eq $((4 * 8)) ] && pass "face count" || fail "faces: $(grep -c '^f ' sphere.obj)"
grep -q '^vt 1 ' sphere.obj && pass "seam UVs at u = 1" || fail "no u = 1 on the seam"

expect_status 0 "revolve standard input to standard output" -- \
  sh -c 'meshtex-revolve --segments 8 --output-format obj < sphere.profile'
cmp -s out.txt sphere.obj && pass "stdin and file give the same bytes" || fail "stdin output differs from the file's"
expect_status 0 "explicit - for both" -- sh -c 'meshtex-revolve - -o - --segments 8 --output-format obj < sphere.profile'
cmp -s out.txt sphere.obj || fail "'-' differs from the implicit standard input"

formats=$(mesh_formats) || exit 1
for format in $formats; do
  expect_status 0 "write $format" -- meshtex-revolve sphere.profile -o sphere.$format --triangulate
  expect_status 0 "read back $format" -- meshtex-info --json sphere.$format
done
expect_status 0 "deterministic" -- meshtex-revolve sphere.profile -o again.glb --triangulate
cmp -s again.glb sphere.glb && pass "same bytes twice" || fail "two runs differ"
validate_gltf "revolved sphere GLB" sphere.glb

expect_status 0 "report and depfile" -- \
  meshtex-revolve "$SAMPLES/vase.profile" --smooth catmull-rom --tolerance 0.001 -o vase.ply --report r.json --depfile vase.d
for field in segments profile_points merged_points poles sharp_rings max_distance tolerance; do
  json_get r.json "d['revolve']['$field']" >/dev/null 2>&1 || fail "report lacks /revolve/$field"
done
json_get r.json 'd["revolve"]["tolerance"] == 0.001 and 0 < d["revolve"]["max_distance"] <= 0.001' \
  | grep -q True && pass "max_distance within the tolerance" || fail "report figures: $(head -c 600 r.json)"
json_get r.json 'd["revolve"]["poles"] == 1 and d["revolve"]["segments"] >= 3 and d["counts"]["faces"] > 0' \
  | grep -q True && pass "report counts" || fail "report counts: $(head -c 600 r.json)"
json_get r.json 'd["uv"]["flipped_faces"] == 0 and d["uv"]["triangles"] > 0' | grep -q True \
  && pass "report UV metrics" || fail "report UV metrics"
json_get r.json 'all(s in d["stages"] for s in ("read", "revolve", "write"))' | grep -q True \
  && pass "report stages" || fail "report stages: $(json_get r.json 'd["stages"]')"
grep -q "^vase.ply: .*samples/vase.profile$" vase.d && pass "depfile names the profile" || fail "depfile: $(cat vase.d)"

# Bad profiles: exit 3, one error line naming the file.
: > empty.profile
printf '1 0\n1 x\n' > garbage.profile
printf '0 0\n1 0\n1 1\n-0.5 2\n' > negative.profile
printf '0 0\n1 nan\n' > nan.profile
printf '1 1\n1 1\n' > zero.profile
head -c 3000 /dev/urandom > random.profile
for bad in empty garbage negative nan zero random; do
  expect_status 3 "bad profile: $bad" -- meshtex-revolve $bad.profile -o out.obj
  expect_one_error_line meshtex-revolve
  grep -q "error: $bad.profile: " err.txt || fail "$bad: error does not name the file: $(cat err.txt)"
done
grep -q "line 2" <(meshtex-revolve garbage.profile -o out.obj 2>&1) && pass "garbage error gives the line" || fail "no line number"
grep -q "point 4 has radius -0.5" <(meshtex-revolve negative.profile -o out.obj 2>&1) \
  && pass "negative radius names the point" || fail "negative radius message"
[ -e out.obj ] && fail "a failed run left an output file"
expect_status 3 "bad profile on standard input" -- sh -c 'meshtex-revolve -o out.obj < garbage.profile'
expect_one_error_line meshtex-revolve

# Bad flags: exit 2.
for flags in "--segments 2" "--sweep 0" "--sweep 400" "--tolerance -1" "--axis w" "--smooth cubic" \
             "--v-mode height" "--samples-per-span 0" "--no-such-flag"; do
  # shellcheck disable=SC2086
  expect_status 2 "bad flags: $flags" -- meshtex-revolve sphere.profile -o out.obj $flags
done
expect_status 2 "standard output needs --output-format" -- meshtex-revolve sphere.profile
# Flags are checked before the profile is read: a bad flag is a usage error even with a bad profile.
for flags in "--segments 2" "--sweep 400" "--tolerance -1" "--samples-per-span 0" "--crease-angle 200"; do
  # shellcheck disable=SC2086
  expect_status 2 "bad flags with a bad profile: $flags" -- meshtex-revolve garbage.profile -o out.obj $flags
  expect_one_error_line meshtex-revolve
  grep -q "garbage.profile" err.txt && fail "$flags: the profile was read: $(cat err.txt)"
done
expect_status 0 "partial sweep" -- meshtex-revolve sphere.profile --sweep 90 --segments 1 -o quarter.obj

# Repeated points: a warning, and the count in the report.
printf '0 0\n1 0\n1 0\n1 1\n0 1\n' > repeated.profile
expect_status 0 "repeated points" -- meshtex-revolve repeated.profile -o rep.obj --report rep.json
grep -q "warning: repeated.profile: merged 1 repeated profile point" err.txt && pass "merge warning" \
  || fail "merge warning: $(cat err.txt)"
[ "$(json_get rep.json 'd["revolve"]["merged_points"]')" = 1 ] || fail "merged_points in the report"
finish
