#!/usr/bin/env bash
# Regenerates the numbers of docs/REPRODUCTION.md: the paper's main experiment
# (every algorithm, 20 tasks x 25 runs x 1000 steps), the baselines with the
# original code's naive estimator, and the specific-vs-general and rollout
# comparisons (SIDE_RUNS runs per task, default 5; 25 matches the paper).
# Results go to results/<suite>/ (episodes.jsonl, summary.json, table.md);
# an interrupted run continues where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh native
hublab=build/native/native/hublab
side_runs=${SIDE_RUNS:-5}
run() {  # suite runs
  local out=results/$1
  if [ -f "$out/episodes.jsonl" ]; then resume=--resume; else resume=; fi
  "$hublab" experiment paper-recommendation --suite "$1" --runs "$2" --out "$out" $resume
}
run main 25
run baselines 25
run selection "$side_runs"
run rollouts "$side_runs"
echo "tables: results/{main,baselines,selection,rollouts}/table.md"
