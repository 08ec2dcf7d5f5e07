#!/usr/bin/python3
"""Line flicker along a sequence: how much ink appears or vanishes from one frame to the next
beyond what the motion explains, and how often a tracked line pixel changes type.

  flicker.py SEQUENCE_DIR [--json OUT] [--set node.key=value ...] [--check-convention]
             [--baseline report/flicker.json]

SEQUENCE_DIR holds one folder per frame (0001/, 0002/, ...: gbuffer.exr with Blender's Vector
pass, camera.json, freestyle.png), as tests/sequences/make_sequence.py renders them. It inks every
frame with the Python module (the default graph, 1 px lines as Freestyle's at 270 rows, plus
--set) and prints one row for inkwell and one for Freestyle's own lines on the same frames.

The measure, for each pair of frames t, t+1 (both line images reduced to 1 px skeletons, as
../shared/tools/ink_score.py does):
  - every skeleton pixel of t is moved by the motion to the next frame (Vector Z, W: pixels;
    see frame_motion for the signs) of the nearest surface in its 3x3 neighbourhood (a line sits on an edge; it
    moves with the occluding side, so the nearest depth is taken);
  - vanished = moved pixels of t with no line pixel of t+1 within 2 px; appeared = line pixels
    of t+1 with no moved pixel of t within 2 px;
  - flicker = 100 * (vanished + appeared) / (mean line length of t and t+1), summed over the
    sequence as totals: ink that appears or vanishes per 100 px of line.
Type flicker (inkwell only, from the per-type layers): of the moved pixels of t that land within
2 px of a line pixel of t+1 (tracked), the share whose nearest t+1 pixel has another type.
--baseline: exits 1 when inkwell's figures are worse than the baseline's entry for this sequence
(flicker or type flicker more than 0.3 above it, mean F1 more than 0.005 below it) or when
Freestyle's figure differs from it (the sequence changed: re-run bench/report.py --only flicker).
--check-convention prints the flicker of Freestyle's lines under the four sign choices of the
motion, so a reader can see which one the pass uses (the smallest by far is the right one).
"""
import argparse
import json
import os
import sys

import cv2
import numpy as np

TYPES = ["silhouette", "border", "crease", "material", "object"]
TOL = 2.0


def skeleton(mask):
    return cv2.ximgproc.thinning(mask.astype(np.uint8) * 255) > 0


def read_exr(path, names):
    import OpenImageIO as oiio
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise SystemExit(f"flicker: cannot open {path}: {oiio.geterror()}")
    spec = inp.spec()
    missing = [n for n in names if n not in spec.channelnames]
    if missing:
        raise SystemExit(f"flicker: {path} has no channel {', '.join(missing)}")
    pixels = inp.read_image(0, 0, 0, spec.nchannels, "float")
    inp.close()
    return np.stack([pixels[:, :, spec.channelnames.index(n)] for n in names], axis=-1)


def frame_motion(path):
    """(depth (H, W), motion to the next frame (H, W, 2) as (dx, dy) in columns and rows).

    Blender's Vector Z, W point from the pixel's place in the next frame back to this one, +W up
    the image: the pixel moves by (-Z, +W) in columns and rows. Measured on orbit_trio with
    --check-convention: Freestyle's flicker is 3.2 per 100 px with these signs, 3.7 with W's
    flipped, 30.2 and 33.2 with Z's flipped."""
    c = read_exr(path, ["ViewLayer.Depth.Z", "ViewLayer.Vector.Z", "ViewLayer.Vector.W"])
    return c[:, :, 0], np.stack([-c[:, :, 1], c[:, :, 2]], axis=-1)


def line_motion(points, depth, motion):
    """Motion of each line pixel: that of the nearest surface among its 3x3 neighbours."""
    h, w = depth.shape
    best = np.full(len(points), np.inf)
    out = np.zeros((len(points), 2), np.float32)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            y = np.clip(points[:, 0] + dy, 0, h - 1)
            x = np.clip(points[:, 1] + dx, 0, w - 1)
            d = depth[y, x]
            nearer = d < best
            best[nearer] = d[nearer]
            out[nearer] = motion[y[nearer], x[nearer]]
    return out


def nearest(mask):
    """Distance to the nearest True pixel of mask, and that pixel's (row, col), per pixel."""
    inv = (~mask).astype(np.uint8)
    dist, labels = cv2.distanceTransformWithLabels(inv, cv2.DIST_L2, 5, labelType=cv2.DIST_LABEL_PIXEL)
    ys, xs = np.nonzero(inv == 0)
    # labels number the zero pixels in scan order of the image: label k -> the k-th zero pixel.
    lut_y = np.zeros(labels.max() + 1, np.int64)
    lut_x = np.zeros(labels.max() + 1, np.int64)
    zero_labels = labels[ys, xs]
    lut_y[zero_labels], lut_x[zero_labels] = ys, xs
    return dist, lut_y[labels], lut_x[labels]


