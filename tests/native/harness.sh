# Sourced by the command-line test scripts: `hublab` from the first argument,
# a scratch folder removed on exit (the current directory), pass/fail counts
# and their report (`finish`, the script's exit status).
set -u
hublab=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*"; }
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
cd "$work" || exit 1
