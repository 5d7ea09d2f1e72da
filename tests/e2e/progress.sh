# Progress (meshtex(7), --progress): --progress=json lines whose fractions
# rise to 1 for every long stage of every program, nothing on a
# non-terminal without --progress, a bar on a terminal that a warning never
# shares a line with, and outputs byte-identical with and without progress
# and for 1 and 2 threads.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .
meshtex-subdivide -q --levels 4 cube.obj -o fine.obj || fail "fixture: fine.obj"
meshtex-atlas -q --replace --resolution 128 fine.obj -o atlas.obj || fail "fixture: atlas.obj"
meshtex-subdivide -q --levels 3 cube.obj -o other.obj || fail "fixture: other.obj"

# check_json FILE STAGE...: every line of FILE is a progress object with the
# documented fields; for each (stage, file) the fractions never fall and
# the last is 1; each STAGE is among them.
check_json() {
  local file=$1; shift
  python3 - "$file" "$@" <<'PY'
import json, re, sys
lines = open(sys.argv[1]).read().splitlines()
seen, last, problems = set(), {}, []
for line in lines:
    if re.match(r"meshtex-[a-z]+: (warning|note): ", line): continue   # diagnostics share standard error
    try:
        d = json.loads(line)
    except ValueError:
        problems.append("not JSON: " + line); continue
    for key in ("program", "stage", "done", "total", "fraction", "elapsed_seconds"):
        if key not in d: problems.append("no %s: %s" % (key, line))
    key = (d.get("stage"), d.get("file"))
    seen.add(d.get("stage"))
    if key in last and d["fraction"] < last[key]: problems.append("fraction fell: " + line)
    if d["total"] and abs(d["fraction"] - d["done"] / d["total"]) > 1e-3: problems.append("fraction: " + line)
    last[key] = d["fraction"]
problems += ["%s ends at %s" % (k, f) for k, f in last.items() if f != 1]
problems += ["no stage " + s for s in sys.argv[2:] if s not in seen]
print("; ".join(problems[:5]) if problems else "ok %d lines, stages %s" % (len(lines), sorted(seen)))
sys.exit(1 if problems else 0)
PY
}

# run_case NAME OUTPUT STAGES -- COMMAND...: with --progress=json, without
# it (nothing on standard error), and with 1 and 2 threads: one output.
run_case() {
  local name=$1 output=$2 stages=$3; shift 4
  "$@" --progress=json -o "p-$output" 2>progress.json >/dev/null || { fail "$name: exit $?: $(head -c 300 progress.json)"; return; }
  result=$(check_json progress.json $stages) && pass "$name: $result" || fail "$name: $result"
  "$@" --threads 1 -o "t1-$output" 2>quiet.txt >/dev/null || fail "$name --threads 1"
  grep -v ': warning: ' quiet.txt | grep -q . && fail "$name: printed without a terminal or --progress: $(head -c 300 quiet.txt)" ||
    pass "$name: nothing on a non-terminal without --progress"
  "$@" --threads 2 --progress -o "t2-$output" 2>/dev/null >/dev/null || fail "$name --threads 2"
  cmp -s "p-$output" "t1-$output" && cmp -s "p-$output" "t2-$output" &&
    pass "$name: output identical with and without progress, 1 and 2 threads" || fail "$name: outputs differ"
}

