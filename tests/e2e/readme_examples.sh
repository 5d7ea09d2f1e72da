# The README's example pipeline runs as written, in a copy of samples/.
source "$(dirname "$0")/lib/common.bash"
cp "$SAMPLES"/* .
awk '/^```sh$/{on=1; next} /^```$/{on=0} on' "$MESHTEX_SOURCE/README.md" > examples.sh
[ -s examples.sh ] || fail "no sh block in the README"
while IFS= read -r line; do
  bash -e -o pipefail -c "$line" >/dev/null 2>err.txt && pass "$line" || fail "$line: $(cat err.txt)"
done < examples.sh
finish
