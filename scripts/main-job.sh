#!/usr/bin/env bash
# The README's main-job command: set everything up, build, and run the
# paper-recommendation experiment (the paper's 20 tasks) with the baselines,
# printing its table beside the paper's numbers. Extra arguments go to
# `hublab experiment` (for example --runs 25 --jobs 2).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh native
exec build/native/native/hublab experiment paper-recommendation --runs 5 --out results/paper-recommendation --force "$@"
