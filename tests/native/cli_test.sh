#!/usr/bin/env bash
# Command-line tests of `hublab`: exit codes, error messages, no half-written
# output, reproducibility, job-count independence, resume and shard/merge.
# Usage: cli_test.sh PATH/TO/hublab
# shellcheck source=harness.sh
. "$(dirname "$0")/harness.sh"

# --- listing and showing
"$hublab" list | grep -q "paper-recommendation" && ok || fail "list shows the presets"
"$hublab" show fruit >fruit.json && "$hublab" validate fruit.json | grep -q "ok" && ok || fail "show output validates"
"$hublab" --version | grep -q "^hublab [0-9]*\.[0-9]*\.[0-9]*$" && ok || fail "--version prints the version"
# the option schemas, as the getters describe them
"$hublab" list | grep -q "T=50 (int in \[0, 100000000\]): exploration steps" && ok || fail "list shows naive's options with types and ranges"
"$hublab" list | grep -q "queries=500 (int" && ok || fail "list shows ats-posterior's own defaults"
# the bench command: one JSON line with the rate
"$hublab" bench fruit -p ats:queries=50 -t figure-1 --warmup 1 -n 3 | grep -q '"tree_queries":150' && ok || fail "bench counts the tree queries of the timed steps"
expect_error 2 "policy ats.depth" -- "$hublab" bench fruit -p ats:depth=0

# --- bad input: exit 2, the field named, nothing written
expect_error 2 "neither a preset" -- "$hublab" run no-such-scenario
sed 's/"beta": 0.2/"beta": -1/' fruit.json >bad_beta.json
expect_error 2 "teachers\[0\].beta: rationality must be >= 0" -- "$hublab" run bad_beta.json -o trace.csv
[ ! -e trace.csv ] && ok || fail "a rejected run wrote its output file"
expect_error 2 "bad_beta.json: teachers\[0\].beta" -- "$hublab" validate fruit.json bad_beta.json
sed 's/"utility": \[/"utility": [9, /; s/8.0,/ /' fruit.json >off_grid.json
expect_error 2 "utility" -- "$hublab" validate off_grid.json
printf '{"items": ["a",' >broken.json
expect_error 2 "not valid JSON" -- "$hublab" validate broken.json
expect_error 2 "policy naive.T" -- "$hublab" run fruit -p naive:T=-3
expect_error 2 "unknown policy" -- "$hublab" experiment fruit -p bogus -o exp_bad
# Hidden betas: each true beta must be a candidate, and nothing is written when it is not.
expect_error 2 "^hublab: error: --hide-betas: teachers\[0\].beta: the true beta must be one of beta_candidates" -- \
  "$hublab" experiment fruit --hide-betas 1 5 -o exp_hidden_bad
[ ! -e exp_hidden_bad ] && ok || fail "a refused --hide-betas wrote its folder"
# The unknown-teachers study: checked whole before anything is written.
expect_error 2 "^hublab: error: --shard: the unknown-teachers study runs whole" -- \
  "$hublab" experiment fruit --suite unknown-teachers --shard 1/2 -o study_bad
expect_error 2 "^hublab: error: --choose-questions: the unknown-teachers study runs" -- \
  "$hublab" experiment fruit --suite unknown-teachers --choose-questions -o study_bad
expect_error 2 "^hublab: error: policy: the known-profile variant: the run needs about" -- \
  "$hublab" experiment fruit --suite unknown-teachers -p myopic ats-posterior:max_nodes=100000000 --memory-limit 64 -o study_bad
expect_error 2 "^hublab: error: policy ats.repeats: needs rollout=posterior" -- "$hublab" run fruit -p ats:repeats=4
[ ! -e study_bad ] && ok || fail "a refused study wrote its folder"
"$hublab" experiment fruit --suite unknown-teachers -p myopic oracle -r 1 -n 20 -o study -q >/dev/null &&
  [ -s study/study.json ] && [ -s study/study.md ] && [ -s study/report.html ] && [ -s study/hidden-agent/summary.json ] &&
  grep -q '"candidates":\[0.2,5\]\|"candidates": \[' study/study.json && ok || fail "the study writes its four variants and study.json"
