#!/usr/bin/python3
"""Scores inkwell's ink per edge type on scene folders, with ../shared/tools' own scorers.

For each scene folder (gbuffer.exr, camera.json, freestyle.png, freestyle_<type>.png) it runs
`inkwell composite` once (every ink.<type> output as EXR layers), then
  - ink_types_score.py: per-type F1, label accuracy, label changes per 100 px, speckle;
  - ink_score.py: the total ink (every type but intersection, which Freestyle has no type for)
    against freestyle.png.
The rules are those scripts' own (their headers state them); nothing is re-implemented here.
Scenes: the folders given, plus --public ($INKWELL_SHARED_DATA/scenes) and --corpus (tests/scenes).

Usage: score_ink_types.py --cli build/ci/compositor/inkwell [--public] [--corpus] [SCENE_DIR...]
           [--set node.key=value ...] [--json out.json] [--check published.json [--drop 0.01]]
--check fails (exit 1) when a figure of a published scene drops more than --drop below the
published one: total F1, label accuracy, and the F1 of every type with at least 200 reference
pixels; or when its speckle (skeleton pieces under 4 px) rises more than SPECKLE_RISE above the
published count. Exits 77 without the shared tools (1 under CI=true).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

TYPES = ["silhouette", "border", "crease", "material", "object"]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MIN_REF_PX = 200  # a type is checked on a scene where its reference has at least this many pixels
SPECKLE_RISE = 2  # fragments a scene may gain over the published count (a line split by one pixel adds 1-2)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.exit("score_ink_types: command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-2000:]))
    return p.stdout


def ink_outputs(cli):
    """The ink outputs this build has: ink.intersection only where the detector draws it."""
    help_text = run([cli, "composite", "--help"])
    return [t for t in TYPES + ["intersection"] if "ink." + t in help_text]


def score_scene(a, scene, outdir, types):
    base = [a.cli, "composite", os.path.join(scene, "gbuffer.exr"), "--camera", os.path.join(scene, "camera.json")]
    for s in a.set:
        base += ["--set", s]
    t0 = time.perf_counter()
    run(base + ["--output", ",".join("ink." + t for t in types), "-o", os.path.join(outdir, "all.exr")])
    seconds = time.perf_counter() - t0
    for t in types:
        run(["oiiotool", os.path.join(outdir, "all.exr"), "--ch", "ink.%s" % t,
             "-d", "uint8", "-o", os.path.join(outdir, "ink.%s.png" % t)])
    res = json.loads(run(["/usr/bin/python3", os.path.join(a.tools, "ink_types_score.py"),
                          os.path.join(outdir, "ink.{type}.png"), scene, "--json"]))
    # Total ink without the intersection type: the union of the Freestyle-comparable types.
    union = os.path.join(outdir, "ink_total.png")
    cmd = ["oiiotool"] + [os.path.join(outdir, "ink.%s.png" % t) for t in types if t != "intersection"]
    cmd += ["--max"] * (len([t for t in types if t != "intersection"]) - 1) + ["-o", union]
    run(cmd)
    total = run(["/usr/bin/python3", os.path.join(a.tools, "ink_score.py"), union,
                 os.path.join(scene, "freestyle.png"), "--json"])
    res["total"] = json.loads(total)
    res["seconds"] = seconds
    return res


def checked_figures(r):
    """(name, value) of the figures --check compares."""
    out = [("total F1", r["total"]["f1"]), ("label accuracy", r["label_acc"])]
    out += [("%s F1" % t, v["f1"]) for t, v in sorted(r["types"].items()) if v["ref_px"] >= MIN_REF_PX]
    return out


def check(results, published_path, drop):
    with open(published_path) as f:
        published = json.load(f)
    failures = []
    for scene, pub in sorted(published.items()):
        if scene not in results:
            failures.append("%s: published but not scored" % scene)
            continue
        now = dict(checked_figures(results[scene]))
        for name, value in checked_figures(pub):
            if name in now and now[name] < value - drop:
                failures.append("%s: %s %.3f, published %.3f" % (scene, name, now[name], value))
        speckle, published_speckle = results[scene]["speckle"]["ours"], pub["speckle"]["ours"]
        if speckle > published_speckle + SPECKLE_RISE:
            failures.append("%s: speckle %d, published %d" % (scene, speckle, published_speckle))
    for f in failures:
        print("FAIL:", f)
    print("checked %d scenes against %s: %s" % (len(published), published_path,
                                                 "%d drops" % len(failures) if failures else "no figure dropped"))
    return 1 if failures else 0


def scene_dirs(root):
    return [os.path.join(root, n) for n in sorted(os.listdir(root))
            if os.path.isfile(os.path.join(root, n, "freestyle_silhouette.png"))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True)
    data = os.environ.get("INKWELL_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--tools", default=os.path.join(data, "..", "tools"))
    ap.add_argument("--public", action="store_true")
    ap.add_argument("--corpus", action="store_true")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--json")
    ap.add_argument("--check")
    ap.add_argument("--drop", type=float, default=0.01)
    ap.add_argument("scenes", nargs="*")
    a = ap.parse_args()
    if not os.path.isfile(os.path.join(a.tools, "ink_types_score.py")) or (
            a.public and not os.path.isdir(os.path.join(data, "scenes"))):
        if os.environ.get("CI") == "true":
            print("FAIL: CI=true but the shared tools or scenes are missing (%s)" % data)
            return 1
        print("SKIP: shared tools or scenes not found (%s); no ../shared in this clone" % data)
        return 77
    scenes = list(a.scenes)
    if a.public:
        scenes += scene_dirs(os.path.join(data, "scenes"))
    if a.corpus:
        scenes += scene_dirs(os.path.join(ROOT, "tests", "scenes"))
    types = ink_outputs(a.cli)
    out = {}
    for scene in scenes:
        name = os.path.basename(os.path.normpath(scene))
        with tempfile.TemporaryDirectory(prefix="inkwell_types_") as d:
            r = score_scene(a, scene, d, types)
        out[name] = r
        ty = r["types"]
        print("%-20s total %.3f  sil %.3f  bor %.3f (%d/%d)  cre %.3f (%d/%d)  mat %.3f  acc %.3f  "
              "flips %.1f/%.1f  speckle %d/%d  %.2fs" % (
                  name, r["total"]["f1"], ty["silhouette"]["f1"], ty["border"]["f1"], ty["border"]["ours_px"],
                  ty["border"]["ref_px"], ty["crease"]["f1"], ty["crease"]["ours_px"], ty["crease"]["ref_px"],
                  ty["material"]["f1"], r["label_acc"], r["flips_per_100"]["ours"], r["flips_per_100"]["ref"],
                  r["speckle"]["ours"], r["speckle"]["ref"], r["seconds"]), flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1, sort_keys=True)
    return check(out, a.check, a.drop) if a.check else 0


if __name__ == "__main__":
    sys.exit(main())
