#!/usr/bin/python3
"""Every composite output stays what the recorded build wrote: the pixels of each output (SHA-1
of the decoded pixels, `iinfo --hash`, so PNG/EXR compression settings do not matter) of a grid
of parameter sets, CPU and GL backends, on the built-in sample and every public scene, against
same_outputs.sha1, recorded by running this script with --record on the build named in that
file's header. A refactoring must leave every line unchanged; a change of output that is meant
re-records the file and names the change in its commit.

  same_outputs.py INKWELL --scene NAME [--record FILE]

NAME is "sample" (samples/gbuffers, always present), "render" (the mesh sample scenes through
the toon and fur passes) or a folder of shared/data/scenes. Exits 1 on a difference, 77 when the
scene's data is missing (unless CI=true).
"""
import argparse, os, subprocess, sys, tempfile

SOURCE = os.environ.get("INKWELL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
HASHES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "same_outputs.sha1")

# name -> extra composite arguments. Each knob of ink_lines that picks a different code path.
CASES = {
    "default": [],
    "sobel5": ["--set", "ink.kernel=sobel5"],
    "prewitt3": ["--set", "ink.kernel=prewitt3"],
    "gooch": ["--set", "ink.preset=gooch"],
    "width5": ["--set", "ink.width_px=5"],
    "width40": ["--set", "ink.width_px=40"],
    "scaled": ["--set", "ink.width_px=2", "--set", "ink.width_ref_depth=6"],
    "rgba8": ["--set", "ink.format=rgba8"],
    "rgba16": ["--set", "ink.format=rgba16"],
    "span3": ["--set", "ink.crease_span_px=3", "--set", "ink.crease_deg=30"],
    "noids": ["--set", "ink.ids=false", "--set", "ink.depth_rel=0.05"],
}
# Cases whose "ink" output (the lines alone) is checked too, and the ones also run on GL.
INK_OUTPUT_CASES = ("default", "gooch")
GL_CASES = ("default", "gooch", "scaled")
GL_SCENES = ("sample", "open", "suzanne_trio")


def scene_inputs(name):
    """(gbuffer.exr, camera.json or None), or None when the scene is missing."""
    if name == "sample":
        g = os.path.join(SOURCE, "samples", "gbuffers", "suzanne_trio_480x270.exr")
        return g, os.path.join(SOURCE, "samples", "gbuffers", "suzanne_trio_480x270.camera.json")
    d = os.path.join(os.environ.get("INKWELL_SHARED_DATA", ""), "scenes", name)
    g, c = os.path.join(d, "gbuffer.exr"), os.path.join(d, "camera.json")
    if not os.path.isfile(g):
        return None
    return g, c if os.path.isfile(c) else None


def runs(name, cli, tmp):
    """Yield (key, command, output file) of every run for this scene."""
    if name == "render":
        yield "toon", [cli, "render", os.path.join(SOURCE, "samples", "scenes", "trio.json"), "--graph",
                       os.path.join(SOURCE, "samples", "graphs", "toon_scene.json")], "toon.exr"
        yield "fur", [cli, "render", os.path.join(SOURCE, "samples", "fur_bunny.json")], "fur.exr"
        return
    gbuffer, camera = scene_inputs(name)
    base = [cli, "composite", gbuffer] + (["--camera", camera] if camera else [])
    backends = ["cpu"] + (["gl"] if name in GL_SCENES else [])
    for backend in backends:
        for case, args in CASES.items():
            if backend == "gl" and case not in GL_CASES:
                continue
            outputs = ["image"] + (["ink"] if case in INK_OUTPUT_CASES else [])
            for output in outputs:
                key = f"{backend}.{case}.{output}"
                extra = ["--output", output] + (["--backend", "gl"] if backend == "gl" else [])
                yield key, base + args + extra, key + ".exr"


def pixel_hash(path):
    r = subprocess.run(["iinfo", "--hash", path], capture_output=True, text=True)
    for line in r.stdout.splitlines():
        if "SHA-1:" in line:
            return line.split("SHA-1:")[1].strip()
    raise RuntimeError(f"iinfo --hash {path}: no SHA-1 in {r.stdout!r} {r.stderr!r}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("--scene", required=True)
    ap.add_argument("--record", help="append this scene's hashes to FILE instead of checking")
    a = ap.parse_args()

    if a.scene not in ("sample", "render") and scene_inputs(a.scene) is None:
        if os.environ.get("CI") == "true":
            print(f"FAIL: CI=true but the shared scene {a.scene} is missing")
            return 1
        print(f"SKIP: shared scene {a.scene} not found; no ../shared in this clone")
        return 77
    expected = {}
    if not a.record:
        with open(HASHES) as f:
            for line in f:
                if line.strip() and not line.startswith("#"):
                    scene, key, sha = line.split()
                    if scene == a.scene:
                        expected[key] = sha
        if not expected:
            print(f"FAIL: {HASHES} has no line for scene {a.scene}")
            return 1
    got, failures = {}, []
    with tempfile.TemporaryDirectory() as tmp:
        for key, cmd, out in runs(a.scene, a.cli, tmp):
            out = os.path.join(tmp, out)
            bits = ["--bits", "32"] if cmd[1] == "composite" else []  # render writes half EXR
            # From the repository root, as scripts/quickstart.sh runs them: samples/fur_bunny.json
            # names its scene relative to the working directory.
            r = subprocess.run(cmd + ["-o", out] + bits, capture_output=True, text=True, cwd=SOURCE)
            if r.returncode != 0:
                failures.append(f"{key}: inkwell exited {r.returncode}: {r.stderr.strip()}")
                continue
            got[key] = pixel_hash(out)
            if not a.record:
                want = expected.get(key)
                status = "same" if want == got[key] else "DIFFERS"
                print(f"{a.scene} {key:28s} {status}")
                if want is None:
                    failures.append(f"{key}: no recorded hash")
                elif want != got[key]:
                    failures.append(f"{key}: pixels differ from the recorded build ({got[key]} vs {want})")
    if a.record:
        with open(a.record, "a") as f:
            for key, sha in got.items():
                f.write(f"{a.scene} {key} {sha}\n")
        print(f"recorded {len(got)} outputs of {a.scene}")
    else:
        for key in expected:
            if key not in got and not any(m.startswith(key + ":") for m in failures):
                failures.append(f"{key}: recorded but not run")
        print(f"{a.scene}: {len(got)} outputs compared")
    for msg in failures:
        print("FAIL:", msg)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
