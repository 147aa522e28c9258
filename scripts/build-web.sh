#!/usr/bin/env bash
# Builds the explorer as plain static files in web/dist/: the page (web/src),
# the WebAssembly module and its wrapper (scripts/build.sh wasm), and uPlot
# from npm (web/package-lock.json, `npm ci`). Put web/dist on any static host:
# no server code, no CDN, no special headers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
[ -f build/wasm/wasm/hublab-core.wasm ] && [ "${HUBLAB_REBUILD_WASM:-1}" = 0 ] || bash scripts/build.sh wasm >/dev/null
(cd web && npm ci --no-audit --no-fund --silent)
rm -rf web/dist
mkdir -p web/dist/vendor
cp web/src/* web/dist/
cp build/wasm/wasm/hublab.mjs build/wasm/wasm/hublab-core.mjs build/wasm/wasm/hublab-core.wasm web/dist/
cp web/node_modules/uplot/dist/uPlot.esm.js web/node_modules/uplot/dist/uPlot.min.css web/dist/vendor/
echo "web/dist: $(du -sh web/dist | cut -f1) of static files"
