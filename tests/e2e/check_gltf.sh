# meshtex-check's glTF rules against the Khronos glTF-Validator: on small
# broken assets built by lib/broken_gltf.py (not by meshtex's writer), the
# set of (code, pointer) meshtex-check reports for the codes both tools have
# must be the validator's, in the text, JSON and JUnit reports; the issue's
# case (a wrong accessor max and a missing material) gives the validator's
# three errors; assets meshtex-pack writes have no glTF finding.
source "$(dirname "$0")/lib/common.bash"
ISSUES="$VALIDATOR_DIR/node_modules/gltf-validator/ISSUES.md"
python3 "$MESHTEX_SOURCE/tests/e2e/lib/broken_gltf.py" assets || { fail "broken_gltf.py"; finish; }
files=$(cd assets && ls *.gltf *.glb)
# The validator's codes meshtex-check has, and its own glTF rule.
common="ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND ACCESSOR_ELEMENT_OUT_OF_MIN_BOUND ACCESSOR_MAX_MISMATCH ACCESSOR_MIN_MISMATCH IMAGE_MIME_TYPE_INVALID IMAGE_UNEXPECTED_EOS IMAGE_UNRECOGNIZED_FORMAT INVALID_URI IO_ERROR MESH_PRIMITIVE_TOO_FEW_TEXCOORDS UNRESOLVED_REFERENCE"
[ "$(wc -w <<<"$files")" -ge 20 ] && pass "$(wc -w <<<"$files") crafted assets" || fail "assets: $files"

# The issue's case, without the validator: its three errors, at its pointers.
expect_status 3 "missing material: the reader refuses" -- meshtex-check --format json -o case.json assets/max-low-missing-material.gltf
python3 - case.json <<'PY' && pass "the validator's three errors" || fail "case: $(head -c 900 case.json)"
import json, sys
found = {(m["code"], m["pointer"]) for m in json.load(open(sys.argv[1]))["files"][0]["issues"]["messages"]}
want = {("UNRESOLVED_REFERENCE", "/meshes/0/primitives/0/material"), ("ACCESSOR_MAX_MISMATCH", "/accessors/0/max/1"),
        ("ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", "/accessors/0/max/1")}
assert want <= found, found
PY
grep -q "error ACCESSOR_MAX_MISMATCH /accessors/0/max/1: declared maximum 0.5 of component 1 is not the actual maximum 1" \
  <(meshtex-check assets/max-low-missing-material.gltf) && pass "text report" || fail "text report"
meshtex-check --format junit -o case.xml assets/max-low-missing-material.glb
python3 - case.xml <<'PY' && pass "JUnit: the glTF rules of a refused file fail" || fail "junit: $(head -c 900 case.xml)"
import sys, xml.etree.ElementTree as ET
cases = {c.get("name"): c for c in ET.parse(sys.argv[1]).getroot().iter("testcase")}
assert cases["MESH_UNREADABLE"].find("error") is not None
assert cases["UNRESOLVED_REFERENCE"].find("failure") is not None
assert "/meshes/0/primitives/0/material" in cases["UNRESOLVED_REFERENCE"].find("failure").text
assert cases["ACCESSOR_MAX_MISMATCH"].find("failure") is not None and cases["IO_ERROR"].find("failure") is None
PY
expect_status 0 "a broken PNG stream passes the validator, not meshtex-check's decode" -- \
  meshtex-check --fail-on error --ignore GLTF_IMAGE_UNDECODABLE assets/corrupt-image-data.gltf
expect_status 1 "GLTF_IMAGE_UNDECODABLE" -- meshtex-check assets/corrupt-image-data.gltf
grep -q "error GLTF_IMAGE_UNDECODABLE /images/0: " out.txt && pass "at the image" || fail "$(cat out.txt)"

# What meshtex-pack writes is clean.
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
mkdir -p ext
meshtex-normalmap bumps.png --mesh cube.obj -o normal.png -q && meshtex-pack cube.obj --base-color bumps.png --normal normal.png -o packed.glb -q &&
  meshtex-pack cube.obj --base-color bumps.png --normal normal.png --external -o ext/packed.gltf -q || fail "pack"
meshtex-check --format json -o packed.json packed.glb ext/packed.gltf
[ "$(json_get packed.json '[m["code"] for f in d["files"] for m in f["issues"]["messages"] if m["code"] in "'"$common"' GLTF_IMAGE_UNDECODABLE".split()]')" = "[]" ] &&
  pass "packed assets: no glTF finding" || fail "packed: $(head -c 900 packed.json)"

if ! have_gltf_validator; then
  echo "skipped: the comparison with the glTF-Validator: no node or no gltf-validator in $VALIDATOR_DIR (run scripts/install-deps)"
  finish
  exit 0
fi

# The codes both have: meshtex-check's rules that the validator's ISSUES.md lists.
meshtex-check --list-rules --format json >rules.json
python3 - rules.json "$ISSUES" >covered.txt <<'PY' || fail "covered codes"
import json, re, sys
ours = {r["code"] for r in json.load(open(sys.argv[1]))["rules"]}
theirs = set(re.findall(r"^\|([A-Z0-9_]+)\|", open(sys.argv[2]).read(), re.M))
print("\n".join(sorted(ours & theirs)))
PY
[ "$(echo $(cat covered.txt))" = "$common" ] && pass "$(wc -l <covered.txt) codes in common" || fail "codes in common: $(echo $(cat covered.txt))"

(cd assets && node "$MESHTEX_SOURCE/scripts/gltf-validate.js" "$VALIDATOR_DIR" $files >../validator.txt 2>&1)
[ $? -le 1 ] || fail "validator: $(head -c 600 validator.txt)"
(cd assets && meshtex-check --format json -o ../ours.json $files)
python3 - "$MESHTEX_SOURCE/schemas/check-report.schema.json" ours.json <<'PY' && pass "JSON report valid against the schema" || fail "schema"
import json, sys, jsonschema
jsonschema.validate(json.load(open(sys.argv[2])), json.load(open(sys.argv[1])), cls=jsonschema.Draft202012Validator)
PY
python3 - covered.txt validator.txt ours.json <<'PY' && pass "same (code, pointer) as the validator on every asset" || fail "differences above"
import json, sys
covered = set(open(sys.argv[1]).read().split())
theirs = {}
for line in open(sys.argv[2]):
    name, _, rest = line.rstrip("\n").partition(": ")
    if not rest or not name.endswith((".gltf", ".glb")):
        continue   # the second line of a message that holds a newline
    theirs.setdefault(name, set())
    fields = rest.split(" ", 2)
    if len(fields) == 3 and fields[1] in covered:
        theirs[name].add((fields[1], fields[2].split(":", 1)[0]))
ours = {f["uri"]: {(m["code"], m["pointer"]) for m in f["issues"]["messages"] if m["code"] in covered}
        for f in json.load(open(sys.argv[3]))["files"]}
bad = 0
for name in sorted(ours):
    if ours[name] != theirs.get(name):
        bad += 1
        print(f"{name}: meshtex-check {sorted(ours[name])}, validator {sorted(theirs.get(name, ()))}", file=sys.stderr)
findings = sum(len(v) for v in theirs.values())
print(f"{len(ours)} assets, {findings} validator findings in the common codes")
assert findings >= 20 and set(ours) == set(theirs)
sys.exit(1 if bad else 0)
PY
finish
