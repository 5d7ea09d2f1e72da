# --tile and --region on meshtex-normalmap, meshtex-render and meshtex-bake, joined by
# meshtex-assemble: for 1, 3 and 7 bands and a 2 x 2 grid of regions the
# assembled image is byte-identical (cmp) to the single run's, for 8- and
# 16-bit PNG and EXR; its refusals (a missing tile, an overlapping pair,
# tiles of other inputs or sizes, a truncated tile) are one line, exit 3;
# report merging is checked on hand-made reports.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .

# split_and_join NAME EXT W H COMMAND...: COMMAND -o whole.EXT, then as
# bands and regions, each set assembled and compared with the whole.
split_and_join() {
  local name=$1 ext=$2 w=$3 h=$4; shift 4
  expect_status 0 "$name: whole" -- "$@" -o "$name-whole.$ext"
  for count in 1 3 7; do
    local tiles=() reports=()
    for ((i = 0; i < count; i++)); do
      "$@" --tile "$i/$count" -o "$name-$i-of-$count.$ext" --report "$name-$i-of-$count.json" 2>err.txt ||
        fail "$name: tile $i/$count: $(cat err.txt)"
      tiles+=("$name-$i-of-$count.$ext")
      reports+=(--tile-report "$name-$i-of-$count.json")
    done
    expect_status 0 "$name: assemble $count tiles" -- meshtex-assemble "${tiles[@]}" -o "$name-$count.$ext" \
      --report "$name-$count.json" "${reports[@]}"
    cmp -s "$name-whole.$ext" "$name-$count.$ext" && pass "$name: $count tiles == whole" ||
      fail "$name: $count tiles differ from the whole run"
  done
  local a=$((w / 3)) b=$((h / 2 + 1)) regions=()
  for r in "0,0,$a,$b" "$a,0,$((w - a)),$b" "0,$b,$a,$((h - b))" "$a,$b,$((w - a)),$((h - b))"; do
    "$@" --region "$r" -o "$name-r${#regions[@]}.$ext" 2>err.txt || fail "$name: region $r: $(cat err.txt)"
    regions+=("$name-r${#regions[@]}.$ext")
  done
  expect_status 0 "$name: assemble regions" -- meshtex-assemble "${regions[@]}" -o "$name-regions.$ext"
  cmp -s "$name-whole.$ext" "$name-regions.$ext" && pass "$name: regions == whole" ||
    fail "$name: regions differ from the whole run"
}

for depth in "png 8" "png 16" "exr 16" "exr 32"; do
  set -- $depth
  split_and_join "nm-image-$1-$2" "$1" 64 64 meshtex-normalmap bumps.png --height-range 0.05 --bits "$2"
  split_and_join "nm-mesh-$1-$2" "$1" 64 64 meshtex-normalmap bumps.png --mesh cube.obj --padding 4 --bits "$2"
done
split_and_join render-png png 96 80 meshtex-render cube.obj --albedo bumps.png --size 96x80 --samples 2 --shadows
split_and_join render-exr exr 96 80 meshtex-render cube.obj --show-seams --size 96x80
split_and_join render-wire png 61 37 meshtex-render cube.obj --wireframe --size 61x37 --samples 4

# meshtex-bake's solid bakes: a small padding leaves texels to the fill,
# which meshtex-assemble runs over the joined tiles; data and sRGB colour,
# odd sizes, and a grid picked by --tolerance (from the whole image's probes).
for depth in "png 8" "png 16" "exr 16" "exr 32"; do
  set -- $depth
  split_and_join "bake-$1-$2" "$1" 64 64 meshtex-bake cube.obj --texture marble --size 64 --padding 2 --bits "$2"
  split_and_join "bake-ramp-$1-$2" "$1" 61 37 meshtex-bake cube.obj --texture 'marble(p*3)' --ramp marble \
    --size 61x37 --padding 1 --samples 3 --bits "$2"
done
split_and_join bake-tolerance png 50 50 meshtex-bake cube.obj --texture granite --size 50 --tolerance 0.01 \
  --gutter fold --padding 0
filled=$(meshtex-bake cube.obj --texture marble --size 64 --padding 2 -o w.png --report - |
  python3 -c 'import json,sys; b=json.load(sys.stdin)["bake"]; print(b["filled_texels"], b["covered_texels"])')
[ "${filled%% *}" -gt 0 ] && pass "the bake leaves $filled (filled, covered) texels" ||
  fail "no texel left to the fill: the fill is not tested"
[ "$(json_get bake-png-8-7.json 'd["merged"]["bake"]["filled_texels"], d["merged"]["bake"]["covered_texels"]' |
  tr -d '(),')" = "$filled" ] && pass "merged filled and covered texels = whole run's" ||
  fail "merged bake counts: $(json_get bake-png-8-7.json 'd["merged"]["bake"]')"
