#!/usr/bin/env bash
# Builds the explorer if needed and serves web/dist on 127.0.0.1 (default
# port 8000: scripts/serve.sh PORT). Any static file server works the same.
set -euo pipefail
cd "$(dirname "$0")/.."
port=${1:-8000}
[ -f web/dist/index.html ] || bash scripts/build-web.sh
echo "hublab explorer: http://127.0.0.1:$port/"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory web/dist