# --resume continues a study: every variant's episodes are kept.
"$hublab" experiment fruit --suite unknown-teachers -p myopic oracle -r 1 -n 20 -o study -q --resume >/dev/null && ok || fail "a finished study resumes"
"$hublab" experiment fruit --hide-betas 0.2 5 -p myopic -r 1 -n 20 -o exp_hidden -q >/dev/null &&
  grep -q '"true_beta_probability":\[\[' exp_hidden/episodes.jsonl && ok || fail "--hide-betas records the true betas' probabilities"
# --distinct-betas: no two teachers alike, said in the flag's terms, and written into the results' scenario.
expect_error 2 "^hublab: error: --distinct-betas: prior.betas: \"distinct\" needs a teacher with beta_candidates" -- \
  "$hublab" experiment fruit --distinct-betas -o exp_distinct_bad
cat >two_alike.json <<'JSON'
{"items": ["a", "b"], "arms": ["x", "y"], "teachers": [{"name": "p", "beta": 1.0}, {"name": "q", "beta": 1.0}],
 "grid": {"utility_levels": [0, 1], "arm_resolution": 1}, "truth": {"utility": [1, 0], "arms": [[1, 0], [0, 1]]}}
JSON
expect_error 2 "^hublab: error: --distinct-betas: prior.betas: \"distinct\" gives the true betas zero prior probability: teachers \"p\" and \"q\" share beta 1" -- \
  "$hublab" experiment two_alike.json --hide-betas 1 5 --distinct-betas -o exp_distinct_bad
[ ! -e exp_distinct_bad ] && ok || fail "a refused --distinct-betas wrote its folder"
"$hublab" experiment fruit --hide-betas 0.2 5 --distinct-betas -p myopic -r 1 -n 20 -o exp_distinct -q >/dev/null &&
  grep -q '"betas":"distinct"' exp_distinct/episodes.jsonl && grep -q 'fruit-hidden-betas-distinct' exp_distinct/episodes.jsonl &&
  ok || fail "--distinct-betas writes prior.betas into the results' scenario"
"$hublab" experiment fruit --suite unknown-teachers --hide-betas 0.2 5 --distinct-betas -p myopic -r 1 -n 20 -o study_distinct -q >/dev/null &&
  grep -q '"betas":"distinct"' study_distinct/hidden-profile/episodes.jsonl && grep -q '"betas":"distinct"' study_distinct/hidden-agent/episodes.jsonl &&
  ! grep -q '"betas"' study_distinct/known-profile/episodes.jsonl && ! grep -q '"betas"' study_distinct/known-agent/episodes.jsonl &&
  ok || fail "the study relates the hidden variants' betas only"
[ ! -e exp_bad ] && ok || fail "a rejected experiment created its folder"
expect_error 2 "run: 0 not in range\|--runs" -- "$hublab" experiment fruit -r 0 -o exp_bad
expect_error 2 "grid: the exact belief needs" -- "$hublab" validate --memory-limit 0.001 paper-recommendation
expect_error 2 "tasks" -- "$hublab" experiment paper-recommendation -t nope -o exp_bad
expect_error 2 "expected prior:N" -- "$hublab" experiment paper-recommendation -t prior:0 -o exp_bad
# a trace's belief summary on 1 or 4 threads (-j): the same numbers, byte for byte, on a grid whose best-arm
# sweep runs in several pieces (5 items x 5 levels = 3,125 utility vectors, pieces of 1,024)
cat >five_by_five.json <<'JSON'
{"items": ["a", "b", "c", "d", "e"], "arms": ["x", "y", "z"], "teachers": [{"beta": 1.0}, {"beta": 4.0, "cost": 0.3}],
 "grid": {"utility_levels": [0, 1, 2, 3, 4], "arm_resolution": 2},
 "truth": {"utility": [4, 0, 2, 1, 3], "arms": [[0.5, 0.5, 0, 0, 0], [0, 0, 0, 0.5, 0.5], [0, 0, 1, 0, 0]]}}
JSON
"$hublab" run five_by_five.json -p myopic -n 12 -f jsonl -j 1 -o threads_1.jsonl 2>/dev/null &&
  "$hublab" run five_by_five.json -p myopic -n 12 -f jsonl -j 4 -o threads_4.jsonl 2>/dev/null && ok || fail "run -j 1 and -j 4"
