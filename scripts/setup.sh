#!/usr/bin/env bash
# Installs what hublab needs on Debian 12, if it is missing: the compilers and
# build tools (clang for the fuzz targets), Eigen, Catch2, nlohmann/json, CLI11, Google Benchmark,
# Emscripten and Chromium (for the browser tests), all from Debian's packages,
# then the JS packages from npm. Safe to run again: it installs only
# what is not there.
set -euo pipefail

packages=(cmake ninja-build g++ clang libclang-rt-14-dev libeigen3-dev catch2 nlohmann-json3-dev libcli11-dev libbenchmark-dev emscripten chromium time python3)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

bash "$(dirname "$0")/install-packages.sh" "${packages[@]}"

# The JS dependencies (uPlot for the explorer and the reports that `hublab
# experiment` writes, playwright-core for the browser tests), exactly as
# web/package-lock.json pins them; again only when the lockfile changed.
cd "$(dirname "$0")/../web"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund --silent
fi
