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

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The JS dependencies (uPlot for the explorer and the reports that `hublab
# experiment` writes, playwright-core for the browser tests), exactly as
# web/package-lock.json pins them; again only when the lockfile changed.
cd "$(dirname "$0")/../web"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund --silent
fi
