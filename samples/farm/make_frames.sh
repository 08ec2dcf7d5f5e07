#!/usr/bin/env bash
# A small G-buffer sequence to ink on the farm: the sample bunny turning, one `inkwell render`
# per frame into OUT_DIR/bunny.0001.exr ... (Blender's layout; each with its .camera.json).
#   bash samples/farm/make_frames.sh OUT_DIR [FRAMES] [SIZE]   # FRAMES 24, SIZE 160x90
# INKWELL: the CLI (default build/release/compositor/inkwell).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:?usage: make_frames.sh OUT_DIR [FRAMES] [SIZE]}"
frames="${2:-24}"
size="${3:-160x90}"
inkwell="${INKWELL:-$root/build/release/compositor/inkwell}"
[[ -x "$inkwell" ]] || { echo "make_frames.sh: no inkwell CLI at $inkwell (build it, or set INKWELL)" >&2; exit 2; }
[[ "$frames" =~ ^[1-9][0-9]*$ ]] || { echo "make_frames.sh: FRAMES must be a positive integer, got '$frames'" >&2; exit 2; }
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for ((f = 1; f <= frames; ++f)); do
  angle=$(awk -v f="$f" -v n="$frames" 'BEGIN { printf "%.6f", -20 + 360 * (f - 1) / n }')
  bash "$root/samples/scenes/turned_bunny.sh" "$angle" "$work/bunny.json" "$size"
  "$inkwell" render "$work/bunny.json" -o "$out/$(printf 'bunny.%04d.exr' "$f")"
done
