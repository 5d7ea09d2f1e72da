# Every program has a man page that passes mandoc's lint and documents every
# flag its --help lists.
source "$(dirname "$0")/lib/common.bash"
command -v mandoc >/dev/null || { echo "mandoc not installed: skipped"; exit 77; }
for page in "$MESHTEX_SOURCE"/man/*.[17]; do
  out=$(mandoc -T lint -W warning "$page" 2>&1) && [ -z "$out" ] && pass "lint $(basename "$page")" || fail "lint: $out"
done
for program in "$MESHTEX_BIN"/meshtex-*; do
  name=$(basename "$program")
  [[ $name == meshtex-test-* || $name == meshtex-bench-* || $name == meshtex-fuzz-* || $name == *.so ]] && continue
  page="$MESHTEX_SOURCE/man/$name.1"
  [ -f "$page" ] || { fail "$name has no man page"; continue; }
  grep -q "$name" "$MESHTEX_SOURCE/README.md" || fail "$name is not in the README"
  text=$(mandoc -T ascii "$page" "$MESHTEX_SOURCE/man/meshtex.7" | col -b)
  for flag in $("$program" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
    grep -q -- "$flag" <<<"$text" || fail "$name: $flag is in --help but not in the man page"
  done
  pass "$name man page covers --help"
done
finish
