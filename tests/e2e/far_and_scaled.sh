# A mesh moved 1e6 from the origin, or scaled by 1e-6 or 1e6, gives the
# programs' results on the mesh where it was: the same UVs (within the
# input's own float rounding: a coordinate near 1e6 carries 1e-10 of it),
# the same subdivided positions moved back, byte-identical normal maps (the
# height range scaled with the mesh, since heights are in world units) and
# solid bakes in normalised space, and the same findings from meshtex-check.
# Runs on the Stanford bunny from the shared data, skipped where it is absent.
source "$(dirname "$0")/lib/common.bash"

BUNNY="$MESHTEX_SOURCE/../shared/data/meshes/bunny.obj"
if [ ! -f "$BUNNY" ]; then echo "skipped: $BUNNY is absent (the shared test data is not beside this clone)"; exit 0; fi

# moved SOURCE OUT SCALE OFFSET: SOURCE's positions times SCALE plus OFFSET
# on each axis, printed exactly (17 digits); every other line as it was.
moved() {
  python3 - "$@" <<'EOF'
import sys
source, out, scale, offset = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
with open(out, 'w') as f:
    for line in open(source):
        if line.startswith('v '):
            f.write('v %.17g %.17g %.17g\n' % tuple(float(c) * scale + offset for c in line.split()[1:4]))
        else:
            f.write(line)
EOF
}

# same_numbers PREFIX A B SCALE OFFSET TOLERANCE: the PREFIX lines ("v ",
# "vt ") of B, moved back by (x - OFFSET) / SCALE, are A's within TOLERANCE
# of A's extent, with as many lines. Prints the largest difference.
same_numbers() {
  python3 - "$@" <<'EOF'
import sys
prefix, a, b = sys.argv[1] + ' ', sys.argv[2], sys.argv[3]
scale, offset, tolerance = float(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
def rows(path): return [[float(c) for c in l.split()[1:]] for l in open(path) if l.startswith(prefix)]
ra, rb = rows(a), rows(b)
if not ra or len(ra) != len(rb): print(f'{len(ra)} against {len(rb)} lines'); sys.exit(1)
extent = max(max(r) - min(r) for r in zip(*ra))
worst = max(abs((y - offset) / scale - x) for p, q in zip(ra, rb) for x, y in zip(p, q)) / extent
print(f'{len(ra)} lines, largest difference {worst:.3g} of the extent')
sys.exit(0 if worst <= tolerance else 1)
EOF
}

meshtex-atlas -q "$BUNNY" -o base.obj || fail "atlas of the bunny"
cases="far:1:1e6 small:1e-6:0 big:1e6:0"
for c in $cases; do
  IFS=: read -r name scale offset <<<"$c"
  moved base.obj "$name.obj" "$scale" "$offset"
done

run_all() {  # run_all NAME SCALE: every program on NAME.obj
  local name=$1 scale=$2
  meshtex-uv -q "$name.obj" --map sphere --replace -o "uv-$name.obj" || fail "uv on $name"
  meshtex-subdivide -q "$name.obj" --levels 1 -o "sd-$name.obj" || fail "subdivide on $name"
  meshtex-normalmap -q "$SAMPLES/bumps.png" --mesh "$name.obj" --height-range "$scale" -o "nm-$name.png" ||
    fail "normalmap on $name"
  meshtex-bake -q "$name.obj" --size 128 --space normalised -o "bk-$name.png" || fail "bake on $name"
  meshtex-check "$name.obj" 2>&1 | tail -n +2 >"ck-$name.txt"   # the first line names the file
}
run_all base 1
for c in $cases; do
  IFS=: read -r name scale offset <<<"$c"
  run_all "$name" "$scale"
  # UVs are not moved with the mesh: compared as they are.
  report=$(same_numbers vt uv-base.obj "uv-$name.obj" 1 0 1e-8) && pass "uv on $name: $report" ||
    fail "uv on $name: $report"
  report=$(same_numbers v sd-base.obj "sd-$name.obj" "$scale" "$offset" 1e-8) && pass "subdivide on $name: $report" ||
    fail "subdivide on $name: $report"
  cmp -s nm-base.png "nm-$name.png" && pass "normalmap --mesh on $name: the same bytes" ||
    fail "normalmap --mesh on $name: the map differs"
  cmp -s bk-base.png "bk-$name.png" && pass "bake --space normalised on $name: the same bytes" ||
    fail "bake --space normalised on $name: the image differs"
  cmp -s ck-base.txt "ck-$name.txt" && pass "check on $name: the same findings" ||
    fail "check on $name: $(diff ck-base.txt "ck-$name.txt" | head -c 400)"
done
finish