expect_same threads_1.jsonl threads_4.jsonl "the trace on 1 and 4 threads"
expect_error 2 "jobs" -- "$hublab" run fruit -j 0
# tasks drawn from the prior: named by index, fixed by the seed, each reproducible alone
"$hublab" experiment paper-recommendation -t prior:3 -p random -r 1 -n 5 -s 4 -j 1 -o prior_a -q >/dev/null &&
  "$hublab" experiment paper-recommendation -t prior:3 -p random -r 1 -n 5 -s 4 -j 1 -o prior_b -q >/dev/null &&
  [ "$(grep -c '"task"' prior_a/episodes.jsonl)" -eq 3 ] && ok || fail "experiment -t prior:3 runs three tasks"
expect_same prior_a/episodes.jsonl prior_b/episodes.jsonl "the seed fixes the tasks prior:N draws"
first=$(sed -n 2p prior_a/episodes.jsonl | sed 's/.*"task":"\([0-9]*\)".*/\1/')
"$hublab" run paper-recommendation -t prior:1 -s 4 -n 5 2>&1 >/dev/null | grep -q "^task $first, 5 steps" && ok || fail "run -t prior:1 draws the first task of prior:3 with the same seed ($first)"
"$hublab" run paper-recommendation -t "$first" -n 5 -o one.csv 2>/dev/null && [ -s one.csv ] && ok || fail "a drawn task's index runs it alone ($first)"
expect_error 2 "\-\-shard" -- "$hublab" experiment fruit --shard 3/2 -o exp_bad
expect_error 2 "error" -- "$hublab" frobnicate

# --- traces: one line per step, reproducible from the seed
"$hublab" run paper-recommendation -t 1217 -p random -n 50 -s 7 -o a.csv 2>/dev/null
"$hublab" run paper-recommendation -t 1217 -p random -n 50 -s 7 >b.csv 2>/dev/null
"$hublab" run paper-recommendation -t 1217 -p random -n 50 -s 8 >c.csv 2>/dev/null
[ "$(wc -l <a.csv)" -eq 51 ] && ok || fail "csv trace has a header and 50 steps"
expect_same a.csv b.csv "same seed, same trace"
cmp -s a.csv c.csv && fail "different seeds gave the same trace" || ok
"$hublab" run fruit -f jsonl -n 20 >t.jsonl 2>/dev/null
[ "$(grep -c '"belief_entropy"' t.jsonl)" -eq 20 ] && ok || fail "jsonl trace has 20 steps"

# --- the ATS family and myopic run from the command line, reproducibly, with a time budget too
"$hublab" run fruit -p ats-posterior:queries=50 -n 15 -s 3 >p1.csv 2>/dev/null && ok || fail "run ats-posterior"
"$hublab" run fruit -p ats-posterior:queries=50 -n 15 -s 3 >p2.csv 2>/dev/null
expect_same p1.csv p2.csv "same seed, same ats-posterior trace"
"$hublab" run fruit -p ats:queries=1000000,time=0.002 -n 3 >/dev/null 2>&1 && ok || fail "a time-budgeted ats step"
"$hublab" run fruit -p ats-general:queries=50 -n 5 >/dev/null 2>&1 && ok || fail "run ats-general"
"$hublab" run fruit -p myopic -n 5 >/dev/null 2>&1 && ok || fail "run myopic"
expect_error 2 "policy ats.rollout" -- "$hublab" run fruit -p ats:rollout=clairvoyant

# --- experiments: job count does not matter
exp=(experiment paper-recommendation -t 1217 1245 3514 -r 4 -n 300 -q -p random naive:T=30,teacher=2 oracle)
"$hublab" "${exp[@]}" -j 1 -o e1 >e1.txt || fail "experiment -j 1"
"$hublab" "${exp[@]}" -j 2 -o e2 >e2.txt || fail "experiment -j 2"
expect_same e1/summary.json e2/summary.json "summaries with 1 and 2 jobs"
[ "$(wc -l <e1/episodes.jsonl)" -eq 37 ] && ok || fail "36 episodes and a header"
grep -q "oracle" e1.txt && ok || fail "the table lists the oracle"
# report.html: the summary inside, intact (its "</" escaped as "<\/"), no script or style loaded from beside it
grep -q '<script id="hublab-summary" type="application/json">{' e1/report.html && ok || fail "report.html carries the summary"
! grep -q '<script src=\|<link rel="stylesheet"' e1/report.html && ok || fail "report.html is self-contained"
node -e '
const fs = require("fs");
const page = fs.readFileSync(process.argv[1], "utf8");
const inline = page.match(/<script id="hublab-summary" type="application\/json">([^]*?)<\/script>/)[1];
const a = JSON.stringify(JSON.parse(inline)), b = JSON.stringify(JSON.parse(fs.readFileSync(process.argv[2], "utf8")));
process.exit(a === b ? 0 : 1);' e1/report.html e1/summary.json && ok || fail "report.html's summary equals summary.json"

