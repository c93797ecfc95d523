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
#   Images (ours.png, llvmpipe.png, diff.png = |d| x8) are kept under
#   target/llvmpipe-compare/<scene>/.
#
# Environment: PEERS_DIR (default ../shared/peers), PEERS_VENV (as for glref).
#
# Exit status: 0 all scenes pass, or the harness is not set up (skipped, with
# a message); 1 a scene fails the thresholds or the harness fails on it;
# 2 our CLI (package phong-cli, subcommand `render`) is missing or fails.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PEERS="${PEERS_DIR:-$ROOT/../shared/peers}"
GLREF="$PEERS/glref"
COMPARE="$PEERS/tools/compare.py"
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/llvmpipe-compare"

MAX_MEAN=0.5      # in 1/255
MAX_OFF_PCT=0.1   # percent of pixels
OFF_LIMIT=2       # in 1/255

# --- 1. the harness: skip cleanly when it is not there --------------------
if [ ! -x "$GLREF" ] || [ ! -f "$COMPARE" ]; then
  echo "compare-llvmpipe: skipped: no llvmpipe harness at $PEERS"
  exit 0
fi
if ! "$GLREF" info >/dev/null 2>&1; then
  echo "compare-llvmpipe: skipped: the llvmpipe harness is not set up (run 'bash $PEERS/setup.sh' once)"
  exit 0
fi
PY=""
for v in "${PEERS_VENV:-}" "$PEERS/.venv" "${XDG_CACHE_HOME:-$HOME/.cache}/phong-peers/venv"; do
  if [ -n "$v" ] && [ -x "$v/bin/python" ]; then PY="$v/bin/python"; break; fi
done
if [ -z "$PY" ]; then
  echo "compare-llvmpipe: skipped: the harness' Python venv was not found (run 'bash $PEERS/setup.sh')"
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
if ! "$PHONG" render --help >/dev/null 2>&1; then
  echo "compare-llvmpipe: error: '$PHONG render' is not available" >&2
  exit 2
fi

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

# Mean |d| (1/255), max |d| (1/255), pixels off by > OFF_LIMIT/255 and their
# share in percent, with the harness' own image reader.
metrics() {
  "$PY" - "$COMPARE" "$1" "$2" "$OFF_LIMIT" <<'PYEOF'
import importlib.util, sys
import numpy as np
spec = importlib.util.spec_from_file_location("compare", sys.argv[1])
m = importlib.util.module_from_spec(spec)
spec.loader.exec_module(m)
a, _ = m.read_any(sys.argv[2])
b, _ = m.read_any(sys.argv[3])
if a.shape != b.shape:
    print(f"shape {a.shape} vs {b.shape}")
    sys.exit(3)
d = np.abs(a - b)
off = int((d.max(axis=2) > float(sys.argv[4]) / 255.0 + 1e-9).sum())
print(f"{d.mean() * 255:.4f} {d.max() * 255:.0f} {off} {100.0 * off / d.shape[0] / d.shape[1]:.3f}")
PYEOF
}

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
  "$PY" "$COMPARE" "$dir/llvmpipe.png" "$dir/ours.png" --diff "$dir/diff.png" >"$dir/compare.txt" 2>&1 || true
  if ! m="$(metrics "$dir/llvmpipe.png" "$dir/ours.png")"; then
    rows+=("| $name | $m | | | | FAIL |")
    failed=1
    continue
  fi
  read -r mean max off pct <<<"$m"
  verdict="$("$PY" -c "print('ok' if $mean <= $MAX_MEAN and $pct <= $MAX_OFF_PCT else 'FAIL')")"
  [ "$verdict" = ok ] || failed=1
  rows+=("| $name | $mean | $max | $off ($pct %) | $gl_ms | $verdict |")
done

echo
echo "Our renderer vs llvmpipe (thresholds: mean |d| <= $MAX_MEAN/255, <= $MAX_OFF_PCT % of pixels off by > $OFF_LIMIT/255)"
echo
echo "| scene | mean abs diff (/255) | max (/255) | pixels > $OFF_LIMIT/255 | llvmpipe median ms | result |"
echo "|---|---:|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
echo
echo "images: $OUT/<scene>/{ours,llvmpipe,diff}.png"
if [ "$failed" -ne 0 ]; then
  echo "compare-llvmpipe: FAILED"
  exit 1
fi
echo "compare-llvmpipe: all ${#scenes[@]} scenes pass"
