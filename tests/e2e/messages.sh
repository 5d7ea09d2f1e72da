# Messages that tell the user what to do (issue 19): each case from the
# issue gives the action that fixes it, meshtex-uv warns about overlap and
# stretch at the default verbosity, and -v prints every program's figures.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES/cube.obj" "$SAMPLES/bumps.png" .

expect_status 3 "empty standard input" -- meshtex-info </dev/null
grep -qx "meshtex-info: error: <stdin>: standard input is empty (pipe a mesh in, or give MESH as a file)" err.txt &&
  pass "says the input is empty" || fail "message: $(cat err.txt)"

expect_status 2 "render without -o" -- meshtex-render cube.obj
grep -q "give -o FILE.png (or .exr, .tif) or --image-format png" err.txt && pass "says how to name the output" ||
  fail "message: $(cat err.txt)"
expect_status 2 "an output without an image extension" -- meshtex-bake cube.obj -o baked
grep -q "'baked' has no image extension: name it .png, .exr or .tif, or give --image-format" err.txt &&
  pass "names the output and the fix" || fail "message: $(cat err.txt)"

printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > bare.obj
expect_status 3 "bake without UVs" -- meshtex-bake bare.obj --size 16 -o bare.png
grep -q "make an atlas with meshtex-atlas" err.txt && pass "a bake points to meshtex-atlas" || fail "message: $(cat err.txt)"
expect_status 3 "normal map without UVs" -- meshtex-normalmap bumps.png --mesh bare.obj -o bare-normal.png
grep -q "make an atlas with meshtex-atlas" err.txt && pass "a normal map points to meshtex-atlas" ||
  fail "message: $(cat err.txt)"

# Two concentric cubes: a sphere projection maps both onto the same texels.
python3 - <<'PY'
lines = []
for k, s in enumerate((1.0, 0.5)):
    for z in (-s, s):
        for y in (-s, s):
            for x in (-s, s):
                lines.append(f"v {x} {y} {z}")
    b = 8 * k + 1
    for f in ((0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)):
        lines.append("f " + " ".join(str(b + i) for i in f))
open("nested.obj", "w").write("\n".join(lines) + "\n")
PY
expect_status 0 "sphere map of nested cubes" -- meshtex-uv --map sphere nested.obj -o nested-uv.obj
grep -q "^meshtex-uv: warning: nested.obj: [0-9.]*% of the covered texels at 1024x1024 lie under overlapping faces" err.txt &&
  grep -q "meshtex-atlas" err.txt && pass "overlap reported at the default verbosity" || fail "stderr: $(cat err.txt)"
expect_status 0 "sphere map of one cube" -- meshtex-uv --map sphere --replace cube.obj -o cube-uv.obj
grep -q "overlapping" err.txt && fail "a cube's sphere map has no overlap: $(cat err.txt)" || pass "no overlap, no warning"

# One flag vocabulary; the old spellings still work for a release, with a
# warning, and give the same output.
meshtex-render cube.obj --samples 2 --size 64 -o new.png -q || fail "--samples 2"
expect_status 0 "old --aa 4" -- meshtex-render cube.obj --aa 4 --size 64x64 -o old.png
grep -qx "meshtex-render: warning: '--aa 4' is deprecated: use --samples=2 (read as such)" err.txt &&
  cmp -s new.png old.png && pass "--aa 4 is --samples 2, with a warning" || fail "--aa: $(cat err.txt)"
expect_status 0 "--uv-checker without a value before the mesh" -- meshtex-render --uv-checker cube.obj --size 32 -o c8.png
expect_status 0 "old --uv-checker 8" -- meshtex-render cube.obj --uv-checker 8 --size 32 -o c8-old.png
grep -q "use --uv-checker=8" err.txt && cmp -s c8.png c8-old.png && pass "--uv-checker 8 still reads, with a warning" ||
  fail "--uv-checker 8: $(cat err.txt)"
meshtex-normalmap bumps.png --extent 2 -o extent.png -q || fail "--extent"
expect_status 0 "old normalmap --size" -- meshtex-normalmap bumps.png --size 2 -o size.png
grep -q "'--size 2' is deprecated: use --extent=2" err.txt && cmp -s extent.png size.png &&
  pass "normalmap --size is --extent, with a warning" || fail "normalmap --size: $(cat err.txt)"

# -v prints the figures of the report for every program.
meshtex-atlas --replace cube.obj -o atlas.obj -q
check_figures() {   # check_figures SECTION COMMAND...: a "note: ...: SECTION: key value" line with -v
  local section=$1; shift
  "$@" -v >out.txt 2>err.txt || { fail "$1 -v: exit $?: $(head -c 300 err.txt)"; return; }
  grep -q "^$1: note: .*$section: [a-z_.]* " err.txt && pass "$1 -v prints its $section figures" ||
    fail "$1 -v: no $section figures: $(head -c 300 err.txt)"
}
check_figures atlas meshtex-atlas --replace cube.obj -o a.obj
check_figures projection meshtex-uv --map cylinder --replace cube.obj -o c.obj
check_figures counts meshtex-subdivide --levels 1 cube.obj -o s.obj
check_figures bake meshtex-bake atlas.obj --size 32 -o b.png
check_figures normalmap meshtex-normalmap bumps.png --mesh atlas.obj -o n.png
check_figures counts meshtex-convert cube.obj -o c.ply
check_figures displace meshtex-displace cube.obj --height bumps.png --levels 1 -o d.obj
check_figures render meshtex-render cube.obj --size 32x32 -o r.png
check_figures diff meshtex-diff cube.obj c.ply
check_figures revolve meshtex-revolve "$SAMPLES/vase.profile" -o v.obj
check_figures pack meshtex-pack atlas.obj --base-color b.png -o p.glb

validate_gltf "the packed asset" p.glb
finish