# --- an existing results file is neither overwritten nor mixed with another configuration
expect_error 2 "exists: pass --resume" -- "$hublab" "${exp[@]}" -o e1
expect_error 2 "different configuration" -- "$hublab" "${exp[@]}" -s 2 -o e1 --resume

# --- resume after an interruption: keep the header and 10 episodes, and half a line
mkdir -p e3
head -n 11 e1/episodes.jsonl >e3/episodes.jsonl
sed -n 12p e1/episodes.jsonl | head -c 100 >>e3/episodes.jsonl
"$hublab" "${exp[@]}" -o e3 --resume 2>e3.err >/dev/null || fail "resume"
grep -q "dropping the partial last line" e3.err && ok || fail "resume reports the partial line"
grep -q "36 episodes in the experiment, 10 already done" e3.err && ok || fail "resume counts the finished episodes"
expect_same e1/summary.json e3/summary.json "resumed and uninterrupted summaries"
[ "$(wc -l <e3/episodes.jsonl)" -eq 37 ] && ok || fail "resume neither loses nor repeats episodes"
"$hublab" "${exp[@]}" -o e3 --resume >/dev/null 2>&1 && ok || fail "resuming a finished experiment"
[ "$(wc -l <e3/episodes.jsonl)" -eq 37 ] && ok || fail "resuming a finished experiment adds nothing"

# --- shards and merge
for i in 1 2 3; do "$hublab" "${exp[@]}" --shard $i/3 -o shards >/dev/null || fail "shard $i/3"; done
[ ! -e shards/summary.json ] && ok || fail "a shard writes no summary"
expect_error 2 "episodes are missing" -- "$hublab" merge shards/episodes.shard-1-of-3.jsonl shards/episodes.shard-2-of-3.jsonl -o merged_bad
"$hublab" merge shards -o merged >/dev/null 2>&1 || fail "merge"
expect_same e1/summary.json merged/summary.json "merged shards and a single run"
"$hublab" merge shards e3/episodes.jsonl -o merged2 >/dev/null 2>&1 && ok || fail "merging overlapping results of one experiment"
expect_same e1/summary.json merged2/summary.json "merged overlapping results"
"$hublab" "${exp[@]}" -s 5 --shard 1/3 -o other >/dev/null
expect_error 2 "different experiment" -- "$hublab" merge shards other -o merged3

# --- hardening (issue 8): each class of bad input or fault, rejected cleanly
# numbers beyond double range name their field
sed 's/"beta": 0.2/"beta": 1e999/' fruit.json >huge_beta.json
expect_error 2 "huge_beta.json: teachers\[0\].beta: number out of range of a double (1e999)" -- "$hublab" validate huge_beta.json
sed 's/"discount": 0.99/"discount": -1e999/' fruit.json >huge_discount.json
expect_error 2 "discount: number out of range" -- "$hublab" run huge_discount.json
# a key twice is a mistake, not "the last one wins"
sed 's/"steps": 200/"steps": 200, "steps": 5/' fruit.json >twice.json
expect_error 2 "twice.json: steps: duplicate key" -- "$hublab" validate twice.json
# a directory is not a scenario file
mkdir -p a_folder.json
expect_error 2 "is a directory, not a regular file" -- "$hublab" validate a_folder.json
# scenario names never lead the default results folder out of results/
for name in '../../escaped' '/tmp/absolute-'"$$" '' '...'; do
  sed "s#\"name\": \"fruit\"#\"name\": \"$name\"#" fruit.json >named.json
  rm -rf results
  "$hublab" experiment named.json -p random -r 1 -n 5 -q >/dev/null 2>&1 || fail "experiment with the name '$name'"
  found=$(find results -name episodes.jsonl | head -1)
  case "$found" in results/?*/episodes.jsonl) ok ;; *) fail "the name '$name' put results at '$found'" ;; esac
