# Shared helpers for the end-to-end tests. Each test script sources this,
# runs the real programs from $MESHTEX_BIN in a scratch directory, and exits
# non-zero on the first failed expectation.
set -uo pipefail

: "${MESHTEX_BIN:?MESHTEX_BIN must name the program directory}"
: "${MESHTEX_SOURCE:?MESHTEX_SOURCE must name the source directory}"
export PATH="$MESHTEX_BIN:$PATH"
SAMPLES="$MESHTEX_SOURCE/samples"
SCRATCH=$(mktemp -d)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH" || exit 1

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# expect_status N DESCRIPTION -- COMMAND...: runs COMMAND (stdout to out.txt,
# stderr to err.txt, 20 s limit) and checks its exit status.
expect_status() {
  local want=$1 what=$2; shift 3
  timeout 20 "$@" >out.txt 2>err.txt
  local got=$?
  if [ "$got" -eq "$want" ]; then pass "$what (exit $got)"; else fail "$what: exit $got, want $want; stderr: $(head -c 400 err.txt)"; fi
}

# expect_one_error_line PROGRAM: err.txt holds exactly one line, in the
# contract's format "PROGRAM: error: ...".
expect_one_error_line() {
  local lines; lines=$(wc -l <err.txt)
  if [ "$lines" -eq 1 ] && grep -q "^$1: error: " err.txt; then pass "one error line: $(cat err.txt)"
  else fail "want one '$1: error:' line, got $lines: $(head -c 400 err.txt)"; fi
}

json_get() {  # json_get FILE PYTHON-EXPRESSION-ON-d
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}

# mesh_formats [CAPABILITY]: the names of the mesh formats meshtex-convert
# --list-formats prints (those that can hold CAPABILITY), space-separated.
# Use as `formats=$(mesh_formats) || exit 1`: an empty list is a failure, so
# a loop over it cannot pass by doing nothing.
mesh_formats() {
  local names
  names=$(meshtex-convert --list-formats | awk -v cap="${1:-}" 'cap == "" || index("," $4 ",", "," cap ",") {print $1}')
  [ -n "$names" ] || { echo "FAIL: meshtex-convert --list-formats lists no format ${1:+holding $1}" >&2; return 1; }
  echo $names
}

# validate_gltf DESCRIPTION [--forbid CODE]... FILE...: the Khronos
# glTF-Validator (npm gltf-validator in .oracle/, from scripts/install-deps)
# must find no error and no warning in each file, nor any message with a
# forbidden code. Skipped with a message when node or the package is absent.
VALIDATOR_DIR="$MESHTEX_SOURCE/.oracle"
have_gltf_validator() {
  command -v node >/dev/null && [ -f "$VALIDATOR_DIR/node_modules/gltf-validator/package.json" ]
}
validate_gltf() {
  local what=$1; shift
  if ! have_gltf_validator; then
    echo "skipped: $what: no node or no gltf-validator in $VALIDATOR_DIR (run scripts/install-deps)"
    return 0
  fi
  if node "$MESHTEX_SOURCE/scripts/gltf-validate.js" "$VALIDATOR_DIR" "$@" >validator.txt 2>&1; then
    pass "$what: glTF-Validator clean"
  else
    fail "$what: glTF-Validator: $(grep -v ' info \| hint ' validator.txt | head -c 800)"
  fi
}

finish() {
  if [ "$failures" -ne 0 ]; then echo "$failures expectation(s) failed" >&2; exit 1; fi
  echo "all expectations met"
}