def pair(skel_a, skel_b, depth_a, motion_a, labels_a=None, labels_b=None, sign=(1, 1)):
    """Counts for frames a -> b: vanished, appeared, length a, length b, tracked, type changes."""
    h, w = skel_a.shape
    pts = np.argwhere(skel_a)
    mv = line_motion(pts, depth_a, motion_a) * np.array(sign, np.float32)
    to_y = np.rint(pts[:, 0] + mv[:, 1]).astype(np.int64)
    to_x = np.rint(pts[:, 1] + mv[:, 0]).astype(np.int64)
    inside = (to_y >= 0) & (to_y < h) & (to_x >= 0) & (to_x < w)
    moved = np.zeros_like(skel_a)
    moved[to_y[inside], to_x[inside]] = True
    # Pixels leaving the frame are not flicker; pixels of b that entered through the border are
    # excused the same way (their source lay outside a, within the frame's 2 px margin).
    dist_b, ny, nx = nearest(skel_b) if skel_b.any() else (np.full((h, w), np.inf), None, None)
    vanished = int((dist_b[to_y[inside], to_x[inside]] > TOL).sum())
    dist_moved = cv2.distanceTransform((~moved).astype(np.uint8), cv2.DIST_L2, 5) if moved.any() else np.full((h, w), np.inf)
    border = np.zeros((h, w), bool)
    border[:3, :], border[-3:, :], border[:, :3], border[:, -3:] = True, True, True, True
    appeared = int(((dist_moved > TOL) & skel_b & ~border).sum())
    tracked = changed = 0
    if labels_a is not None and ny is not None:
        ty, tx = to_y[inside], to_x[inside]
        ok = dist_b[ty, tx] <= TOL
        la = labels_a[pts[inside][ok][:, 0], pts[inside][ok][:, 1]]
        lb = labels_b[ny[ty[ok], tx[ok]], nx[ty[ok], tx[ok]]]
        tracked, changed = int(ok.sum()), int((la != lb).sum())
    return dict(vanished=vanished, appeared=appeared, len_a=int(skel_a.sum()), len_b=int(skel_b.sum()),
                tracked=tracked, changed=changed)


def summarise(pairs):
    pops = sum(p["vanished"] + p["appeared"] for p in pairs)
    length = sum((p["len_a"] + p["len_b"]) / 2 for p in pairs)
    tracked = sum(p["tracked"] for p in pairs)
    out = dict(flicker_per_100px=100.0 * pops / max(length, 1), vanished=sum(p["vanished"] for p in pairs),
               appeared=sum(p["appeared"] for p in pairs), mean_line_px=length / max(len(pairs), 1), pairs=len(pairs))
    if tracked:
        out["type_flicker_pct"] = 100.0 * sum(p["changed"] for p in pairs) / tracked
        out["tracked"] = tracked
    return out


def freestyle_lines(frame_dir):
    img = cv2.imread(os.path.join(frame_dir, "freestyle.png"), cv2.IMREAD_UNCHANGED)
    return img[:, :, 3].astype(np.float32) / 255 > 0.5


def our_lines(frame_dir, sets):
    """(ink mask, type label per pixel (-1 none)) of one frame."""
    import inkwell
    outputs = ["ink"] + ["ink." + t for t in TYPES]
    settings = {"read.camera": os.path.join(frame_dir, "camera.json"), "ink.width_px": 1}
    settings.update(sets)
    out = inkwell.run(DEFAULT_GRAPH, inputs={"read": os.path.join(frame_dir, "gbuffer.exr")}, outputs=outputs,
                      set=settings)
    ink = out["ink"] > 0.5
    per_type = np.stack([out["ink." + t] for t in TYPES], axis=-1)
    labels = np.where(ink, per_type.argmax(axis=-1), -1)
    return ink, labels


ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_GRAPH = os.path.join(ROOT, "samples", "graphs", "default.json")