run_case "subdivide --levels" sub.obj "read parse subdivide encode write" -- meshtex-subdivide --levels 3 fine.obj
run_case "subdivide --tolerance" tol.ply "subdivide" -- meshtex-subdivide --tolerance 0.002 cube.obj
run_case "atlas" atlas.obj "atlas" -- meshtex-atlas --replace --resolution 256 fine.obj
run_case "bake" bake.png "bake" -- meshtex-bake atlas.obj --texture marble --ramp marble --size 256
run_case "normalmap" n.png "normalmap" -- meshtex-normalmap bumps.png
run_case "normalmap --mesh" nm.png "normalmap" -- meshtex-normalmap bumps.png --mesh atlas.obj
# Images decode and encode by rows: PNG through our decoder and encoder,
# EXR and TIFF through OpenImageIO.
run_case "normalmap png" n2.png "read decode normalmap encode write" -- meshtex-normalmap bumps.png
run_case "normalmap exr" n.exr "decode normalmap encode" -- meshtex-normalmap bumps.png
run_case "bake tif" bake.tif "bake encode" -- meshtex-bake atlas.obj --texture marble --size 128 --bits 16
run_case "render" r.png "render" -- meshtex-render fine.obj --size 128x128
run_case "render --views" rv.png "render" -- meshtex-render fine.obj --size 64x64 --views 4
run_case "check" check.txt "check" -- meshtex-check fine.obj other.obj atlas.obj cube.obj bumps.png
run_case "convert" conv.obj "read parse encode write" -- meshtex-convert fine.obj
# Draco output is measured once read back; PLY and OM input parse by bytes.
run_case "convert --measure" conv.drc "encode measure" -- meshtex-convert fine.obj
meshtex-convert -q fine.obj -o fine.ply && meshtex-convert -q fine.obj -o fine.om || fail "fixture: fine.ply, fine.om"
run_case "convert ply" conv2.om "parse" -- meshtex-convert fine.ply
run_case "convert om" conv3.ply "parse" -- meshtex-convert fine.om
run_case "displace" disp.obj "decode subdivide" -- meshtex-displace atlas.obj --height bumps.png --levels 1

# meshtex-diff writes its report to standard output.
meshtex-diff fine.obj other.obj --progress=json >/dev/null 2>progress.json
result=$(check_json progress.json distance) && pass "diff: $result" || fail "diff: $result"
meshtex-diff p-n2.png p-n.exr --progress=json >/dev/null 2>progress.json
result=$(check_json progress.json decode) && pass "diff of images: $result" || fail "diff of images: $result"
meshtex-diff fine.obj other.obj 2>quiet.txt >/dev/null
[ -s quiet.txt ] && fail "diff printed without --progress: $(head -c 300 quiet.txt)" || pass "diff: quiet without --progress"

# -q silences the bar, not the JSON lines a front end asked for.
meshtex-convert -q --progress cube.obj -o q.ply 2>q.txt
[ -s q.txt ] && fail "-q --progress printed: $(cat -v q.txt | head -c 300)" || pass "-q hides the bar"
meshtex-convert -q --progress=json cube.obj -o q.ply 2>q.txt
grep -q '"stage": "write"' q.txt && pass "-q keeps --progress=json" || fail "-q --progress=json: $(head -c 300 q.txt)"
expect_status 2 "--progress=foo is a usage error" -- meshtex-convert --progress=foo cube.obj -o q.ply

# On a terminal: a bar, cleared before the warning, which has its line to itself.
if script -qc true /dev/null >/dev/null 2>&1; then
  script -qc "meshtex-subdivide --levels 9 cube.obj -o big.ply" typescript >/dev/null
  grep -q 'subdivide \[#' typescript && pass "a bar on a terminal" || fail "no bar: $(head -c 400 typescript | cat -v)"
  python3 - typescript <<'PY' && pass "the warning is never on a bar's line" || fail "a warning shares a bar's line: $(cat -v typescript | head -c 600)"
import re, sys
text = open(sys.argv[1], errors="replace", newline="").read()   # keep the \r
for line in text.split("\n"):
    if "warning:" not in line: continue
    # What a terminal shows: the text after the last carriage return and erase-line.
    shown = re.split(r"\r(?:\x1b\[K)?", line.rstrip("\r"))[-1]
    if not shown.startswith("meshtex-subdivide: warning:") or "[#" in shown: sys.exit(1)
    # The bar's text must have been erased before the warning was printed.
    before = line[:line.index("meshtex-subdivide: warning:")]
    if before and not before.endswith("\r\x1b[K"): sys.exit(1)
PY
else
  echo "skipped: script(1) cannot run here"
fi
finish
