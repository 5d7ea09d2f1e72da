# meshtex-diff end to end: exit 0 within tolerance and 1 over it, for meshes
# and images, the report, the difference image and the documented errors.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
awk '/^v /{ printf "v %.17g %s %s\n", $2 + 0.01, $3, $4; next } { print }' cube.obj > moved.obj

expect_status 0 "identical meshes" -- meshtex-diff cube.obj cube.obj
expect_status 1 "moved by 0.01" -- meshtex-diff cube.obj moved.obj --report r.json
python3 - r.json <<'PY' && pass "Hausdorff 0.01 reported" || fail "report: $(cat r.json)"
import json, sys
d = json.load(open(sys.argv[1]))["diff"]
assert abs(d["hausdorff"] - 0.01) < 1e-11 and d["passed"] is False and d["topology_matches"], d
PY
expect_status 0 "within --max-distance" -- meshtex-diff cube.obj moved.obj --max-distance 0.011
expect_status 0 "relative" -- meshtex-diff cube.obj moved.obj --max-distance 0.01 --relative
expect_status 1 "relative too tight" -- meshtex-diff cube.obj moved.obj --max-distance 0.001 --relative

expect_status 0 "identical images" -- meshtex-diff bumps.png bumps.png
oiiotool bumps.png --addc 0.01 -d uint16 -o brighter.png 2>/dev/null
expect_status 1 "brighter image" -- meshtex-diff bumps.png brighter.png --report i.json -o d.png --diff-scale 10
[ "$(json_get i.json 'd["diff"]["percent_over"] > 99')" = True ] && pass "nearly every texel over" || fail "report: $(cat i.json)"
[ -s d.png ] && pass "difference image" || fail "no difference image"
expect_status 0 "within --fail" -- meshtex-diff bumps.png brighter.png --fail 0.011
expect_status 0 "within --fail-percent" -- meshtex-diff bumps.png brighter.png --fail-percent 100
oiiotool bumps.png --resize 32x32 -o small.png 2>/dev/null
expect_status 3 "different sizes" -- meshtex-diff bumps.png small.png
expect_one_error_line meshtex-diff
grep -q "small.png" err.txt && pass "names the image" || fail "no name in: $(cat err.txt)"
expect_status 2 "image against mesh" -- meshtex-diff bumps.png cube.obj
expect_status 3 "missing file" -- meshtex-diff cube.obj no-such.obj
expect_status 2 "one input" -- meshtex-diff cube.obj
finish
