# Standard input and output: every format through a pipe, content sniffed.
source "$(dirname "$0")/lib/common.bash"

formats=$(mesh_formats) || exit 1
for format in $formats; do
  meshtex-convert -q "$SAMPLES/cube.obj" -o cube.$format || fail "write $format"
  # Pipe in (content sniffed, no --input-format) and out (--output-format).
  if cat cube.$format | meshtex-convert -q --output-format obj > piped.obj 2>err.txt; then
    meshtex-info --json piped.obj > piped.json && meshtex-info --json cube.$format > direct.json
    a=$(json_get piped.json 'd["counts"]["faces"], d["counts"]["vertices"]')
    b=$(json_get direct.json 'd["counts"]["faces"], d["counts"]["vertices"]')
    [ "$a" = "$b" ] && pass "$format through a pipe: $a" || fail "$format piped $a vs direct $b"
  else
    fail "$format through a pipe: $(cat err.txt)"
  fi
  # Same bytes whether written to a file or to standard output.
  meshtex-convert -q "$SAMPLES/cube.obj" --output-format $format > stdout.$format
  cmp -s stdout.$format cube.$format && pass "$format: stdout equals file" || fail "$format: stdout differs from file"
done
# '-' names standard input explicitly, and info reads a pipe.
cat "$SAMPLES/cube.obj" | meshtex-info - > info.txt || fail "info from a pipe"
grep -q "^vertices *8$" info.txt && pass "info from a pipe" || fail "info from a pipe: $(cat info.txt)"
finish
