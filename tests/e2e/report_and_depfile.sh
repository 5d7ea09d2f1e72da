# --report writes the JSON the contract names; --depfile a Make rule.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "my cube.obj"
expect_status 0 "convert with report and depfile" -- \
  meshtex-convert "my cube.obj" -o cube.drc --report r.json --depfile cube.d
python3 -m json.tool r.json >/dev/null && pass "report is JSON" || fail "report is not JSON"
[ "$(json_get r.json 'd["tool"]')" = meshtex-convert ] || fail "report tool"
[ "$(json_get r.json 'd["exit_status"]')" = 0 ] || fail "report exit status"
[ "$(json_get r.json 'd["inputs"]')" = "['my cube.obj']" ] || fail "report inputs: $(json_get r.json 'd["inputs"]')"
[ "$(json_get r.json 'd["counts"]["faces"]')" = 6 ] || fail "report face count"
json_get r.json 'd["stages"]["read"]["wall_seconds"] >= 0' | grep -q True || fail "report stage time"
json_get r.json 'd["error"]["max_position"] < 1e-3 and d["error"]["max_uv"] < 1e-2' | grep -q True \
  && pass "report gives quantization error" || fail "report error figures: $(cat r.json)"
[ "$(cat cube.d)" = "$(printf 'cube.drc: my\\ cube.obj\n\nmy\\ cube.obj:')" ] && pass "depfile rule" || fail "depfile: $(cat cube.d)"
expect_status 3 "failed run still reports" -- meshtex-info no-such.obj --report bad.json
[ "$(json_get bad.json 'd["exit_status"]')" = 3 ] && pass "failure report" || fail "failure report: $(cat bad.json)"
expect_status 2 "depfile needs an output file" -- meshtex-info "my cube.obj" --depfile x.d
[ -e x.d ] && fail "depfile written without an output"
finish