done
[ ! -e ../escaped ] && [ ! -e "/tmp/absolute-$$" ] && ok || fail "a scenario name escaped results/"
# out-of-range flags are rejected with readable bounds, not changed
expect_error 2 "seed: must be an integer in \[0, 18446744073709551615\], not -1" -- "$hublab" run fruit -s -1 -n 1
expect_error 2 "not 18446744073709551616" -- "$hublab" run fruit -s 18446744073709551616 -n 1
"$hublab" run fruit -s 18446744073709551615 -n 2 >/dev/null && ok || fail "the largest seed is a seed"
expect_error 2 "memory-limit: must be a number in (0, 1048576\] MiB, not nan" -- "$hublab" validate fruit.json --memory-limit nan
expect_error 2 "not 1e30" -- "$hublab" experiment fruit --memory-limit 1e30 -o never
expect_error 2 "run: must be an integer in \[0, 1000000000\], not -1" -- "$hublab" run fruit --run -1
# a rejected value's message is short (CLI11's own checks printed bounds of 300 digits)
"$hublab" run fruit --memory-limit -5 -n 1 >/dev/null 2>err.txt
grep -q "memory-limit: must be a number in (0, 1048576\] MiB, not -5" err.txt && [ "$(wc -c <err.txt)" -lt 200 ] && ok || fail "a short, readable range error"
# --force over a finished run leaves no summary of other episodes beside the new results
"$hublab" experiment fruit -p random oracle -r 2 -n 30 -o forced -q >/dev/null || fail "a run to force over"
[ -e forced/summary.json ] && [ -e forced/report.html ] && ok || fail "a finished run has its summary and report"
slow=(experiment fruit -p random ats-posterior:queries=500 -r 30 -n 1000 -j 2)  # about 4 s of work here (0.6 s at 200 queries x 300 steps ran out before the Ctrl-C)
# interrupt ARGS...: runs hublab ARGS in the background (stderr to int.err), sends Ctrl-C after a second, checks exit 130.
interrupt() {
  "$hublab" "$@" >/dev/null 2>int.err &
  local pid=$!
  sleep 1
  kill -INT "$pid"
  wait "$pid"
  local code=$?
  [ "$code" -eq 130 ] && ok || fail "Ctrl-C exits 130 (got $code)"
}
interrupt "${slow[@]}" -o forced --force -q
[ ! -e forced/summary.json ] && [ ! -e forced/table.md ] && [ ! -e forced/report.html ] && ok || fail "--force left the old summary beside new results"
# Ctrl-C says how to continue, keeps every finished episode, and --resume completes the run
interrupt "${slow[@]}" -o interrupted
grep -q "interrupted: .* continue with the same command and --resume" int.err && ok || fail "Ctrl-C says how to resume"
tail -c 1 interrupted/episodes.jsonl | od -c | grep -q '\\n' && ok || fail "no partial line after Ctrl-C"
"$hublab" "${slow[@]}" -o interrupted --resume -q >/dev/null 2>&1 || fail "resume after Ctrl-C"
[ "$(wc -l <interrupted/episodes.jsonl)" -eq 61 ] && ok || fail "resume after Ctrl-C neither loses nor repeats episodes"
node -e '
const lines = require("fs").readFileSync(process.argv[1], "utf8").trim().split("\n").slice(1).map((l) => JSON.parse(l));
process.exit(new Set(lines.map((r) => `${r.policy} ${r.task} ${r.run}`)).size === lines.length ? 0 : 1);' interrupted/episodes.jsonl && ok || fail "no episode twice after resume"
# the rationality study (issue 10 section 1): a small run writes its table and summary; bad betas are refused, nothing written
"$hublab" rationality -r 4 -n 60 -o rationality -q >rationality.out && [ -s rationality/summary.json ] && grep -q "paper's estimator" rationality/table.md &&
  grep -q "The paper reports MSE 0.061" rationality.out && ok || fail "hublab rationality writes summary.json and table.md"