meshtex-bake cube.obj --size 64 --padding 2 --tile 1/3 -o bt1.png --threads 1 &&
  meshtex-bake cube.obj --size 64 --padding 2 --tile 1/3 -o bt3.png --threads 3 && cmp -s bt1.png bt3.png &&
  pass "a bake tile is the same for 1 and 3 threads" || fail "a bake tile depends on the thread count"
meshtex-bake cube.obj --size 64 --padding 2 --tile 0/2 -o bp0.png
meshtex-bake cube.obj --size 64 --padding 2 --tile 1/2 --texture wood -o bp1.png
expect_status 3 "bake tiles of other textures" -- meshtex-assemble bp0.png bp1.png -o out.png
expect_one_error_line meshtex-assemble
expect_status 2 "--tile with --also-render" -- meshtex-bake cube.obj --size 64 --tile 0/2 -o bad.png \
  --also-render bad-preview.png
expect_status 2 "--tile with --from" -- meshtex-bake cube.obj --from cube.obj --map normal --size 64 --tile 0/2 \
  -o bad.png
expect_one_error_line meshtex-bake

# The same with another thread count: the tiles do not depend on it.
meshtex-render cube.obj --size 96x80 --tile 1/3 -o t1.png --threads 1 &&
  meshtex-render cube.obj --size 96x80 --tile 1/3 -o t1b.png --threads 3 && cmp -s t1.png t1b.png &&
  pass "a tile is the same for 1 and 3 threads" || fail "a tile depends on the thread count"

# The merged report: counts summed, stage times summed.
whole_fragments=$(meshtex-render cube.obj --albedo bumps.png --size 96x80 --samples 2 --shadows -o w.png --report - |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["render"]["fragments"])')
merged=$(json_get render-png-7.json 'd["merged"]["render"]["fragments"]')
[ "$merged" = "$whole_fragments" ] && pass "merged fragments = whole run's ($merged)" ||
  fail "merged fragments $merged, whole $whole_fragments"
covered=$(meshtex-normalmap bumps.png --mesh cube.obj --padding 4 -o w.png --report - |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["normalmap"]["covered_texels"])')
[ "$(json_get nm-mesh-png-8-3.json 'd["merged"]["normalmap"]["covered_texels"]')" = "$covered" ] &&
  pass "merged covered texels = whole run's" || fail "covered texels: $(json_get nm-mesh-png-8-3.json 'd["merged"]')"
python3 - nm-image-png-8-3.json nm-image-png-8-0-of-3.json nm-image-png-8-1-of-3.json nm-image-png-8-2-of-3.json <<'PY' &&
import json, sys
m, *tiles = [json.load(open(p)) for p in sys.argv[1:]]
for stage in ("read", "bake", "write"):
    for t in ("wall_seconds", "cpu_seconds"):
        want = sum(r["stages"][stage][t] for r in tiles)
        assert abs(m["merged"]["stages"][stage][t] - want) < 1e-12, (stage, t)
assert m["merged"]["tile"]["texels"] == 64 * 64 and m["merged"]["tile"]["tiles"] == 3
PY
  pass "merged stage times are the tiles' sums" || fail "merged stages: $(cat nm-image-png-8-3.json)"

# Report arithmetic on hand-made reports: max of max, means weighted by
# texels (or by the count a rule names), RMS through sums of squares.
python3 - <<'PY'
import json
def report(y, h, stage, count, mx, mean, rms, covered, cmean):
    return {"tool": "meshtex-render", "threads": 2, "inputs": ["a.obj"], "outputs": ["t%d.png" % y],
            "warnings": [], "exit_status": 0, "stages": {"render": {"wall_seconds": stage, "cpu_seconds": 2 * stage}},
            "x": {"count": count, "max": mx, "mean": mean, "rms": rms, "covered": covered, "cmean": cmean,
                  "size": 7, "name": "same"},
            "tile": {"x": 0, "y": y, "width": 4, "height": h, "full_width": 4, "full_height": 2, "texels": 4 * h,
                     "digest": "00000000deadbeef",
                     "merge": {"/x/count": "sum", "/x/max": "max", "/x/mean": "mean", "/x/rms": "rms",
                               "/x/covered": "sum", "/x/cmean": "mean:/x/covered"}}}
json.dump(report(0, 1, 1.25, 5, 0.5, 1.0, 1.0, 1, 1.0), open("a.json", "w"))
json.dump(report(1, 1, 2.5, 7, 0.25, 3.0, 3.0, 3, 5.0), open("b.json", "w"))
bad = report(1, 1, 2.5, 7, 0.25, 3.0, 3.0, 3, 5.0); bad["x"]["name"] = "other"
json.dump(bad, open("c.json", "w"))
PY
meshtex-render cube.obj --size 4x2 --tile 0/2 -o h0.png && meshtex-render cube.obj --size 4x2 --tile 1/2 -o h1.png
expect_status 0 "assemble with hand-made reports" -- meshtex-assemble h0.png h1.png -o h.png --report m.json \
  --tile-report a.json --tile-report b.json
