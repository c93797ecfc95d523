#!/usr/bin/env bash
# The page in a real browser: builds it (scripts/web-build.sh), serves it,
# loads it in headless Chromium with ?test=1 and checks the canvas
# (scripts/web-check.py): the sphere is where it should be, each technique
# changes the image, and the page's pixels equal `phong render` of the same
# scene file within 1/255, for the baseline and the SIMD128 module.
# Installs Debian's chromium when it is missing and apt-get can; skips
# (exit 0, with a message) only if Chromium cannot be installed.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v chromium >/dev/null 2>&1; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    echo "installing chromium (apt-get install -y chromium)"
    { apt-get update && apt-get install -y chromium; } >target/chromium-install.log 2>&1 || true
  fi
fi
if ! command -v chromium >/dev/null 2>&1; then
  echo "SKIP: Chromium is not installed and could not be installed (see target/chromium-install.log)"
  exit 0
fi

scripts/web-build.sh
cargo build --release -p phong-cli
PHONG="$PWD/target/release/phong"
WORK="$(mktemp -d)"
SERVER=""
cleanup() {
  if [ -n "$SERVER" ]; then kill "$SERVER" 2>/dev/null || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT

PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
(cd web && exec python3 -m http.server "$PORT" --bind 127.0.0.1 >"$WORK/server.log" 2>&1) &
SERVER=$!
for _ in $(seq 50); do
  python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$PORT/')" 2>/dev/null && break
  sleep 0.2
done

URL="http://127.0.0.1:$PORT/index.html?test=1"
for wasm in phong_web.wasm phong_web_simd.wasm; do
  echo "--- $wasm: an icosphere, each technique through the menu"
  mkdir -p "$WORK/$wasm"
  scripts/web-browser.py "$URL&wasm=$wasm&mesh=ico:2&shadings=0,1,2,3" result >"$WORK/$wasm/result.json"
  scripts/web-check.py "$WORK/$wasm/result.json" "$PHONG" "$WORK/$wasm"
done
echo "--- phong_web.wasm: the embedded bunny, Phong, half-vector specular"
mkdir -p "$WORK/bunny"
scripts/web-browser.py "$URL&wasm=phong_web.wasm&mesh=model:0&shadings=2&specular=1" result >"$WORK/bunny/result.json"
scripts/web-check.py --no-sphere --model-dir crates/phong-cli/scenes "$WORK/bunny/result.json" "$PHONG" "$WORK/bunny"
echo "web test passed"