expect_error 2 "betas: the largest must be above 0" -- "$hublab" rationality --betas 0 0 -o no_rationality -q
[ ! -e no_rationality ] && ok || fail "a refused study writes nothing"
# the query bounds (issue 10 section 5): the paper's instance, and a bad confidence refused
"$hublab" bounds paper-recommendation --trials 2000 >bounds.out && grep -q "| Professor 3 | 50 | 1 | 0 | 3 | 3 | 3 |" bounds.out && ok || fail "hublab bounds prints the bounds beside the quantiles"
expect_error 2 "confidence" -- "$hublab" bounds fruit -k 1.5
# the cost sweep (issue 10 section 4): bad multipliers or costs are refused before anything runs
expect_error 2 "multipliers: must be a number in \[0, " -- "$hublab" cost-sweep fruit --multipliers 1 -1 -o no_sweep -q
expect_error 2 "multipliers: 1 and 1.0000001 would share the folder x1" -- "$hublab" cost-sweep fruit --multipliers 1 1.0000001 -o no_sweep -q
expect_error 2 "costs: 1 values for 2 teachers" -- "$hublab" cost-sweep fruit --costs 1 -o no_sweep -q
[ ! -e no_sweep ] && ok || fail "a refused sweep writes nothing"
# The notebook's rationality protocol beside ours, every run in runs.jsonl (issue 21).
"$hublab" rationality --notebook -r 30 -n 200 -q -o rat_notebook >/dev/null &&
  [ "$(wc -l <rat_notebook/runs.jsonl)" -eq 30 ] && grep -q '"utility":\[8.0,8.0,6.0\]' rat_notebook/runs.jsonl &&
  grep -q "u = 8, 8, 6 / sorted" rat_notebook/table.md && ok || fail "rationality --notebook: one world, sorted, 30 runs recorded"
expect_error 2 "world: each utility must be one of" -- "$hublab" rationality --world 8 7 6 -r 2 -q -o rat_bad
"$hublab" rationality --posterior-levels 0 2.5 5 7.5 10 -r 5 -n 100 -q -o rat_levels >/dev/null &&
  grep -q "posterior grid 0, 2.5, 5, 7.5, 10" rat_levels/table.md && grep -q '"posterior_levels": \[' rat_levels/summary.json && ok ||
  fail "rationality --posterior-levels: the posterior on the user's grid, said in the table"
expect_error 2 "posterior-levels: grid.utility_levels\[0\]\[1\]: utility levels must be strictly increasing" -- "$hublab" rationality --posterior-levels 5 1 -r 2 -q -o rat_bad
# A "paper" column only where the paper has the figures: the zero-cost folder, not x2 (issue 21).
"$hublab" cost-sweep paper-recommendation --multipliers 0 2 -p random -r 1 -q -o paper_sweep >/dev/null &&
  grep -q "| policy | discounted | paper |" paper_sweep/x0/table.md && ! grep -q "| paper |\|PROTOCOL.md" paper_sweep/x2/table.md && ok ||
  fail "the paper column is printed only beside the paper's own setting"
# The COVID trial's sensitivity analysis (issue 21): a folder per source and world, the claims per cell, resumable;
# unknown names and policies the claims cannot use are refused before anything is written.
"$hublab" covid-sensitivity --sources assumed symptom-onset --worlds trial b-best -r 2 -n 120 -q -o covid_sens >covid_sens.out &&
  [ -s covid_sens/symptom-onset/b-best/episodes.jsonl ] && [ -s covid_sens/report.html ] &&
  python3 -c 'import json,sys; d=json.load(open("covid_sens/sensitivity.json")); c=d["cells"]
assert d["kind"]=="covid-sensitivity" and [(x["source"],x["world"]) for x in c]==[("assumed","trial"),("assumed","b-best"),("symptom-onset","trial"),("symptom-onset","b-best")]
assert all(len(x["claims"])==6 for x in c) and d["sources"][1]["sensitivity"]==[0.57,0.78,0.62]
assert [t["of"] for t in d["tally"]]==[4]*6' &&
  grep -q "| assumed | trial | " covid_sens/sensitivity.md && grep -q "| all | holds in | " covid_sens.out && ok ||
  fail "covid-sensitivity writes a folder per cell and the claims"
