#!/usr/bin/env bash
# Times our renderer and Mesa's llvmpipe on the same scenes, back to back,
# and prints a Markdown table of median frame times and their ratio.
#
#   ours:     `phong render SCENE --repeat N --stats-json`: the median of N
#             timed frames after a warm-up, setup + raster (the 8-bit image
#             included; loading and PNG encoding excluded)
#   llvmpipe: `glref scene SCENE --frames N`: the median of N frames after
#             3 warm-ups, clear + draws + glFinish (read-back excluded)
#
# Scenes: every *.json in scenes/ and ../shared/peers/scenes/project/ at
# their own resolution, and the shared models (bunny, teapot, suzanne, spot,
# beetle, rabbit, fuze, icosphere level 6) at 1920x1080 with flat, Gouraud
# and Phong shading, each scaled into the unit sphere in front of the same
# camera and lights (generated under target/timing/scenes/).
#
# Usage: scripts/time-vs-llvmpipe.sh [FRAMES [ROUNDS]] > table.md
# Each scene is timed ROUNDS times (default 3), ours then llvmpipe in each
# round; the table gives the median over the rounds of each side's median
# and the range of the per-round ratios, since one round on this shared
# 2-vCPU machine can be off by 2x when something else wakes up.
# Time only on an idle machine: the load average is printed with the table,
# and the script warns above 1.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PEERS="${PEERS_DIR:-$ROOT/../shared/peers}"
GLREF="$PEERS/glref"
FRAMES="${1:-15}"
ROUNDS="${2:-3}"
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/timing"
mkdir -p "$OUT/scenes"

if [ ! -x "$GLREF" ] || ! "$GLREF" info >/dev/null 2>&1; then
  echo "time-vs-llvmpipe: the llvmpipe harness is not set up (bash $PEERS/setup.sh)" >&2
  exit 2
fi
cargo build --release -p phong-cli >"$OUT/build.log" 2>&1 || {
  echo "time-vs-llvmpipe: cargo build --release -p phong-cli failed" >&2
  tail -n 20 "$OUT/build.log" >&2
  exit 2
}
PHONG="${CARGO_TARGET_DIR:-$ROOT/target}/release/phong"

# Scenes for the shared models, scaled into the unit sphere.
python3 - "$ROOT/../shared" "$OUT/scenes" <<'EOF'
import json, math, os, sys
shared, out = sys.argv[1], sys.argv[2]
models = {
    "bunny": "peers/models/bunny.obj",
    "teapot": "data/models/common-3d-test-models/teapot.obj",
    "suzanne": "data/models/common-3d-test-models/suzanne.obj",
    "spot": "data/models/common-3d-test-models/spot.obj",
    "beetle": "data/models/common-3d-test-models/beetle.obj",
    "rabbit": "data/models/trimesh/rabbit.obj",
    "fuze": "data/models/trimesh/fuze.obj",
}
def bounds(path):
    lo, hi, pts = [1e30] * 3, [-1e30] * 3, []
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("v "):
                p = [float(x) for x in line.split()[1:4]]
                pts.append(p)
                lo = [min(a, b) for a, b in zip(lo, p)]
                hi = [max(a, b) for a, b in zip(hi, p)]
    c = [(a + b) / 2 for a, b in zip(lo, hi)]
    r = max(math.dist(p, c) for p in pts)
    return c, r
base = {
    "resolution": [1920, 1080],
    "background": [0.0, 0.0, 0.0],
    "camera": {"eye": [0.0, 0.25, 2.6], "target": [0.0, 0.0, 0.0], "up": [0.0, 1.0, 0.0],
               "fovy_deg": 45.0, "near": 0.1, "far": 100.0},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [
        {"type": "point", "position": [2.0, 3.0, 3.0], "intensity": [0.8, 0.8, 0.8]},
        {"type": "point", "position": [-3.0, 1.0, 1.0], "intensity": [0.3, 0.3, 0.45]},
    ],
}
material = {"ka": [0.25, 0.22, 0.2], "kd": [0.75, 0.68, 0.6], "ks": [0.3, 0.3, 0.3], "shininess": 16.0}
objects = {}
for name, rel in models.items():
    path = os.path.join(shared, rel)
    if not os.path.exists(path):
        continue
    c, r = bounds(path)
    s = 1.0 / r
    objects[name] = {"mesh": {"path": os.path.abspath(path)}, "material": material,
                     "transform": {"scale": s, "translate": [-c[0] * s, -c[1] * s, -c[2] * s]}}
objects["ico6"] = {"mesh": {"generator": "icosphere", "level": 6}, "material": material}
for name, obj in objects.items():
    for shading in ["flat", "gouraud", "phong"]:
        scene = dict(base, shading=shading, objects=[obj])
        with open(os.path.join(out, f"{name}-{shading}.json"), "w") as f:
            json.dump(scene, f, indent=1)
EOF

LOAD="$(cut -d' ' -f1-3 /proc/loadavg)"
if awk -v l="${LOAD%% *}" 'BEGIN { exit !(l >= 1.0) }'; then
  echo "time-vs-llvmpipe: warning: load average $LOAD (time only below 1)" >&2
fi
echo "Measured $(date -u '+%Y-%m-%d %H:%M UTC'), load average at the start $LOAD, $(nproc) vCPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')), instruction-set path auto (the widest the CPU has), $FRAMES frames each, $ROUNDS rounds, medians."
echo
echo "| scene | size | llvmpipe ms | phong ms | phong ÷ llvmpipe | per-round ratios |"
echo "|---|---|---:|---:|---:|---|"
scenes=( scenes/*.json "$PEERS"/scenes/project/*.json "$OUT"/scenes/*.json )
median() { python3 -c "import statistics,sys; print(f'{statistics.median(map(float, sys.argv[1:])):.2f}')" "$@"; }
for s in "${scenes[@]}"; do
  name="$(basename "$s" .json)"
  json="$OUT/$name.stats.json"
  size="$(python3 -c "import json,sys; print('x'.join(map(str, json.load(open(sys.argv[1])).get('resolution', [640, 480]))))" "$s")"
  ours_all=() ref_all=() ratios=() failed=""
  for _ in $(seq "$ROUNDS"); do
    if ! "$PHONG" render "$s" -o "$OUT/$name.png" --repeat "$FRAMES" --stats-json "$json" -q \
         >"$OUT/$name.ours.log" 2>&1; then
      failed="ours (see $OUT/$name.ours.log)"
      break
    fi
    ours="$(python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['times_ms']; print(f\"{t['setup']+t['raster']:.3f}\")" "$json")"
    if ! ref="$("$GLREF" scene "$s" --out "$OUT/$name.llvmpipe.png" --frames "$FRAMES" 2>"$OUT/$name.ref.log" | tail -n 1)"; then
      failed="llvmpipe (see $OUT/$name.ref.log)"
      break
    fi
    ours_all+=("$ours") ref_all+=("$ref")
    ratios+=("$(python3 -c "import sys; print(f'{float(sys.argv[1]) / float(sys.argv[2]):.2f}')" "$ours" "$ref")")
  done
  if [ -n "$failed" ]; then
    echo "| $name | $size | | | failed: $failed | |"
    continue
  fi
  ours="$(median "${ours_all[@]}")" ref="$(median "${ref_all[@]}")"
  ratio="$(python3 -c "import sys; print(f'{float(sys.argv[1]) / float(sys.argv[2]):.2f}')" "$ours" "$ref")"
  echo "| $name | $size | $ref | $ours | $ratio | ${ratios[*]} |"
done
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
