#!/usr/bin/env bash
# A turntable of the furry bunny: the bunny turns about its vertical axis (camera and light
# stay), one `inkwell render` of samples/fur_bunny.json per frame. The fur is fixed to the
# surface (object-space texture coordinates), so it turns with the bunny instead of swimming
# over it. Usage, from anywhere:
#   bash samples/turntable/turntable.sh [OUT_DIR] [FRAMES] [SIZE]
# OUT_DIR default build/turntable, FRAMES 24 (15 degrees apart), SIZE 480x270. Writes
# OUT_DIR/fur.0001.png ... and OUT_DIR/strip.png (every 4th frame side by side) when
# python3-opencv is there. INKWELL: the CLI (default build/release/compositor/inkwell).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$root/build/turntable}"
frames="${2:-24}"
size="${3:-480x270}"
inkwell="${INKWELL:-$root/build/release/compositor/inkwell}"
[[ -x "$inkwell" ]] || { echo "turntable.sh: no inkwell CLI at $inkwell (build it, or set INKWELL)" >&2; exit 2; }
[[ "$frames" =~ ^[1-9][0-9]*$ ]] || { echo "turntable.sh: FRAMES must be a positive integer, got '$frames'" >&2; exit 2; }
[[ "$size" =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || { echo "turntable.sh: SIZE must be WxH, got '$size'" >&2; exit 2; }
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for ((f = 1; f <= frames; ++f)); do
  # The sample scene with the bunny turned (its own -20 degrees plus the frame's share of a turn).
  angle=$(awk -v f="$f" -v n="$frames" 'BEGIN { printf "%.6f", -20 + 360 * (f - 1) / n }')
  bash "$root/samples/scenes/turned_bunny.sh" "$angle" "$work/bunny.json" "$size"
  sed -e "s|samples/scenes/bunny\.json|$work/bunny.json|g" "$root/samples/fur_bunny.json" > "$work/graph.json"
  name=$(printf "fur.%04d.png" "$f")
  (cd "$root" && "$inkwell" render "$work/graph.json" -o "$out/$name")
done
echo "turntable.sh: $frames frames in $out"
if /usr/bin/python3 -c "import cv2" 2>/dev/null; then
  /usr/bin/python3 - "$out" "$frames" <<'PY'
import cv2, os, sys
import numpy as np
out, n = sys.argv[1], int(sys.argv[2])

def over_white(path):
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED).astype(np.float32) / 255
    if img.ndim == 3 and img.shape[2] == 4:  # straight alpha: over white
        img = img[:, :, :3] * img[:, :, 3:] + (1 - img[:, :, 3:])
    return (img * 255 + 0.5).astype(np.uint8)

picks = [over_white(os.path.join(out, "fur.%04d.png" % f)) for f in range(1, n + 1, 4)]
cv2.imwrite(os.path.join(out, "strip.png"), cv2.hconcat(picks))
print("turntable.sh: every 4th frame side by side in %s" % os.path.join(out, "strip.png"))
PY
fi
