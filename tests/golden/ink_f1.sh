#!/usr/bin/env bash
# ink_f1.sh INKWELL SCENE FLOOR: ink the scene's G-buffer with the default graph and
# fail unless ink_score.py's F1 against freestyle.png is at least FLOOR.
set -euo pipefail
cli=$1 scene=$2 floor=$3
data=${INKWELL_SHARED_DATA:-}
dir=$data/scenes/$scene
score=$data/../tools/ink_score.py
if [ -z "$data" ] || [ ! -f "$dir/gbuffer.exr" ] || [ ! -f "$score" ]; then
  if [ "${CI:-}" = "true" ]; then echo "FAIL: CI=true but shared scene $scene is missing ($dir)"; exit 1; fi
  echo "SKIP: shared data not found ($dir); no ../shared in this clone"; exit 77
fi
out=$(mktemp -d /tmp/inkwell-golden-XXXXXX)
trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$cli" composite "$dir/gbuffer.exr" --camera "$dir/camera.json" -o "$out/lines.png" --output ink
end=$(date +%s.%N)
line=$(/usr/bin/python3 "$score" "$out/lines.png" "$dir/freestyle.png")
f1=$(sed -E 's/.*f1=([0-9.]+).*/\1/' <<<"$line")
printf '%s: %s time=%.2fs floor=%s\n' "$scene" "$line" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$floor"
awk -v f="$f1" -v m="$floor" 'BEGIN { exit !(f >= m) }' || { echo "FAIL: F1 $f1 below floor $floor"; exit 1; }
