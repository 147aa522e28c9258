#!/usr/bin/env bash
# Builds the explorer as plain static files in web/dist/: the page, widget,
# embed and report (web/src), the WebAssembly module and its wrapper
# (scripts/build.sh wasm) in dist/wasm, uPlot from npm (web/package-lock.json,
# `npm ci`) in dist/vendor, the course-page example and the example HUBs
# (examples/scenarios) in dist/examples; the lesson is web/src/lesson.html. Put
# web/dist on any static host: no server code, no CDN, no special headers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
[ -f build/wasm/wasm/hublab-core.wasm ] && [ "${HUBLAB_REBUILD_WASM:-1}" = 0 ] || bash scripts/build.sh wasm >/dev/null
rm -rf web/dist
mkdir -p web/dist/vendor web/dist/wasm web/dist/examples/scenarios
cp -r web/src/. web/dist/
cp web/examples/*.html web/dist/examples/
cp examples/scenarios/*.json web/dist/examples/scenarios/   # the lesson's hidden-teacher part loads one
cp build/wasm/wasm/hublab.mjs build/wasm/wasm/hublab-core.mjs build/wasm/wasm/hublab-core.wasm web/dist/wasm/
cp web/node_modules/uplot/dist/uPlot.esm.js web/node_modules/uplot/dist/uPlot.iife.min.js web/node_modules/uplot/dist/uPlot.min.css web/dist/vendor/
cp docs/screenshots/explorer-desktop.png web/dist/poster.png
echo "web/dist: $(du -sh web/dist | cut -f1) of static files"
