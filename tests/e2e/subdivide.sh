# meshtex-subdivide end to end: files and pipes, the report's figures,
# one-line errors with the documented statuses, byte-identical reruns.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" .

expect_status 0 "level 2 with a report" -- meshtex-subdivide --levels 2 cube.obj -o cube2.obj --report r.json
[ "$(json_get r.json 'd["counts"]["faces"]')" = 96 ] && pass "96 faces" || fail "faces: $(json_get r.json 'd["counts"]')"
[ "$(json_get r.json 'd["subdivide"]["max_sharpness"]')" = 2.5 ] && pass "sample crease sharpness" || fail "sharpness"
meshtex-info --json cube2.obj > info.json
[ "$(json_get info.json 'd["attributes"]["uv"]')" = True ] && pass "UVs kept" || fail "UVs lost"
[ "$(json_get info.json 'd["topology"]["boundary_edges"]')" = 0 ] && pass "still closed" || fail "opened up"

expect_status 0 "limit refines past the 2.5 crease" -- meshtex-subdivide --limit --levels 1 cube.obj -o lim.obj --report l.json
[ "$(json_get l.json 'd["subdivide"]["limit_levels"]')" = 3 ] && pass "limit at level 3" || fail "limit level"

expect_status 0 "tolerance with a report" -- meshtex-subdivide --tolerance 0.002 --tolerance-relative cube.obj -o tol.obj --report t.json
python3 - t.json <<'PY' && pass "tolerance met, measured, fewer faces than uniform" || fail "tolerance report: $(cat t.json)"
import json, sys
d = json.load(open(sys.argv[1]))
s, c = d["subdivide"], d["counts"]
assert s["tolerance_met"] and 0 < s["max_distance"] <= s["tolerance"], s
assert c["faces"] < s["uniform_faces"], (c, s)
PY
meshtex-info --json tol.obj > tinfo.json
[ "$(json_get tinfo.json 'd["topology"]["boundary_edges"]')" = 0 ] && pass "tolerance output closed" || fail "tolerance output opened"
meshtex-subdivide --tolerance 0.01 --threads 1 cube.obj -o t1.obj && meshtex-subdivide --tolerance 0.01 --threads 2 cube.obj -o t2.obj
cmp -s t1.obj t2.obj && pass "tolerance output identical for 1 and 2 threads" || fail "thread count changed the tolerance output"
# The face budget: the finest output within it, a warning, exit 1; 0 with
# --best-effort; a budget of 0 is a usage error.
expect_status 1 "face budget stops the tolerance" -- meshtex-subdivide --tolerance 1e-5 --max-faces 2000 cube.obj -o budget.obj --report b.json
grep -q "warning: .*--max-faces 2000" err.txt && pass "the warning names --max-faces" || fail "warning: $(cat err.txt)"
[ "$(json_get b.json 'd["subdivide"]["budget_exceeded"] and not d["subdivide"]["tolerance_met"] and d["counts"]["faces"] <= 2000')" = True ] \
  && pass "report: over budget, within it" || fail "budget report: $(cat b.json)"
[ -s budget.obj ] && pass "the output within the budget is written" || fail "no output"
expect_status 0 "best effort" -- meshtex-subdivide --tolerance 1e-5 --max-faces 2000 --best-effort cube.obj -o best.obj
cmp -s budget.obj best.obj && pass "the same output either way" || fail "best effort changed the output"
expect_status 2 "a zero face budget" -- meshtex-subdivide --tolerance 0.01 --max-faces 0 cube.obj -o x.obj
expect_status 2 "tolerance with levels" -- meshtex-subdivide --tolerance 0.01 --levels 2 cube.obj -o x.obj
expect_status 2 "tolerance with limit" -- meshtex-subdivide --tolerance 0.01 --limit cube.obj -o x.obj
expect_status 2 "relative without a tolerance" -- meshtex-subdivide --tolerance-relative cube.obj -o x.obj
expect_status 2 "negative tolerance" -- meshtex-subdivide --tolerance -1 cube.obj -o x.obj

cat cube.obj | meshtex-subdivide --output-format ply > piped.ply && [ -s piped.ply ] && pass "pipe" || fail "pipe"

meshtex-subdivide --levels 2 --threads 1 cube.obj -o a.obj && meshtex-subdivide --levels 2 --threads 2 cube.obj -o b.obj
cmp -s a.obj b.obj && pass "identical for 1 and 2 threads" || fail "thread count changed the output"

expect_status 3 "loop on quads" -- meshtex-subdivide --scheme loop cube.obj -o x.obj
expect_one_error_line meshtex-subdivide
grep -q "face 0" err.txt && pass "names the face" || fail "no face in: $(cat err.txt)"
[ ! -e x.obj ] && pass "no partial output" || fail "x.obj written"
expect_status 2 "levels out of range" -- meshtex-subdivide --levels 11 cube.obj -o x.obj
expect_status 2 "unknown scheme" -- meshtex-subdivide --scheme doo-sabin cube.obj -o x.obj
expect_status 2 "limit normals without limit" -- meshtex-subdivide --limit-normals cube.obj -o x.obj
printf 'v 0 0 0\nf 1 2 3\n' > bad.obj
expect_status 3 "index out of range" -- meshtex-subdivide bad.obj -o x.obj
expect_one_error_line meshtex-subdivide
expect_status 2 "a bad flag wins over a bad input" -- meshtex-subdivide --limit-normals bad.obj -o x.obj
finish
