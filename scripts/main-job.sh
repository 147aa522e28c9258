#!/usr/bin/env bash
# The README's main-job command: set everything up, build, and run the
# paper-recommendation experiment (the paper's 20 tasks, every algorithm of the
# main suite) at 2 runs per task,
# printing its table beside the paper's numbers. Extra arguments go to
# `hublab experiment` (for example --runs 25 --jobs 2).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh native
exec build/native/native/hublab experiment paper-recommendation --runs 2 --out results/main-job --force "$@"
