# Outputs are byte-identical across runs and thread counts.
source "$(dirname "$0")/lib/common.bash"
formats=$(mesh_formats) || exit 1
for format in $formats; do
  meshtex-convert -q --threads 1 "$SAMPLES/cube.obj" -o a.$format
  meshtex-convert -q --threads 2 "$SAMPLES/cube.obj" -o b.$format
  meshtex-convert -q "$SAMPLES/cube.obj" -o c.$format
  if cmp -s a.$format b.$format && cmp -s a.$format c.$format; then pass "$format deterministic"
  else fail "$format differs between runs or thread counts"; fi
done
meshtex-info --json --threads 1 "$SAMPLES/cube.obj" > a.json
meshtex-info --json --threads 3 "$SAMPLES/cube.obj" > b.json
cmp -s a.json b.json && pass "info deterministic" || fail "info JSON differs with thread count"
finish
