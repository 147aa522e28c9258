#!/usr/bin/env bash
# Builds the native CLI and the wasm module if needed, then times the same
# ATS decisions in both, side by side (scripts/bench-wasm.mjs), and prints the
# module's size. Arguments go to the node script (--steps N, --reps R).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh native >/dev/null
bash scripts/build.sh wasm >/dev/null
exec node scripts/bench-wasm.mjs "$@"