def reference_scorer():
    """../shared/tools/ink_score.py (the reference F1, used as is), or None in a clone without
    ../shared (INKWELL_SHARED_DATA names its data folder)."""
    data = os.environ.get("INKWELL_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data"))
    path = os.path.join(data, "..", "tools", "ink_score.py")
    if not os.path.isfile(path):
        return None
    import importlib.util
    spec = importlib.util.spec_from_file_location("ink_score", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def measure_sequence(seq_dir, sets, check_convention=False):
    frames = sorted(d for d in os.listdir(seq_dir) if d.isdigit() and os.path.isdir(os.path.join(seq_dir, d)))
    if len(frames) < 2:
        raise SystemExit(f"flicker: {seq_dir} has fewer than two frame folders (0001/, 0002/, ...)")
    dirs = [os.path.join(seq_dir, f) for f in frames]
    motion = [frame_motion(os.path.join(d, "gbuffer.exr")) for d in dirs]
    ref = [freestyle_lines(d) for d in dirs]
    ours = [our_lines(d, sets) for d in dirs]
    ref_skel = [skeleton(r) for r in ref]
    our_skel = [skeleton(o[0]) for o in ours]
    result = {"frames": len(frames), "size": list(ref[0].shape[::-1])}
    if check_convention:
        result["convention"] = {}
        for sign in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
            pairs = [pair(ref_skel[t], ref_skel[t + 1], *motion[t], sign=sign) for t in range(len(dirs) - 1)]
            result["convention"]["dx*%+d dy*%+d" % sign] = round(summarise(pairs)["flicker_per_100px"], 3)
    result["freestyle"] = summarise([pair(ref_skel[t], ref_skel[t + 1], *motion[t]) for t in range(len(dirs) - 1)])
    result["inkwell"] = summarise([pair(our_skel[t], our_skel[t + 1], *motion[t], ours[t][1], ours[t + 1][1])
                                   for t in range(len(dirs) - 1)])
    scorer = reference_scorer()
    if scorer is not None:  # per-frame F1 against freestyle.png, as the golden scores are taken
        f1s = [scorer.score(o[0], r, TOL)["f1"] for o, r in zip(ours, ref)]
        result["inkwell"]["f1_mean"] = float(np.mean(f1s))
        result["inkwell"]["f1_min"] = float(np.min(f1s))
    result["settings"] = dict(sets, **{"ink.width_px": sets.get("ink.width_px", 1)})
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sequence")
    ap.add_argument("--json")
    ap.add_argument("--set", action="append", default=[], help="node.key=value for inkwell's graph")
    ap.add_argument("--check-convention", action="store_true")
    ap.add_argument("--baseline")
    a = ap.parse_args()
    sets = {}
    for s in a.set:
        if "=" not in s:
            raise SystemExit(f"flicker: --set {s}: expected node.key=value")
        k, v = s.split("=", 1)
        sets[k] = v
    r = measure_sequence(a.sequence, sets, a.check_convention)
    name = os.path.basename(os.path.normpath(a.sequence))
    for who in ("freestyle", "inkwell"):
        row = r[who]
        extra = ""
        if who == "inkwell":
            extra = f", type flicker {row['type_flicker_pct']:.2f} % of {row['tracked']} tracked, " + (
                f"F1 mean {row['f1_mean']:.3f} min {row['f1_min']:.3f}" if "f1_mean" in row
                else "F1 not scored (no ../shared/tools/ink_score.py)")
        print(f"{name} {who}: flicker {row['flicker_per_100px']:.2f} per 100 px of line "
              f"(appeared {row['appeared']}, vanished {row['vanished']}, mean line {row['mean_line_px']:.0f} px){extra}")
    if "convention" in r:
        print("convention (Freestyle's flicker per sign of the motion):", r["convention"])
    if a.json:
        with open(a.json, "w") as f:
            json.dump(r, f, indent=2)
    if a.baseline:
        return check_baseline(r, name, a.baseline)
    return 0


def check_baseline(r, name, path):
    with open(path) as f:
        base = json.load(f).get(name)
    if base is None:
        print(f"FAIL: {path} has no entry for {name}")
        return 1
    ours, ref, failures = r["inkwell"], r["freestyle"], []
    if abs(ref["flicker_per_100px"] - base["freestyle"]["flicker_per_100px"]) > 0.01:
        failures.append(f"Freestyle's flicker is {ref['flicker_per_100px']:.3f}, the baseline's "
                        f"{base['freestyle']['flicker_per_100px']:.3f}: the sequence or the measure changed")
    for key, slack in (("flicker_per_100px", 0.3), ("type_flicker_pct", 0.3)):
        if ours[key] > base["inkwell"][key] + slack:
            failures.append(f"inkwell {key} {ours[key]:.3f} > baseline {base['inkwell'][key]:.3f} + {slack}")
    if "f1_mean" not in ours:
        if os.environ.get("CI") == "true":
            failures.append("CI=true but ../shared/tools/ink_score.py is missing: the F1 was not scored")
        else:
            print("SKIP (F1 only): no ../shared/tools/ink_score.py in this clone; flicker checked")
    elif ours["f1_mean"] < base["inkwell"]["f1_mean"] - 0.005:
        failures.append(f"inkwell f1_mean {ours['f1_mean']:.4f} < baseline {base['inkwell']['f1_mean']:.4f} - 0.005")
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print(f"{name}: within the baseline of {path}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
