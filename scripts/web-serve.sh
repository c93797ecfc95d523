#!/usr/bin/env bash
# Serves the page built by scripts/web-build.sh at http://localhost:PORT/
# (default 8000): python3 -m http.server in web/.
set -euo pipefail
cd "$(dirname "$0")/../web"
if [ ! -f phong_web.wasm ]; then
  echo "error: web/phong_web.wasm is missing: run scripts/web-build.sh first" >&2
  exit 1
fi
PORT="${1:-8000}"
echo "open http://localhost:$PORT/"
exec python3 -m http.server "$PORT" --bind 127.0.0.1
