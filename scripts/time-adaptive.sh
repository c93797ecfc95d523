#!/usr/bin/env bash
# Times adaptive shading against per-pixel Phong and Gouraud on every scene
# of scenes/ and ../shared/peers/scenes/project/, at budgets 0.25, 0.5, 1
# and 2 (8-bit steps), and prints a Markdown table.
#
#   each entry: `phong render SCENE --shading S --repeat N --stats-json`, the
#   median of N timed frames after a warm-up, setup + raster (the adaptive
#   choice is part of setup; loading and PNG encoding excluded); ROUNDS
#   rounds over the six configurations of a scene (default 3), and the
#   median of the rounds
#
# Usage: scripts/time-adaptive.sh [FRAMES [ROUNDS]] > table.md
# Time only on an idle machine: the load average is printed with the table,
# and the script warns above 1.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
FRAMES="${1:-15}"
ROUNDS="${2:-3}"
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/timing-adaptive"
mkdir -p "$OUT"
cargo build --release -p phong-cli >"$OUT/build.log" 2>&1 || {
  echo "time-adaptive: cargo build --release -p phong-cli failed" >&2
  tail -n 20 "$OUT/build.log" >&2
  exit 2
}
PHONG="${CARGO_TARGET_DIR:-$ROOT/target}/release/phong"

load() { cut -d' ' -f1 /proc/loadavg; }
start_load="$(load)"
if awk "BEGIN { exit !($start_load > 1) }"; then
  echo "time-adaptive: load average $start_load is above 1: the times will be off" >&2
fi

# time SCENE SHADING [BUDGET] -> "frame_ms phong_share"
time_one() {
  local scene="$1" shading="$2" budget="${3:-}" json="$OUT/stats.json"
  local args=(render "$scene" --shading "$shading" --repeat "$FRAMES" --stats-json "$json" -o "$OUT/frame.png" -q)
  [ -n "$budget" ] && args+=(--budget "$budget")
  "$PHONG" "${args[@]}"
  python3 - "$json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
t = s["times_ms"]
px = s["pixels_shaded"] or 1
print(f'{t["setup"] + t["raster"]:.3f} {s["techniques"]["phong"]["pixels"] / px:.3f}')
PY
}

# The median of ROUNDS values, each already a median of FRAMES frames.
median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

echo "| scene | Phong ms | Gouraud ms | budget | adaptive ms | × Phong | × Gouraud | Phong pixels |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
budgets=(0.25 0.5 1 2)
for scene in scenes/*.json ../shared/peers/scenes/project/*.json; do
  # Round by round over all six configurations, so that the machine's
  # drift lands on all of them alike; each column is then the median of
  # its rounds.
  phong=() gouraud=() adaptive=() share=()
  for _ in $(seq "$ROUNDS"); do
    read -r t _ < <(time_one "$scene" phong)
    phong+=("$t")
    read -r t _ < <(time_one "$scene" gouraud)
    gouraud+=("$t")
    for k in "${!budgets[@]}"; do
      read -r t f < <(time_one "$scene" adaptive "${budgets[$k]}")
      adaptive[k]="${adaptive[k]:-} $t"
      share[k]="$f"
    done
  done
  p="$(echo "${phong[*]}" | median)"
  g="$(echo "${gouraud[*]}" | median)"
  for k in "${!budgets[@]}"; do
    a="$(echo "${adaptive[k]}" | median)"
    awk -v s="$scene" -v p="$p" -v g="$g" -v b="${budgets[$k]}" -v a="$a" -v f="${share[k]}" \
      'BEGIN { printf "| %s | %.2f | %.2f | %s | %.2f | **%.2f** | %.2f | %.0f %% |\n", s, p, g, b, a, a / p, a / g, 100 * f }'
  done
done
echo
echo "Load average (1 min): $start_load at the start, $(load) at the end; $(nproc) CPUs;"
echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'); $(date -u +%Y-%m-%dT%H:%MZ)."
