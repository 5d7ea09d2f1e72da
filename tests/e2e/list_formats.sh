# meshtex-convert --list-formats: one line of four columns per format, and
# every claim in it holds: each name and extension is written and sniffed as
# that format, --help lists the same names, lossy formats are the ones whose
# error is measured, and a conversion warns exactly about what the listed
# capabilities leave out.
source "$(dirname "$0")/lib/common.bash"

expect_status 0 "--list-formats" -- meshtex-convert --list-formats
cp out.txt list.txt
[ -s list.txt ] && awk 'NF != 4 || ($3 != "lossy" && $3 != "exact") { exit 1 }' list.txt &&
  pass "$(wc -l < list.txt) lines of name, extensions, lossy|exact, capabilities" || fail "malformed: $(cat list.txt)"
[ "$(awk '{print $1}' list.txt | sort | uniq -d)" = "" ] && pass "names unique" || fail "a name is listed twice"
awk '{ split($2, e, ","); if (e[1] != $1) exit 1 }' list.txt && pass "each name is its first extension" ||
  fail "names and extensions: $(cat list.txt)"
names=$(awk '{print $1}' list.txt | paste -sd, | sed 's/,/, /g')
meshtex-convert --help | tr -s ' \n' ' ' | grep -qF "($names)" && pass "--help lists the same formats" ||
  fail "--help does not list ($names)"

while read -r name extensions lossiness holds; do
  has() { [[ ",$holds," == *",$1,"* ]]; }
  for extension in ${extensions//,/ }; do
    meshtex-convert -q "$SAMPLES/cube.obj" -o cube.$extension --report r.json ||
      { fail "$name: cannot write .$extension"; continue; }
    [ "$(json_get r.json 'd["output_format"]')" = "$name" ] || fail ".$extension is not written as $name"
    meshtex-convert -q --output-format obj cube.$extension --report r.json < /dev/null > /dev/null &&
      [ "$(json_get r.json 'd["input_format"]')" = "$name" ] || fail ".$extension is not read back as $name"
  done
  # The sample cube has quads, UVs, normals and creases.
  meshtex-convert "$SAMPLES/cube.obj" -o "cube.$name" --report r.json 2> err.txt
  [ "$(json_get r.json '"error" in d')" = "$([ $lossiness = lossy ] && echo True || echo False)" ] ||
    fail "$name: listed $lossiness, but the error measurement says otherwise"
  for pair in "uv:cannot hold UVs" "normals:cannot hold normals" "creases:cannot hold creases" \
              "polygons:holds triangles only"; do
    capability=${pair%%:*} warning=${pair#*:}
    if has $capability; then ! grep -q "$warning" err.txt; else grep -q "$warning" err.txt; fi ||
      fail "$name: '$capability' listed as $(has $capability && echo held || echo not held), warnings: $(cat err.txt)"
  done
  pass "$name ($extensions): written, sniffed, and warned as listed"
done < list.txt
finish
