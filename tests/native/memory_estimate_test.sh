#!/usr/bin/env bash
# The memory estimate against measured peak RSS (GNU time's %M): for each
# policy at its defaults, over a run long enough to reach its largest size,
# the estimate `hublab validate -p` prints, plus the program's own footprint
# (the peak RSS of `hublab validate fruit`), is at least 90% of the measured
# peak and at most 1.5 times it, or 2.5 times where a search tree dominates:
# how many tree nodes hold particles or have children depends on the paths
# the search takes, so the tree is bounded by its worst case. A reused tree
# (ats-posterior's default) is bounded by its budget, which it reaches only
# where one branch keeps most of the tree step after step (fruit): there the
# estimate is only required not to be low. Not run under the sanitizers
# (their shadow memory is not the program's).
# docs/RELIABILITY.md lists what the estimate counts.
# Usage: memory_estimate_test.sh PATH/TO/hublab
scenarios=$(cd "$(dirname "$0")/../../examples/scenarios" && pwd)
# shellcheck source=harness.sh
. "$(dirname "$0")/harness.sh"
if ! [ -x /usr/bin/time ]; then echo "GNU time (/usr/bin/time) is needed"; exit 1; fi

# Grids where the belief (wide), a policy's tables (mid) or a tree (tree) dominate.
grid() {  # name items levels arms resolution
  python3 - "$@" <<'PY'
import json, sys
name, n, levels, arms, r = sys.argv[1], *map(int, sys.argv[2:])
json.dump({"name": name, "items": [f"i{i}" for i in range(n)], "arms": [f"a{k}" for k in range(arms)],
           "teachers": [{"name": "noisy", "beta": 0.5, "cost": 0.1}, {"name": "expert", "beta": 5.0, "cost": 0.5}],
           "discount": 0.99, "steps": 100, "grid": {"utility_levels": list(range(levels)), "arm_resolution": r}},
          open(name + ".json", "w"))
PY
}
grid wide 10 4 2 2   # 1,048,576 utility vectors
grid mid 8 4 3 2     # 65,536 utility vectors, 36 distributions
grid tree 5 4 5 3    # 1,024 x 35: a utility factor is 8 KB

/usr/bin/time -o rss -f "%M" "$hublab" validate fruit >/dev/null
base=$(($(cat rss) * 1024))

# check LABEL MOST "validate arguments" run command...: the estimate vs the run's peak RSS,
# at most MOST times the peak; for `hublab run`, validate's estimate of a traced episode.
check() {
  local label=$1 most=$2 args=$3
  shift 3
  local estimate
  # shellcheck disable=SC2086  # $args is a list of words
  local line=memory
  [ "$2" = run ] && line=traced
  estimate=$("$hublab" validate $args | sed -n "s/^  $line: .*(\([0-9]*\) bytes).*/\1/p")
  if ! /usr/bin/time -o rss -f "%M" "$@" >/dev/null 2>run.err; then
    fail "$label: the run failed"; cat run.err; return
  fi
  local peak=$(($(cat rss) * 1024))
  local verdict
  verdict=$(python3 -c "
e, p = $estimate + $base, $peak
print(f'estimate {e / 2**20:.1f} MiB, peak {p / 2**20:.1f} MiB, ratio {e / p:.2f} (at most $most)', 'ok' if 0.9 * p <= e and ('$most' == 'any' or e <= float('$most') * p) else 'FAILED')")
  echo "$label: $verdict"
  case $verdict in *ok) ok ;; *) fail "$label" ;; esac
}

check "random, 1M utility vectors" 1.5 "wide.json -p random -n 1" "$hublab" run wide.json -p random -t 1 -n 1
check "myopic, 65k utility vectors" 1.5 "mid.json -p myopic -n 3" "$hublab" run mid.json -p myopic -t 1 -n 3
check "ats, a tree on 1,024 x 35" 2.5 "tree.json -p ats -n 20" "$hublab" run tree.json -p ats -t 1 -n 20
check "ats-posterior (tree reuse), a whole episode of the paper's instance" any "paper-recommendation -p ats-posterior" \
  "$hublab" run paper-recommendation -p ats-posterior -t 1
check "ats-posterior (tree reuse), 1000 steps of fruit: one branch keeps most of the tree" any "fruit -p ats-posterior -n 1000" \
  "$hublab" run fruit -p ats-posterior -t 1 -n 1000
# Hidden betas, 256 x 27 utility hypotheses: a parent's utility factor is 55 KB, and the estimate once counted one
# per possible parent (1.58 GiB, refused by the browser's 1 GiB, for a 22 MB peak); the tree's stored posteriors
# are now held to their budget (posterior_mb, 64 MiB), so the estimate is bounded by the budgets, not low.
check "ats-posterior, hidden betas: its stored posteriors held to their budget" any "$scenarios/cheap-expert-4.json -p ats-posterior -n 150" \
  "$hublab" run "$scenarios/cheap-expert-4.json" -p ats-posterior -t 1 -n 150
check "ats-posterior:reuse=0, a whole episode of the paper's instance" 2.5 "paper-recommendation -p ats-posterior:reuse=0" \
  "$hublab" run paper-recommendation -p ats-posterior:reuse=0 -t 1
check "experiment, two policies on two jobs" 1.5 "mid.json -p myopic -p random -n 5 -j 2" \
  "$hublab" experiment mid.json -p myopic -p random -t 1 -t 2 --runs 2 -n 5 -j 2 -o exp --quiet
# a long episode: its codes and results line, and curves of at most 2000 points (once 884 MB at 2 M steps)
check "experiment, one 2 M-step episode" 1.5 "fruit -p random -n 2000000" \
  "$hublab" experiment fruit -p random -t 1 --runs 1 -n 2000000 -o long --quiet
[ "$(stat -c %s long/summary.json)" -lt 1000000 ] && ok || fail "summary.json of 2 M steps is over 1 MB"

finish
