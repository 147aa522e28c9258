#!/usr/bin/env bash
# Builds the explorer as plain static files in web/dist/: the page, widget,
# embed and report (web/src), the WebAssembly module and its wrapper
# (scripts/build.sh wasm) in dist/wasm and the one without wasm SIMD
# (scripts/build.sh wasm-nosimd) in dist/wasm/nosimd, uPlot from npm (web/package-lock.json,
# `npm ci`) in dist/vendor, the course-page example and the example HUBs
# (examples/scenarios) in dist/examples; the lesson is web/src/lesson.html. Put
# web/dist on any static host: no server code, no CDN, no special headers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
[ -f build/wasm/wasm/hublab-core.wasm ] && [ "${HUBLAB_REBUILD_WASM:-1}" = 0 ] || bash scripts/build.sh wasm >/dev/null
# The same module without wasm SIMD, for browsers that lack it (lib/client.js detects it).
# Always built (a no-op when up to date): an older one left in build/ would ship beside a newer main module.
bash scripts/build.sh wasm-nosimd >/dev/null
rm -rf web/dist
mkdir -p web/dist/vendor web/dist/wasm/nosimd web/dist/examples/scenarios
cp -r web/src/. web/dist/
cp web/examples/*.html web/dist/examples/
cp examples/scenarios/*.json web/dist/examples/scenarios/   # the lesson's hidden-teacher part loads one
cp build/wasm/wasm/hublab.mjs build/wasm/wasm/hublab-core.mjs build/wasm/wasm/hublab-core.wasm web/dist/wasm/
cp build/wasm-nosimd/wasm/hublab.mjs build/wasm-nosimd/wasm/hublab-core.mjs build/wasm-nosimd/wasm/hublab-core.wasm web/dist/wasm/nosimd/
cp web/node_modules/uplot/dist/uPlot.iife.min.js web/node_modules/uplot/dist/uPlot.min.css web/dist/vendor/
# uPlot as an ES module, from its minified build (22 KB gzipped; its unminified
# ES module is 42 KB): the same code with its one global made the export.
{ cat web/node_modules/uplot/dist/uPlot.iife.min.js; printf '\nexport default uPlot;\n'; } > web/dist/vendor/uPlot.min.mjs
cp docs/screenshots/explorer-desktop.png web/dist/poster.png
# Every file again under v<version>/: "Copy embed code" pins that folder, and a
# host that keeps each release's folder keeps old embeds working.
version=$(sed -n 's/^project(hublab VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
mkdir "web/dist/v$version"
find web/dist -mindepth 1 -maxdepth 1 ! -name "v$version" -exec cp -r {} "web/dist/v$version/" \;
echo "web/dist: $(du -sh web/dist | cut -f1) of static files"
