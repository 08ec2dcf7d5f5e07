#!/usr/bin/env bash
# Writes samples/scenes/bunny.json with the bunny turned to ANGLE degrees about its vertical
# axis (the scene's own pose is -20), the mesh path made absolute (the copy lives elsewhere)
# and, if given, the camera's size WxH. For the turntable and the farm's frame sequence.
#   bash samples/scenes/turned_bunny.sh ANGLE OUT.json [WxH]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
angle="${1:?usage: turned_bunny.sh ANGLE OUT.json [WxH]}"
out="${2:?usage: turned_bunny.sh ANGLE OUT.json [WxH]}"
size="${3:-960x540}"
sed -e "s|\"rotate_deg\": \[0, -20, 0\]|\"rotate_deg\": [0, $angle, 0]|" \
    -e "s|\"\.\./meshes/bunny\.ply\"|\"$root/samples/meshes/bunny.ply\"|" \
    -e "s|\"size\": \[960, 540\]|\"size\": [${size%x*}, ${size#*x}]|" "$root/samples/scenes/bunny.json" > "$out"
grep -q "\"rotate_deg\": \[0, $angle, 0\]" "$out" ||
  { echo "turned_bunny.sh: samples/scenes/bunny.json no longer has the rotate_deg this script turns" >&2; exit 3; }
