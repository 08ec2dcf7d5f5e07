#!/usr/bin/python3
"""The Python module in a pipeline script: read a G-buffer once, ink it at several crease
angles from memory, write a contact strip and the chosen setting's image through the CLI's path.

    python3 samples/python/crease_sweep.py [GBUFFER.exr CAMERA.json] [-o OUT_DIR]

Defaults to the built-in sample; writes OUT_DIR/strip.png (one ink image per angle, side by
side; needs python3-opencv) and OUT_DIR/inked.png, and prints the ink pixels per angle.
`import inkwell` needs the module on the path: `bash scripts/quickstart.sh` puts it there, or
PYTHONPATH=build/release/python."""
import argparse
import os
import sys

import numpy as np

import inkwell

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ANGLES = [30, 45, 60, 90]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("gbuffer", nargs="?", default=os.path.join(ROOT, "samples/gbuffers/suzanne_trio_480x270.exr"))
    ap.add_argument("camera", nargs="?", default=os.path.join(ROOT, "samples/gbuffers/suzanne_trio_480x270.camera.json"))
    ap.add_argument("-o", "--out", default=os.path.join(ROOT, "build", "python_sample"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    # Read once (NumPy views of the planes, normals in view space through the camera) ...
    gb = inkwell.read_gbuffer(a.gbuffer, camera=a.camera)
    graph = {"nodes": {"in": {"type": "gbuffer_input"},
                       "ink": {"type": "ink_lines", "inputs": {"gbuffer": "in.gbuffer"}}},
             "outputs": {"ink": "ink.coverage", "crease": "ink.crease"}}
    # ... and ink it from memory at every angle: no file is read again.
    strips = []
    for deg in ANGLES:
        out = inkwell.run(graph, inputs={"gbuffer": gb}, set={"ink.crease_deg": deg})
        print(f"crease_deg={deg:3d}: ink pixels {int((out['ink'] > 0.5).sum()):6d}, "
              f"crease pixels {int((out['crease'] > 0.5).sum()):6d}")
        strips.append(out["ink"])
    try:
        import cv2
        strip = (255 * (1 - np.hstack(strips))).round().astype(np.uint8)  # black lines on white
        cv2.imwrite(os.path.join(a.out, "strip.png"), strip)
    except ImportError:
        print("crease_sweep: no python3-opencv, strip.png not written", file=sys.stderr)
    # The chosen setting as the CLI would write it (sRGB PNG, written atomically).
    try:
        inkwell.composite(a.gbuffer, os.path.join(a.out, "inked.png"), camera=a.camera, set={"ink.crease_deg": 45})
    except inkwell.Error as e:  # the CLI's one-line message and exit code
        print(f"crease_sweep: {e}", file=sys.stderr)
        return e.exit_code
    print(f"crease_sweep: wrote {a.out}/strip.png and {a.out}/inked.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
