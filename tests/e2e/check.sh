# meshtex-check end to end: exit statuses (0 clean or warnings only, 1 on
# errors or --fail-on, 2 usage, 3 unreadable), the three report formats
# (JSON against the shipped schema, JUnit parsed as XML), config files,
# directories in order, and byte-identical reports for any thread count.
source "$(dirname "$0")/lib/common.bash"
SCHEMA="$MESHTEX_SOURCE/schemas/check-report.schema.json"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
# A bow tie: a non-manifold vertex (warning) and, with --closed, boundary errors.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n' > tie.obj
printf 'v 0 0 0\nv 1 0 0\nf 1 2 x\n' > broken.obj

expect_status 0 "sample cube passes" -- meshtex-check cube.obj
grep -q "^cube.obj: " out.txt && pass "text report names the file" || fail "text: $(cat out.txt)"
expect_status 0 "warnings do not fail" -- meshtex-check tie.obj
grep -q "warning MESH_NON_MANIFOLD_VERTEX /vertices/0:" out.txt && pass "finding with pointer" || fail "text: $(cat out.txt)"
expect_status 1 "--fail-on warning" -- meshtex-check --fail-on warning tie.obj
expect_status 1 "errors fail" -- meshtex-check --closed tie.obj
expect_status 0 "--ignore the errors" -- meshtex-check --closed --ignore MESH_BOUNDARY_EDGE tie.obj
expect_status 1 "--severity raises a warning" -- meshtex-check --severity MESH_NON_MANIFOLD_VERTEX=error tie.obj
expect_status 0 "--only another rule" -- meshtex-check --closed --only UV_MISSING,NORMAL_MISSING tie.obj
expect_status 3 "unreadable mesh" -- meshtex-check cube.obj broken.obj
grep -q "error MESH_UNREADABLE" out.txt && pass "reported as a finding" || fail "text: $(cat out.txt)"
expect_status 3 "missing file" -- meshtex-check no-such.obj
expect_status 2 "unknown rule" -- meshtex-check --ignore NO_SUCH_RULE cube.obj
expect_one_error_line meshtex-check
expect_status 2 "unknown flag" -- meshtex-check --bogus cube.obj
expect_status 2 "no asset" -- meshtex-check
expect_status 2 "bad --texel-density" -- meshtex-check --texel-density 5 cube.obj
mkdir -p assets/sub && cp tie.obj assets/b.obj && cp cube.obj assets/sub/a.obj && cp bumps.png assets/c.png && echo x > assets/notes.txt
expect_status 2 "directory without --recursive" -- meshtex-check assets

# JSON: the schema, the counts, input order.
expect_status 1 "json" -- meshtex-check --closed --format json -o report.json cube.obj tie.obj bumps.png
python3 - "$SCHEMA" report.json <<'PY' && pass "JSON report valid against the schema" || fail "schema: $(head -c 600 report.json)"
import json, sys, jsonschema
schema, doc = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.Draft202012Validator.check_schema(schema)
jsonschema.validate(doc, schema, cls=jsonschema.Draft202012Validator)
assert [f["uri"] for f in doc["files"]] == ["cube.obj", "tie.obj", "bumps.png"], doc["files"]
tie = doc["files"][1]["issues"]
assert tie["numErrors"] == 6 and tie["numWarnings"] == 2, tie
assert doc["files"][2]["kind"] == "image" and doc["files"][0]["passed"] is True
PY
python3 - "$SCHEMA" <<'PY' && pass "schema rejects a wrong document" || fail "schema accepts garbage"
import json, sys, jsonschema
schema = json.load(open(sys.argv[1]))
bad = {"generator": "x", "failOn": "error", "numErrors": 0, "numWarnings": 0, "numInfos": 0, "numHints": 0,
       "files": [{"uri": "a", "kind": "mesh", "info": {}, "passed": True,
                  "issues": {"numErrors": 0, "numWarnings": 0, "numInfos": 0, "numHints": 0, "truncated": False,
                             "messages": [{"code": "x", "message": "m", "severity": 7, "pointer": "/faces/a"}]}}]}
try:
    jsonschema.validate(bad, schema)
except jsonschema.ValidationError:
    sys.exit(0)
sys.exit(1)
PY

# JUnit parses as XML, one suite per file, failures where errors are.
expect_status 1 "junit" -- meshtex-check --closed --format junit -o report.xml cube.obj tie.obj
python3 - report.xml <<'PY' && pass "JUnit report parses as XML" || fail "junit: $(head -c 600 report.xml)"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert [s.get("name") for s in suites] == ["cube.obj", "tie.obj"]
assert suites[0].get("failures") == "0" and int(suites[1].get("failures")) >= 1
assert any(c.get("name") == "MESH_BOUNDARY_EDGE" and c.find("failure") is not None for c in suites[1].iter("testcase"))
PY