python3 - <<'PY' && pass "report arithmetic: sum, max, weighted mean, RMS" || fail "merged: $(cat m.json)"
import json, math
m = json.load(open("m.json"))["merged"]
x = m["x"]
assert x["count"] == 12 and x["max"] == 0.5, x
assert abs(x["mean"] - 2.0) < 1e-15, x                       # (4 * 1 + 4 * 3) / 8
assert abs(x["rms"] - math.sqrt((4 * 1 + 4 * 9) / 8)) < 1e-15, x
assert abs(x["cmean"] - (1 * 1 + 3 * 5) / 4) < 1e-15, x      # weighted by /x/covered
assert x["size"] == 7 and x["name"] == "same" and x["covered"] == 4
assert abs(m["stages"]["render"]["wall_seconds"] - 3.75) < 1e-15
assert m["outputs"] == ["t0.png", "t1.png"] and m["inputs"] == ["a.obj"]
PY
expect_status 3 "reports that disagree" -- meshtex-assemble h0.png h1.png -o h.png --report m.json \
  --tile-report a.json --tile-report c.json
expect_one_error_line meshtex-assemble
expect_status 2 "one report for two tiles" -- meshtex-assemble h0.png h1.png -o h.png --tile-report a.json

# Refusals: one line naming the file and the problem, exit 3, no output.
r() { meshtex-render cube.obj --size 96x80 "$@"; }
r --tile 0/3 -o p0.png && r --tile 1/3 -o p1.png && r --tile 2/3 -o p2.png && r --region 0,20,96,10 -o over.png
expect_status 3 "a missing tile" -- meshtex-assemble p0.png p2.png -o out.png
expect_one_error_line meshtex-assemble
grep -q "rows 26-52" err.txt && pass "names the missing rows" || fail "missing rows: $(cat err.txt)"
[ ! -e out.png ] && pass "no output" || fail "a refused assembly wrote out.png"
expect_status 3 "an overlapping pair" -- meshtex-assemble p0.png p1.png p2.png over.png -o out.png
expect_one_error_line meshtex-assemble
grep -q "overlaps" err.txt && pass "names the overlap" || fail "overlap: $(cat err.txt)"
r --tile 1/3 --background 10,10,10 -o other.png
expect_status 3 "tiles of other settings" -- meshtex-assemble p0.png other.png p2.png -o out.png
expect_one_error_line meshtex-assemble
grep -q "other.png.*digest" err.txt && pass "names the tile and the digest" || fail "digest: $(cat err.txt)"
sed 's/^v 1 0 0$/v 1.5 0 0/' cube.obj >cube2.obj
meshtex-render cube2.obj --size 96x80 --tile 1/3 -o input.png
expect_status 3 "tiles of other inputs" -- meshtex-assemble p0.png input.png p2.png -o out.png
expect_one_error_line meshtex-assemble
meshtex-render cube.obj --size 96x81 --tile 1/3 -o size.png
expect_status 3 "tiles of another size" -- meshtex-assemble p0.png size.png p2.png -o out.png
expect_one_error_line meshtex-assemble
grep -q "96x81" err.txt && pass "names the size" || fail "size: $(cat err.txt)"
head -c $(($(stat -c %s p1.png) - 40)) p1.png >cut.png
expect_status 3 "a truncated tile" -- meshtex-assemble p0.png cut.png p2.png -o out.png
expect_one_error_line meshtex-assemble
meshtex-render cube.obj --size 96x80 -o plain.png
expect_status 3 "an image that is no tile" -- meshtex-assemble plain.png -o out.png
expect_one_error_line meshtex-assemble
expect_status 2 "another format than the tiles'" -- meshtex-assemble p0.png p1.png p2.png -o out.exr

# Usage errors of the flags.
for bad in "3/3" "-1/3" "1/0" "x/3" "1" "0/81"; do
  expect_status 2 "--tile $bad" -- meshtex-render cube.obj --size 96x80 --tile "$bad" -o bad.png
done
for bad in "0,0,0,5" "90,0,10,10" "0,0,96" "0,-1,5,5"; do
  expect_status 2 "--region $bad" -- meshtex-normalmap bumps.png --region "$bad" -o bad.png
done
expect_status 5 "a TIFF tile, which cannot hold the metadata" -- meshtex-render cube.obj --tile 0/2 -o bad.tif
expect_one_error_line meshtex-render
expect_status 2 "--tile with --region" -- meshtex-render cube.obj --tile 0/2 --region 0,0,4,4 -o bad.png
expect_status 2 "--tile from standard input" -- sh -c 'meshtex-normalmap - --tile 0/2 -o bad.png <bumps.png'
[ ! -e bad.png ] && [ ! -e bad.tif ] && pass "no output for usage errors" || fail "bad.png or bad.tif written"
finish
