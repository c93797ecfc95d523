#!/usr/bin/env bash
# Renders project-format scenes with our CLI (`phong render`, package
# phong-cli, built with --release) and with Mesa's llvmpipe (the
# reference harness in ../shared/peers, relative to the repository root) and
# checks that the two 8-bit images agree:
#   mean |d| <= 0.5/255 over all pixels and channels, and
#   at most 0.1 % of the pixels with a channel off by more than 2/255
#   (silhouette pixels included).
#
# Usage: scripts/compare-llvmpipe.sh [SCENE.json | FOLDER]...
#   Default: every *.json in ../shared/peers/scenes/project/ and in scenes/.
#   Images (ours.png, llvmpipe.png, heatmap.png = `phong diff`'s heat map) and
#   the metrics (diff.json) are kept under target/llvmpipe-compare/<scene>/.
#   The comparison is `phong diff --max-mean 0.5 --max-over 2:0.1`.
#
# Environment: PEERS_DIR (default ../shared/peers), PEERS_VENV (as for glref).
#
# Exit status: 0 all scenes pass, or the harness is not set up (skipped, with
# a message); 1 a scene fails the thresholds or the harness fails on it;
# 2 our CLI (package phong-cli, subcommands `render` and `diff`) is missing or fails.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PEERS="${PEERS_DIR:-$ROOT/../shared/peers}"
GLREF="$PEERS/glref"
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/llvmpipe-compare"

MAX_MEAN=0.5      # in 1/255
MAX_OFF_PCT=0.1   # percent of pixels
OFF_LIMIT=2       # in 1/255

# --- 1. the harness: skip cleanly when it is not there --------------------
if [ ! -x "$GLREF" ]; then
  echo "compare-llvmpipe: skipped: no llvmpipe harness at $PEERS"
  exit 0
fi
if ! "$GLREF" info >/dev/null 2>&1; then
  echo "compare-llvmpipe: skipped: the llvmpipe harness is not set up (run 'bash $PEERS/setup.sh' once)"
  exit 0
fi
# --- 2. our CLI: fail clearly when it is missing ---------------------------
# Built once, then run directly: `cargo run` would re-check (and, in a
# working tree that is being edited, rebuild) before every scene.
mkdir -p "$OUT"
if ! cargo build --release -p phong-cli --message-format=json-render-diagnostics \
     >"$OUT/build.json" 2>"$OUT/build.log"; then
  echo "compare-llvmpipe: error: our CLI does not build (cargo build --release -p phong-cli):" >&2
  tail -n 20 "$OUT/build.log" >&2 || true
  exit 2
fi
PHONG="$(grep -o '"executable":"[^"]*phong"' "$OUT/build.json" | tail -n 1 | sed 's/"executable":"//; s/"$//' || true)"
if [ -z "$PHONG" ] || [ ! -x "$PHONG" ]; then
  echo "compare-llvmpipe: error: package phong-cli built no 'phong' executable" >&2
  exit 2
fi
for sub in render diff; do
  if ! "$PHONG" "$sub" --help >/dev/null 2>&1; then
    echo "compare-llvmpipe: error: '$PHONG $sub' is not available" >&2
    exit 2
  fi
done

# --- 3. the scenes ----------------------------------------------------------
args=("$@")
if [ ${#args[@]} -eq 0 ]; then
  args=("$PEERS/scenes/project" "$ROOT/scenes")
fi
scenes=()
for a in "${args[@]}"; do
  if [ -d "$a" ]; then
    for f in "$a"/*.json; do [ -e "$f" ] && scenes+=("$f"); done
  elif [ -f "$a" ]; then
    scenes+=("$a")
  else
    echo "compare-llvmpipe: error: no such scene or folder: $a" >&2
    exit 1
  fi
done
if [ ${#scenes[@]} -eq 0 ]; then
  echo "compare-llvmpipe: error: no scene files found in: ${args[*]}" >&2
  exit 1
fi

# --- 4. render, compare, tabulate -------------------------------------------
failed=0
rows=()
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  dir="$OUT/$name"
  mkdir -p "$dir"
  rm -f "$dir/ours.png" "$dir/llvmpipe.png" "$dir/diff.png"
  if ! "$PHONG" render "$scene" -o "$dir/ours.png" >"$dir/ours.log" 2>&1; then
    echo "compare-llvmpipe: error: our CLI failed on $scene:" >&2
    tail -n 20 "$dir/ours.log" >&2
    exit 2
  fi
  if ! "$GLREF" scene "$scene" --out "$dir/llvmpipe.png" --frames 5 --warmup 2 >"$dir/llvmpipe.log" 2>&1; then
    rows+=("| $name | (harness failed, see $dir/llvmpipe.log) | | | | FAIL |")
    failed=1
    continue
  fi
  gl_ms="$(tail -n 1 "$dir/llvmpipe.log")"
  # phong diff: 0 within the thresholds, 1 exceeded, 2 trouble (sizes, unreadable image).
  set +e
  "$PHONG" diff "$dir/llvmpipe.png" "$dir/ours.png" --quiet \
    --max-mean "$MAX_MEAN" --max-over "$OFF_LIMIT:$MAX_OFF_PCT" \
    --heatmap "$dir/heatmap.png" --json "$dir/diff.json" >"$dir/diff.txt" 2>&1
  status=$?
  set -e
  if [ "$status" -ge 2 ]; then
    rows+=("| $name | ($(tail -n 1 "$dir/diff.txt")) | | | | FAIL |")
    failed=1
    continue
  fi
  verdict=ok
  [ "$status" -eq 0 ] || { verdict=FAIL; failed=1; }
  mean="$(grep '^mean |d|' "$dir/diff.txt" | awk '{print $3}')"
  max="$(grep '^max |d|' "$dir/diff.txt" | awk '{printf "%.0f", $3}')"
  off="$(grep "^pixels off by > $OFF_LIMIT/255:" "$dir/diff.txt" | head -n 1 | sed 's/^[^:]*: //')"
  rows+=("| $name | $mean | $max | $off | $gl_ms | $verdict |")
done

echo
echo "Our renderer vs llvmpipe (thresholds: mean |d| <= $MAX_MEAN/255, <= $MAX_OFF_PCT % of pixels off by > $OFF_LIMIT/255)"
echo
echo "| scene | mean abs diff (/255) | max (/255) | pixels > $OFF_LIMIT/255 | llvmpipe median ms | result |"
echo "|---|---:|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
echo
echo "images: $OUT/<scene>/{ours,llvmpipe,heatmap}.png, metrics: $OUT/<scene>/diff.json"
if [ "$failed" -ne 0 ]; then
  echo "compare-llvmpipe: FAILED"
  exit 1
fi
echo "compare-llvmpipe: all ${#scenes[@]} scenes pass"
