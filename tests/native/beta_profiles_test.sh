#!/usr/bin/env bash
# scripts/beta-profiles.py: every profile of true betas, known against hidden, paired by task.
# Usage: beta_profiles_test.sh PATH/TO/hublab
set -uo pipefail
hublab=$(realpath "$1")
script="$(cd "$(dirname "$0")/../.." && pwd)/scripts/beta-profiles.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0 failed=0
ok() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*"; }

# fruit has two teachers: candidates {0.5, 5} give 4 profiles, 2 tasks each. random-arms never asks, so with the
# betas known or hidden it plays the same episode (same tasks, same seeds): every paired difference is exactly 0.
python3 "$script" fruit --candidates 0.5 5 --tasks 2 --steps 20 --policy random-arms --jobs 1 --informative 1 \
  --hublab "$hublab" --out bp >table.txt 2>progress.txt && ok || fail "the script runs"
grep -q "^| every profile (the agent's prior) | 8 | .* (1.000), +0.0 +- 0.0 |$" table.txt && ok || fail "8 tasks, paired differences 0: $(cat table.txt)"
grep -q "^| 0 informative teachers | 2 |" table.txt && grep -q "^| 1 informative teacher | 4 |" table.txt &&
  grep -q "^| 2 informative teachers | 2 |" table.txt && ok || fail "tasks grouped by informative teachers"
[ "$(grep -c 'done: betas' progress.txt)" -eq 4 ] && ok || fail "progress names each of the 4 profiles"
python3 -c 'import json,sys; r=json.load(open("bp/tasks.json")); sys.exit(0 if len(r)==8 and all(x["hidden"]["random-arms"]==x["known"] for x in r) else 1)' &&
  ok || fail "tasks.json holds the 8 paired tasks"
# Interrupted: a profile whose summary is missing is run again, the others kept; the table is the same.
rm bp/profile-02-hidden/summary.json
python3 "$script" fruit --candidates 0.5 5 --tasks 2 --steps 20 --policy random-arms --jobs 1 --informative 1 \
  --hublab "$hublab" --out bp >again.txt 2>/dev/null && cmp -s table.txt again.txt && [ -f bp/profile-02-hidden/summary.json ] && ok ||
  fail "a resumed run gives the same table"
# --distinct: only the 2 profiles of distinct betas (indices 1 and 2), their known folders reused, the hidden
# prior written as prior.betas "distinct" into folders of their own.
python3 "$script" fruit --candidates 0.5 5 --tasks 2 --steps 20 --policy random-arms --jobs 1 --informative 1 --distinct \
  --hublab "$hublab" --out bp >distinct.txt 2>progress.txt && ok || fail "the script runs with --distinct"
grep -q "^| every profile (the agent's prior) | 4 | .* (1.000), +0.0 +- 0.0 |$" distinct.txt && grep -q "^| 1 informative teacher | 4 |" distinct.txt &&
  ! grep -q "informative teachers |" distinct.txt && ok || fail "4 tasks of one informative teacher: $(cat distinct.txt)"
# The independent runs of those profiles exist (above): paired against them (random-arms never asks: 0).
grep -q "^| every profile (the agent's prior) | 4 | \([0-9.-]*\), \1, +0.0 +- 0.0 |$" distinct.txt && ok ||
  fail "distinct paired against the independent prior's runs: $(cat distinct.txt)"
[ "$(grep -c 'done: betas' progress.txt)" -eq 2 ] && [ -d bp/profile-01-hidden-distinct ] && [ -d bp/profile-02-hidden-distinct ] &&
  [ ! -e bp/profile-00-hidden-distinct ] && [ ! -e bp/profile-03-hidden-distinct ] && ok || fail "only the distinct profiles run"
grep -q '"betas":"distinct"' bp/profile-01-hidden-distinct/episodes.jsonl && ! grep -q '"betas"' bp/profile-01-known/episodes.jsonl &&
  ok || fail "the hidden runs' prior is distinct, the known runs' is not"
python3 "$script" fruit --candidates 5 --distinct --hublab "$hublab" --out bp3 2>err.txt; [ $? -eq 2 ] && grep -q -- "--distinct: 2 teachers cannot" err.txt && ok ||
  fail "--distinct with too few candidates is refused"
# A policy that asks sees the betas: ats-posterior's hidden and known episodes differ somewhere.
python3 "$script" fruit --candidates 0.5 5 --tasks 2 --steps 20 --policy myopic --jobs 1 --hublab "$hublab" --out bp2 >t2.txt 2>/dev/null &&
  python3 -c 'import json,sys; r=json.load(open("bp2/tasks.json")); sys.exit(0 if any(x["hidden"]["myopic"]!=x["known"] for x in r) else 1)' && ok ||
  fail "hidden betas change an asking policy's episodes"
# Bad input: exit 2 naming the option.
python3 "$script" fruit --candidates 1 1 --hublab "$hublab" --out bp3 2>err.txt; [ $? -eq 2 ] && grep -q -- "--candidates: distinct" err.txt && ok ||
  fail "repeated candidates are refused"
python3 "$script" fruit --candidates 1 5 --tasks 1 --hublab "$hublab" --out bp3 2>err.txt; [ $? -eq 2 ] && grep -q -- "--tasks: at least 2" err.txt && ok ||
  fail "one task per profile is refused"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