# Config files: JSON and TOML, and flags over them.
printf '{"ignore": ["MESH_BOUNDARY_EDGE"], "thresholds": {"closed": true}}\n' > ok.json
printf 'fail-on = "warning"\n' > strict.toml
expect_status 0 "config ignores the errors" -- meshtex-check --config ok.json tie.obj
expect_status 1 "TOML config fails on warnings" -- meshtex-check --config strict.toml tie.obj
expect_status 0 "a flag overrides the config" -- meshtex-check --config strict.toml --fail-on error tie.obj
printf '{"ignore": "MESH_BOUNDARY_EDGE"}\n' > wrong.json
expect_status 2 "config with a wrong type" -- meshtex-check --config wrong.json tie.obj
expect_one_error_line meshtex-check
grep -q "wrong.json" err.txt && pass "names the config" || fail "no name in $(cat err.txt)"

# Directories: sorted, only meshes and images, same bytes for any thread count.
expect_status 0 "recursive" -- meshtex-check -r assets --format json -o one.json --threads 1
python3 -c "import json,sys; print(' '.join(f['uri'] for f in json.load(open('one.json'))['files']))" > order.txt
[ "$(cat order.txt)" = "assets/b.obj assets/c.png assets/sub/a.obj" ] && pass "sorted, notes.txt left out" || fail "order: $(cat order.txt)"
expect_status 0 "two threads" -- meshtex-check -r assets --format json -o two.json --threads 2
cmp -s one.json two.json && pass "identical for 1 and 2 threads" || fail "reports differ by thread count"

# Without the image codec module beside it, a program still checks meshes
# and 8- and 16-bit PNGs (meshtex's own codec), and fails on other images
# with exit 5 and one line; MESHTEX_IMAGE_CODEC finds it.
mkdir -p alone && cp "$MESHTEX_BIN/meshtex-check" alone/
meshtex-normalmap bumps.png -o bumps-n.exr
expect_status 0 "meshes need no image codec" -- alone/meshtex-check cube.obj
expect_status 0 "nor do PNGs" -- alone/meshtex-check bumps.png
expect_status 5 "other images do" -- alone/meshtex-check bumps-n.exr
grep -q "IMAGE_UNREADABLE.*image support is not available" out.txt && pass "says why" || fail "text: $(cat out.txt)"
expect_status 0 "MESHTEX_IMAGE_CODEC" -- env MESHTEX_IMAGE_CODEC="$MESHTEX_BIN/meshtex-image-codec.so" alone/meshtex-check bumps-n.exr

# --list-rules names every code the man page documents, and the reverse.
expect_status 0 "list rules" -- meshtex-check --list-rules
grep -E '^[A-Z]' out.txt | awk '{print $1}' | sort > listed.txt
grep -oE '^\.B [A-Z][A-Z_]+$' "$MESHTEX_SOURCE/man/meshtex-check.1" | awk '{print $2}' | sort > documented.txt
[ -s listed.txt ] && cmp -s listed.txt documented.txt && pass "man page lists every rule ($(wc -l < listed.txt))" ||
  fail "rules and man page differ: $(diff listed.txt documented.txt | head -5 | tr '\n' ' ')"
# The text groups a code's findings and ends with a summary by code and
# severity; -v lists them all, and the json report keeps every one.
expect_status 1 "text report" -- meshtex-check --closed tie.obj
[ "$(grep -c '^  error MESH_BOUNDARY_EDGE' out.txt)" = 5 ] && grep -q '^  \.\.\. and 1 more MESH_BOUNDARY_EDGE$' out.txt &&
  pass "five of a code listed, the rest counted" || fail "text: $(cat out.txt)"
tail -n1 out.txt | grep -qE '^[0-9]+ codes: MESH_BOUNDARY_EDGE error x6, ' && pass "summary by code: $(tail -n1 out.txt)" ||
  fail "summary: $(tail -n1 out.txt)"
expect_status 1 "text report, -v" -- meshtex-check -v --closed tie.obj
[ "$(grep -c '^  error MESH_BOUNDARY_EDGE' out.txt)" = 6 ] && pass "-v lists every finding" || fail "-v text: $(cat out.txt)"
expect_status 1 "json report" -- meshtex-check --closed --format json tie.obj
[ "$(grep -c '"code": "MESH_BOUNDARY_EDGE"' out.txt)" = 6 ] && pass "json keeps every finding" || fail "json: $(head -c 600 out.txt)"
finish
