#!/usr/bin/env bash
# Configures and builds one flavour of hublab into build/<flavour>:
#   native  Release build of the library, the CLI, the benchmarks and the tests
#   asan    the same with AddressSanitizer + UndefinedBehaviorSanitizer
#   wasm    core/ and its tests compiled by Emscripten (run under node)
#   wasm-nosimd  the module alone, without wasm SIMD (the explorer's fallback)
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-native}
jobs=${JOBS:-$(nproc)}
# Debian's emcc needs Debian's node modules (acorn) at -O1 and above.
export NODE_PATH=/usr/share/nodejs

case "$flavour" in
  native)
    cmake -S . -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null ;;
  asan)
    cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHUBLAB_SANITIZE=ON >/dev/null ;;
  wasm)
    emcmake cmake -S . -B build/wasm -G Ninja -DCMAKE_BUILD_TYPE=Release \
      "-DCMAKE_CROSSCOMPILING_EMULATOR=$(command -v node);--no-experimental-fetch" >/dev/null ;;
  wasm-nosimd)
    emcmake cmake -S . -B build/wasm-nosimd -G Ninja -DCMAKE_BUILD_TYPE=Release -DHUBLAB_WASM_SIMD=OFF -DHUBLAB_BUILD_TESTS=OFF \
      "-DCMAKE_CROSSCOMPILING_EMULATOR=$(command -v node);--no-experimental-fetch" >/dev/null
    cmake --build build/wasm-nosimd -j "$jobs" --target hublab_wasm
    exit 0 ;;
  *)
    echo "usage: scripts/build.sh native|asan|wasm|wasm-nosimd" >&2; exit 2 ;;
esac
cmake --build "build/$flavour" -j "$jobs"
