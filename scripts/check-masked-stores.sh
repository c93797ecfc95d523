#!/usr/bin/env bash
# Fails when a binary holds AVX masked stores (`vmaskmovps/pd`,
# `vpmaskmovd/q` with a memory destination).
#
# LLVM 22 turns "load a vector, blend it, store it back to the same place"
# into one masked store. On AMD Zen 1-3 that instruction is microcoded: in
# the visibility pass's depth test it cost a third of the dense icosphere's
# raster time (docs/raster-performance.md, 2026-12-24). The pass is written
# so that the fold does not apply (`depth_lanes` in
# crates/phong-raster/src/raster.rs); this check keeps it that way.
#
# Usage: scripts/check-masked-stores.sh [BINARY]   (default target/release/phong)
set -euo pipefail
BIN="${1:-target/release/phong}"
if ! command -v objdump >/dev/null 2>&1; then
  echo "SKIP: objdump is not installed"
  exit 0
fi
if [ ! -f "$BIN" ]; then
  echo "check-masked-stores: no such binary: $BIN" >&2
  exit 2
fi
# AT&T syntax: a store is `vpmaskmovd %ymmSRC,%ymmMASK,MEM` (a load's last operand is a register).
hits="$(objdump -d --no-show-raw-insn "$BIN" |
  grep -E '\svp?maskmov(ps|pd|d|q)\s+%[xy]mm[0-9]+,%[xy]mm[0-9]+,[^%]' || true)"
if [ -n "$hits" ]; then
  count="$(printf '%s\n' "$hits" | wc -l)"
  echo "error: $BIN holds $count masked store(s), slow on AMD Zen 1-3:" >&2
  printf '%s\n' "$hits" | head -n 10 >&2
  echo "(objdump -dl $BIN | grep -B40 maskmov names the source lines)" >&2
  exit 1
fi
echo "no masked stores in $BIN"
