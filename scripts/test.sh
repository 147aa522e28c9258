#!/usr/bin/env bash
# The README's test command: set everything up, then build and run every suite
#   1. native Release: the core suite and the command-line tests (ctest);
#   2. AddressSanitizer + UBSan: the same suites, which must run clean;
#   3. WebAssembly: core/ and its suite compiled by Emscripten, run under node;
#      then the module's own tests under node (tests/wasm: bindings, bad input,
#      leaks, and native == wasm traces against the native CLI of step 1);
#   4. the explorer page (web/) built into web/dist and used in Debian's
#      Chromium through playwright-core (tests/web), screenshots in build/web-screens;
#   5. the libFuzzer targets (tests/fuzz), 20 s each from their seed corpus;
#   6. examples/define-a-hub against the installed package and via add_subdirectory,
#      and examples/tiger (a new planner model) against the installed package;
#   7. sharding on real schedulers: a one-node Slurm cluster (an sbatch --array sweep
#      with a requeued task) and GNU parallel, each merged result byte-identical to
#      one process's (scripts/slurm-test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

for flavour in native asan wasm; do
  echo "== $flavour: build"
  bash scripts/build.sh "$flavour"
  echo "== $flavour: test"
  ctest --test-dir "build/$flavour" --output-on-failure -j "$(nproc)"
done
echo "== wasm module: node tests"
HUBLAB_CLI=build/native/native/hublab HUBLAB_WASM_DIR=build/wasm/wasm node --test tests/wasm/
echo "== the explorer in Chromium (playwright-core): tests/web"
HUBLAB_REBUILD_WASM=0 bash scripts/build-web.sh
HUBLAB_CLI=build/native/native/hublab node --test tests/web/
echo "== fuzzing smoke run: each libFuzzer target for 20 s from its seed corpus (scripts/fuzz.sh)"
bash scripts/fuzz.sh 20
echo "== hublab as a library: examples/define-a-hub against the installed package and via add_subdirectory"
rm -rf build/install build/example-installed build/example-subdir
cmake --install build/native --prefix build/install >/dev/null
cmake -S examples/define-a-hub -B build/example-installed -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=$PWD/build/install" >/dev/null
cmake --build build/example-installed
build/example-installed/define_a_hub >build/example-installed/output.txt
cmake -S examples/define-a-hub -B build/example-subdir -G Ninja -DCMAKE_BUILD_TYPE=Release "-DHUBLAB_SOURCE_DIR=$PWD" >/dev/null
cmake --build build/example-subdir -j "$(nproc)"
build/example-subdir/define_a_hub >build/example-subdir/output.txt
tail -3 build/example-installed/output.txt
grep -q '^best arm: ' build/example-installed/output.txt
cmp build/example-installed/output.txt build/example-subdir/output.txt
# examples/tiger: a new model for the planner in one file, against the installed package (exits 0 when it listens first)
rm -rf build/example-tiger
cmake -S examples/tiger -B build/example-tiger -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=$PWD/build/install" >/dev/null
cmake --build build/example-tiger
build/example-tiger/tiger
echo "== sharding on a one-node Slurm cluster and with GNU parallel (scripts/slurm-test.sh)"
bash scripts/slurm-test.sh build/native/native/hublab
echo "== all suites passed (native, asan+ubsan, wasm, wasm module, explorer, fuzz smoke, library example, Slurm and GNU parallel sharding)"
