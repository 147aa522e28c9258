#!/usr/bin/env bash
# The memory estimate against measured peak RSS (GNU time's %M): for each
# policy at its defaults, over a run long enough to reach its largest size,
# the estimate `hublab validate -p` prints, plus the program's own footprint
# (the peak RSS of `hublab validate fruit`), lies within [-10%, +50%] of the
# measured peak. Not run under the sanitizers (their shadow memory is not the
# program's). docs/RELIABILITY.md lists what the estimate counts.
# Usage: memory_estimate_test.sh PATH/TO/hublab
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
grid tree 5 4 5 3    # 1,024 x 35: a posterior per tree node is 9.6 KB

/usr/bin/time -o rss -f "%M" "$hublab" validate fruit >/dev/null
base=$(($(cat rss) * 1024))

# check LABEL "validate arguments" run command...: the estimate vs the run's peak RSS.
check() {
  local label=$1 args=$2
  shift 2
  # shellcheck disable=SC2086
  local estimate
  estimate=$("$hublab" validate $args | sed -n 's/.*(\([0-9]*\) bytes).*/\1/p')
  if ! /usr/bin/time -o rss -f "%M" "$@" >/dev/null 2>run.err; then
    fail "$label: the run failed"; cat run.err; return
  fi
  local peak=$(($(cat rss) * 1024))
  local verdict
  verdict=$(python3 -c "
e, p = $estimate + $base, $peak
print(f'estimate {e / 2**20:.1f} MiB, peak {p / 2**20:.1f} MiB, ratio {e / p:.2f}', 'ok' if 0.9 * p <= e <= 1.5 * p else 'FAILED')")
  echo "$label: $verdict"
  case $verdict in *ok) ok ;; *) fail "$label" ;; esac
}

check "random, 1M utility vectors" "wide.json -p random -n 1" "$hublab" run wide.json -p random -t 1 -n 1
check "myopic, 65k utility vectors" "mid.json -p myopic -n 3" "$hublab" run mid.json -p myopic -t 1 -n 3
check "ats, tree of 9.6 KB posteriors" "tree.json -p ats -n 20" "$hublab" run tree.json -p ats -t 1 -n 20
check "ats-posterior, a whole episode of the paper's instance" "paper-recommendation -p ats-posterior" \
  "$hublab" run paper-recommendation -p ats-posterior -t 1
check "experiment, two policies on two jobs" "mid.json -p myopic -p random -n 5 -j 2" \
  "$hublab" experiment mid.json -p myopic -p random -t 1 -t 2 --runs 2 -n 5 -j 2 -o exp --quiet
# a long episode: its codes and results line, and curves of at most 2000 points (once 884 MB at 2 M steps)
check "experiment, one 2 M-step episode" "fruit -p random -n 2000000" \
  "$hublab" experiment fruit -p random -t 1 --runs 1 -n 2000000 -o long --quiet
[ "$(stat -c %s long/summary.json)" -lt 1000000 ] && ok || fail "summary.json of 2 M steps is over 1 MB"

finish
