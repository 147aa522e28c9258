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
# expect_error CODE PATTERN -- command...: exit code and a stderr line matching PATTERN.
expect_error() {
  local code=$1 pattern=$2
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then fail "$* exited $got, expected $code"; cat "$work/err"; return; fi
  if ! grep -q -- "$pattern" "$work/err"; then fail "$*: stderr lacks '$pattern':"; cat "$work/err"; return; fi
  ok
}
expect_same() { if cmp -s "$1" "$2"; then ok; else fail "$3: $1 and $2 differ"; fi; }
cd "$work" || exit 1
