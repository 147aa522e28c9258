#!/usr/bin/env bash
# The README's test command: set everything up, then build and run every suite
#   1. native Release: the core suite and the command-line tests (ctest);
#   2. AddressSanitizer + UBSan: the same suites, which must run clean;
#   3. WebAssembly: core/ and its suite compiled by Emscripten, run under node;
#      then the module's own tests under node (tests/wasm: bindings, bad input,
#      leaks, and native == wasm traces against the native CLI of step 1).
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
echo "== all suites passed (native, asan+ubsan, wasm, wasm module)"