cp covid_sens/sensitivity.json covid_sens_first.json
"$hublab" covid-sensitivity --sources assumed symptom-onset --worlds trial b-best -r 2 -n 120 -q -o covid_sens --resume >/dev/null &&
  cmp -s covid_sens/sensitivity.json covid_sens_first.json && ok || fail "covid-sensitivity --resume over a complete study changes nothing"
expect_error 2 "^hublab: error: --sources: unknown \"cdc\" (known: assumed, pooled-reviews" -- "$hublab" covid-sensitivity --sources cdc -o covid_bad -q
expect_error 2 "^hublab: error: --worlds: unknown" -- "$hublab" covid-sensitivity --worlds mars -o covid_bad -q
expect_error 2 "^hublab: error: --policies: the claims compare ats or ats-posterior with random-arms and a naive" -- \
  "$hublab" covid-sensitivity -p ats random-arms -o covid_bad -q
[ ! -e covid_bad ] && ok || fail "a refused covid-sensitivity writes nothing"
"$hublab" experiment paper-recommendation -p random -r 1 -n 500 -q -o paper_short >/dev/null &&
  ! grep -q "| paper |" paper_short/table.md && ok || fail "no paper column for 500-step episodes"
# a grid too large is rejected from its counts at once (it once built 6.9 M distributions first: 18 s, 2.2 GB)
sed 's/"items": \[/"items": ["c3", "c4", "c5", "c6", "c7", "c8", "c9", "c10", /; s/"arm_resolution": 4/"arm_resolution": 19/' fruit.json | tr -d '\n' >huge_grid.json
expect_error 2 "grid: the exact belief needs 1.49 GiB, more than the memory limit of 600 MiB" -- "$hublab" validate huge_grid.json --memory-limit 600
# a run whose policy cannot fit is refused before it starts, naming the policy (ats-posterior on a
# 92,378-distribution grid once ran 209 s to std::bad_alloc at 24 GB); nothing is written
python3 -c 'import json; json.dump({"name": "big", "items": ["i%d" % i for i in range(10)], "arms": ["a", "b"],
  "teachers": [{"name": "t", "beta": 1.0, "cost": 0.1}], "grid": {"utility_levels": [0, 1], "arm_resolution": 10}}, open("big_grid.json", "w"))'
expect_error 2 "policy: the run needs about .* GiB, of which ats-posterior:posterior_mb=100000 takes up to .* per episode; the memory limit is 4 GiB" -- \
  "$hublab" run big_grid.json -p ats-posterior:posterior_mb=100000 -t 1 -n 1 -o big_trace.csv
[ ! -e big_trace.csv ] && ok || fail "a refused run writes no trace"
# At its default budget for stored posteriors (64 MiB) the same run fits: it was refused at 6.3 GiB, and runs at 140 MB.
"$hublab" validate big_grid.json -p ats-posterior -n 3 | grep -q "memory: about 2[0-9][0-9] MiB" && ok || fail "ats-posterior's posteriors are held to their budget"
# The budget changes no decision: with no factor stored beyond the root's, the trace is the same, byte for byte.
"$hublab" run fruit -p ats-posterior -t 1 -n 150 -o budget_default.csv 2>/dev/null &&
  "$hublab" run fruit -p ats-posterior:posterior_mb=0 -t 1 -n 150 -o budget_zero.csv 2>/dev/null && cmp -s budget_default.csv budget_zero.csv && ok ||
  fail "ats-posterior:posterior_mb=0 plays the same episode"
# A trace's per-step work grows as arms^2 (the exact best-arm probabilities): 10,000 arms once took 7.5 s a step;
# refused before the first step, naming the arms, while an experiment (no trace) runs.
python3 -c 'import json; json.dump({"name": "many-arms", "items": ["a", "b", "c"], "arms": ["arm%d" % i for i in range(10000)],
  "teachers": [{"name": "t", "beta": 1.0, "cost": 0.1}], "grid": {"utility_levels": [0, 1], "arm_resolution": 1}}, open("many_arms.json", "w"))'
expect_error 2 "^hublab: error: arms: 10000 arms: each step of a trace would compute the exact best-arm probabilities, 1.4e+09 inner steps" -- \
  "$hublab" run many_arms.json -p random -t 1 -n 3 -o many_trace.csv
