#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang + ASan + UBSan, build/fuzz)
# and runs each for SECONDS (default 60) from its seed corpus; new inputs are
# kept in build/fuzz/corpus/<target>, crashes in build/fuzz/. Exit status 1 on
# any finding. The test command runs `scripts/fuzz.sh 20` as a smoke run; for
# real fuzzing give it an hour or more: scripts/fuzz.sh 3600.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/setup.sh
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHUBLAB_FUZZ=ON \
  -DHUBLAB_BUILD_TESTS=OFF -DHUBLAB_BUILD_TOOLS=ON -DHUBLAB_INSTALL=OFF >/dev/null
cmake --build build/fuzz -j "${JOBS:-$(nproc)}" --target fuzz_scenario fuzz_policy_spec fuzz_session fuzz_results_file
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in fuzz_scenario fuzz_policy_spec fuzz_session fuzz_results_file; do
  corpus=build/fuzz/corpus/$target
  mkdir -p "$corpus"
  echo "== $target: $seconds s"
  if ! build/fuzz/tests/fuzz/$target -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=65536 \
       -artifact_prefix=build/fuzz/ -print_final_stats=1 "$corpus" "tests/fuzz/corpus/$target" 2>build/fuzz/$target.log; then
    status=1
    echo "$target: FOUND A PROBLEM (build/fuzz/$target.log):"
    tail -40 build/fuzz/$target.log
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" build/fuzz/$target.log | tr '\n' ' '
  echo
done
exit $status
