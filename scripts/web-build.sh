#!/usr/bin/env bash
# Builds the interactive page: crates/phong-web for wasm32-unknown-unknown,
# twice (the baseline module, and one with SIMD128 that the page loads where
# the browser has it), copied next to web/index.html.
#
#   scripts/web-build.sh            # then scripts/web-serve.sh
set -euo pipefail
cd "$(dirname "$0")/.."
TARGET=wasm32-unknown-unknown
if ! rustup target list --installed 2>/dev/null | grep -qx "$TARGET"; then
  echo "installing the $TARGET target (rustup target add $TARGET)"
  rustup target add "$TARGET"
fi
cargo build -p phong-web --profile web --target "$TARGET"
cp "target/$TARGET/web/phong_web.wasm" web/phong_web.wasm
# A target folder of its own: other RUSTFLAGS would rebuild the first one.
RUSTFLAGS="-C target-feature=+simd128" \
  cargo build -p phong-web --profile web --target "$TARGET" --target-dir target/web-simd128
cp "target/web-simd128/$TARGET/web/phong_web.wasm" web/phong_web_simd.wasm
ls -l web/phong_web.wasm web/phong_web_simd.wasm
echo "built: serve with scripts/web-serve.sh"