[ ! -e many_trace.csv ] && ok || fail "a refused trace writes nothing"
"$hublab" experiment many_arms.json -p random -t 1 -r 1 -n 20 -q -o many_exp >/dev/null && ok || fail "an experiment with 10,000 arms runs"
# The bound counts the tie groups the grid has, not the worst case: 7 items at levels 0-4 and 8 arms at resolution 4
# (|U| D K^2 = 1.05e9, every value distinct) has far fewer tie groups than distributions and traces at ~0.2 s a step
# (a header and a row per step).
python3 -c 'import json; json.dump({"name": "tied-7x5x8", "items": ["i%d" % i for i in range(7)], "arms": ["a%d" % k for k in range(8)],
  "teachers": [{"name": "t", "beta": 1.0, "cost": 0.1}], "grid": {"utility_levels": [0, 1, 2, 3, 4], "arm_resolution": 4}}, open("tied_grid.json", "w"))'
"$hublab" run tied_grid.json -p random -t 1 -n 2 -o tied_trace.csv 2>/dev/null && [ "$(wc -l < tied_trace.csv)" -eq 3 ] && ok ||
  fail "a trace of a large grid of tied values is not refused for the worst case"
expect_error 2 "policy: the run needs about .* (8 episodes at once)" -- \
  "$hublab" experiment big_grid.json -p myopic -t 1 -t 2 -t 3 -t 4 -t 5 -t 6 -t 7 -t 8 -n 1 -j 8 --memory-limit 100 -o big_exp
[ ! -e big_exp ] && ok || fail "a refused experiment creates no folder"
"$hublab" validate big_grid.json -p "ats-posterior:max_nodes=100" -n 10 | grep -q "memory: about .* MiB ([0-9]* bytes) for 10 steps" && ok ||
  fail "validate -p prints a run's memory"
# ... and each policy's time per step by the cost model (policy/step_work.h): a budget that stops the search is
# its time (one too long for the search is not), an option beyond the model says so, and a larger grid costs more.
"$hublab" validate paper-recommendation -p myopic -p "ats:time=1e-5" -p "ats:time=10" -p ats-posterior:repeats=4 > times.txt &&
  grep -q "time per step (cost model, .*; a trace adds up to [0-9.]* [nu]s):" times.txt &&
  grep -q "^    myopic: about [0-9.]* us$" times.txt && grep -q "^    ats:time=1e-5: about 10 us (its time budget stops it)$" times.txt &&
  grep -q "^    ats:time=10: about [0-9.]* us$" times.txt &&
  grep -q "^    ats-posterior:repeats=4: no estimate (repeats is beyond the cost model)$" times.txt && ok || fail "validate -p prints each policy's time per step"
seconds_of() {  # the time validate prints for policy $2 on scenario $1, in seconds
  "$hublab" validate "$1" -p "$2" | awk -v p="    $2:" 'index($0, p) == 1 {
    u = $NF; v = $(NF - 1); f = (u == "ns") ? 1e-9 : (u == "us") ? 1e-6 : (u == "ms") ? 1e-3 : (u == "s") ? 1 : (u == "min") ? 60 : 3600
    printf "%.12g\n", v * f }'
}
small=$(seconds_of paper-recommendation ats-posterior); big=$(seconds_of big_grid.json ats-posterior)
[ -n "$small" ] && [ -n "$big" ] && python3 -c "import sys; sys.exit(0 if $big > 10 * $small else 1)" && ok ||
  fail "ats-posterior's step on a 1,024 x 92,378 grid is estimated above ten of the paper's ($small s, $big s)"
# a full disk (a copy of Linux's /dev/full made here) fails the command, with the reason
if mknod full c 1 7 2>/dev/null; then
  expect_error 1 "writing standard output failed: No space left on device" -- sh -c "'$hublab' run fruit -n 10 >full"
  expect_error 1 "writing standard output failed" -- sh -c "'$hublab' show fruit >full"
  expect_error 1 'writing "full" failed' -- "$hublab" run fruit -n 10 -o full
else
  echo "SKIPPED: a full device (mknod needs root)"
fi
# myopic's long episodes (the NaN that once ended them at about 4,900 steps)
"$hublab" run fruit -p myopic -t 1 -n 20000 >/dev/null && ok || fail "myopic runs 20000 steps on fruit state 1"

finish
