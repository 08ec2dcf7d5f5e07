#!/usr/bin/python3
"""The CLI over a seeded table of hostile runs; every run must keep the promises of docs/robustness.md.

  hostile_cli.py INKWELL [--cases N] [--seed S] [--jobs J] [--max-rss-mib M] [--keep DIR]

Cases (one per draw of the seeded generator, the kinds in turn):
  exr       synthetic G-buffers written here: sizes 1x1 to 100000x1 and 1x20000, float or half,
            a random subset of Blender's channels, depth / normal / id values drawn from finite,
            NaN, +-Inf, 0, negative, denormal, 1e30 and huge ones;
  damaged   the sample G-buffer truncated at a random length or with random bytes flipped;
  camera    the sample camera.json with keys removed, values replaced (0, -1, 1e999, strings,
            arrays), or a key given twice;
  set       composite with --set values out of range or of the wrong type on the default graph;
  collide   -o, --metrics or a frame pattern pointing at an input (the EXR, camera or graph);
  scene     render of a one-triangle scene JSON with hostile materials, lights, transforms and
            meshes (empty, degenerate, NaN vertices, indices out of range), some placed 2,000 or
            16,000 times.
For each run: exit code 0, 2 or 3 (never 4, never a signal), within --timeout seconds; every
input byte-identical afterwards; every EXR written finite in every channel; no temporary file
left; peak memory (the child's max RSS) under --max-rss-mib. Prints one line per kind (runs,
exit codes, the largest RSS) and each broken promise with the case that broke it; exits 1 if any.
"""
import argparse
import concurrent.futures as cf
import hashlib
import json
import os
import random
import resource
import shutil
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np

try:
    import OpenImageIO as oiio
except ImportError:  # Debian: python3-openimageio (scripts/setup.sh installs it)
    print("SKIP: python3-openimageio missing")
    sys.exit(77)

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAMPLE_EXR = os.path.join(SRC, "samples/gbuffers/suzanne_trio_480x270.exr")
SAMPLE_CAMERA = os.path.join(SRC, "samples/gbuffers/suzanne_trio_480x270.camera.json")
DEFAULT_GRAPH = os.path.join(SRC, "samples/graphs/default.json")
KINDS = ["exr", "damaged", "camera", "set", "collide", "scene"]

HOSTILE_FLOATS = [float("nan"), float("inf"), -float("inf"), 0.0, -1.0, 1e-40, 1e-38, 1e30, 3e38, -3e38, 1e10]


def write_exr(path, w, h, channels, half):
    """channels: name -> float32 array (h, w). Written by OpenImageIO, one part, scanlines."""
    names = list(channels)
    data = np.stack([channels[n] for n in names], axis=-1).astype(np.float32)
    spec = oiio.ImageSpec(w, h, len(names), oiio.HALF if half else oiio.FLOAT)
    spec.channelnames = tuple(names)
    out = oiio.ImageOutput.create(path)
    if not out or not out.open(path, spec):
        raise RuntimeError("cannot write " + path)
    out.write_image(data)
    out.close()


def draw_plane(rng, shape, base):
    a = np.full(shape, base, np.float32) if np.isscalar(base) else base.astype(np.float32)
    mode = rng.choice(["clean", "sprinkle", "constant"])
    if mode == "sprinkle":
        n = max(1, a.size // rng.choice([2, 10, 1000]))
        idx = rng.sample(range(a.size), min(n, a.size))
        flat = a.reshape(-1)
        for i in idx:
            flat[i] = rng.choice(HOSTILE_FLOATS)
    elif mode == "constant":
        a[...] = rng.choice(HOSTILE_FLOATS)
    return a


def case_exr(rng, d):
    w, h = rng.choice([(1, 1), (1, 7), (7, 1), (3, 2), (64, 48), (100000, 1), (1, 20000), (33, 17)])
    ch = {}
    depth = np.fromfunction(lambda y, x: 2.0 + 0.01 * x + 0.02 * y, (h, w), dtype=np.float32)
    depth[(np.arange(h)[:, None] + np.arange(w)[None, :]) % 7 == 0] = 1e10
    keep = rng.sample(["depth", "normal", "ids", "combined"], rng.randint(1, 4))
    if "depth" in keep:
        ch["ViewLayer.Depth.Z"] = draw_plane(rng, (h, w), depth)
    if "normal" in keep:
        for i, c in enumerate("XYZ"):
            ch["ViewLayer.Normal." + c] = draw_plane(rng, (h, w), 0.57 if i < 2 else 0.6)
    if "ids" in keep:
        ids = np.fromfunction(lambda y, x: 1 + (x // 5) % 3, (h, w), dtype=np.float32)
        ch["ViewLayer.IndexOB.X"] = draw_plane(rng, (h, w), ids)
        ch["ViewLayer.IndexMA.X"] = draw_plane(rng, (h, w), ids)
    if "combined" in keep:
        for c in "RGBA":
            ch["ViewLayer.Combined." + c] = draw_plane(rng, (h, w), 0.5)
    exr = os.path.join(d, "in", "g.exr")
    write_exr(exr, w, h, ch, rng.random() < 0.3)
    out = rng.choice(["o.png", "o.exr", "o.tif"])
    args = ["composite", exr, "-o", os.path.join(d, "out", out)]
    if rng.random() < 0.5:
        args += ["--output", rng.choice(["all", "ink", "ink.crease", "beauty"])] if out == "o.exr" else []
    if rng.random() < 0.3:
        args += ["--set", "ink.width_ref_depth=%g" % rng.choice([1, 100, 1e-30])]
    return args, f"{w}x{h} {sorted(keep)}"


def case_damaged(rng, d):
    data = bytearray(open(SAMPLE_EXR, "rb").read())
    if rng.random() < 0.5:
        data = data[: rng.randrange(0, len(data))]
        what = f"truncated to {len(data)} bytes"
    else:
        n = rng.choice([1, 4, 64])
        lo = rng.choice([0, 0, 400])  # often the header
        for _ in range(n):
            i = rng.randrange(lo, min(len(data), lo + rng.choice([400, len(data)])))
            data[i] ^= 1 << rng.randrange(8)
        what = f"{n} bits flipped from byte {lo}"
    exr = os.path.join(d, "in", "g.exr")
    open(exr, "wb").write(bytes(data))
    verb = rng.choice(["composite", "info"])
    args = [verb, exr] + (["-o", os.path.join(d, "out", "o.png")] if verb == "composite" else ["--decode"])
    return args, what


def mutate_json(rng, j, depth=0):
    """One random mutation somewhere in j (a dict or list), in place."""
    keys = list(j.keys()) if isinstance(j, dict) else list(range(len(j)))
    if not keys:
        return
    k = rng.choice(keys)
    v = j[k]
    if isinstance(v, (dict, list)) and v and rng.random() < 0.6 and depth < 4:
        return mutate_json(rng, v, depth + 1)
    choice = rng.random()
    if choice < 0.2 and isinstance(j, dict):
        del j[k]
    else:
        j[k] = rng.choice([0, -1, 1e308, -1e308, 1e-320, "x", [], {}, [1], None, True, 2 ** 40, 0.5])


def case_camera(rng, d):
    cam = json.load(open(SAMPLE_CAMERA))
    for _ in range(rng.randint(1, 3)):
        mutate_json(rng, cam)
    text = json.dumps(cam)
    r = rng.random()
    if r < 0.15:
        text = text.replace('"clip_start"', '"clip_start": 1, "clip_start"', 1)
    elif r < 0.3:
        text = text.replace("0.1", "1e999", 1)
    elif r < 0.4:
        text = text[: rng.randrange(len(text))]
    path = os.path.join(d, "in", "cam.json")
    open(path, "w").write(text)
    exr = os.path.join(d, "in", "g.exr")
    shutil.copy(SAMPLE_EXR, exr)
    return ["composite", exr, "--camera", path, "-o", os.path.join(d, "out", "o.png")], text[:160]


SET_KEYS = ["ink.crease_deg", "ink.width_px", "ink.depth_rel", "ink.crease_span_px", "ink.border_facing",
            "ink.width_ref_depth", "ink.kernel", "ink.format", "ink.crease", "ink.preset", "ink.crease_color",
            "over.opacity", "nonode.x", "ink.nokey", "read.background_depth", "read.max_pixels"]
SET_VALUES = ["nan", "inf", "-inf", "1e999", "-1", "0", "1e9", "1e-45", "x", "", "true", "[45]", "1,2",
              "1,1,1", "sobel5", "rgba8", "3", "0.5", "-0", "2147483648"]


def case_set(rng, d):
    exr = os.path.join(d, "in", "g.exr")
    shutil.copy(SAMPLE_EXR, exr)
    sets = []
    for _ in range(rng.randint(1, 3)):
        sets += ["--set", rng.choice(SET_KEYS) + "=" + rng.choice(SET_VALUES)]
    out = rng.choice(["o.png", "o.exr"])
    return ["composite", exr, "-o", os.path.join(d, "out", out)] + sets, " ".join(sets)


def case_collide(rng, d):
    exr = os.path.join(d, "in", "g.exr")
    cam = os.path.join(d, "in", "g.camera.json")
    graph = os.path.join(d, "in", "g.json")
    shutil.copy(SAMPLE_EXR, exr)
    shutil.copy(SAMPLE_CAMERA, cam)
    shutil.copy(DEFAULT_GRAPH, graph)
    os.symlink(exr, os.path.join(d, "in", "link.exr"))
    r = rng.randrange(6)
    if r == 0:
        args = ["composite", exr, "-o", os.path.join(d, "in", "link.exr")]
    elif r == 1:
        args = ["composite", exr, "--camera", cam, "--graph", graph, "-o", os.path.join(d, "in", ".", "g.exr")]
    elif r == 2:
        onto = rng.choice([cam, graph])  # each an input of this run
        args = ["sweep", exr, "--camera", cam, "--graph", graph, "--vary", "ink.crease_deg=30,60", "-o",
                os.path.join(d, "out", "s.png"), "--metrics", onto]
    elif r == 3:
        args = ["sweep", exr, "--graph", graph, "--vary", "ink.crease_deg=30,60", "-o", graph.replace(".json", ".png"),
                "--metrics", graph]
    elif r == 4:
        shutil.copy(SAMPLE_EXR, os.path.join(d, "in", "s.10.exr"))
        shutil.copy(SAMPLE_EXR, os.path.join(d, "in", "s.0.exr"))
        args = ["composite", os.path.join(d, "in", "s.#.exr"), "--frames", "0,10", "-o", os.path.join(d, "in", "s.1#.exr")]
    else:
        pad = rng.choice([32, 40, 255, 256])
        shutil.copy(SAMPLE_EXR, os.path.join(d, "in", "f.%0*d.exr" % (4, 1)))
        args = ["composite", os.path.join(d, "in", "f.####.exr"), "--frames", "1-3",
                "-o", os.path.join(d, "out", "o.%0" + str(pad) + "d.png")]
    return args, " ".join(a.replace(d, "D") for a in args)


def case_scene(rng, d):
    obj_kind = rng.choice(["tri", "empty", "degenerate", "nan", "bad_index", "many"])
    obj = {
        "tri": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        "empty": "",
        "degenerate": "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\nf 1 1 1\n",
        "nan": "v nan 0 0\nv 1 inf 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n",
        "bad_index": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\nf 0 1 2\nf -7 1 2\n",
        "many": "".join("v %d 0 0\nv %d 1 0\nv %d 0 1\n" % (i, i, i) for i in range(50)) +
                "".join("f %d %d %d\n" % (3 * i + 1, 3 * i + 2, 3 * i + 3) for i in range(50)),
    }[obj_kind]
    open(os.path.join(d, "in", "m.obj"), "w").write(obj)
    scene = {"meshes": [{"file": "m.obj", "transform": {"translate": [0, 0, -3]}}],
             "materials": [{"name": "default", "base_color": [0.5, 0.5, 0.5]}],
             "lights": [{"type": "sun", "direction": [0, 0, 1]}],
             "camera": {"eye": [0, 0, 2], "target": [0, 0, -3], "fov_y_deg": 40, "size": [64, 48]}}
    for _ in range(rng.randint(0, 2)):
        mutate_json(rng, scene)
    if obj_kind in ("tri", "many") and isinstance(scene.get("meshes"), list) and scene["meshes"] and \
            rng.random() < 0.3:
        # The file placed thousands of times: instances cost what their triangles cost.
        n = rng.choice([2000, 16000])
        first = scene["meshes"][0]
        scene["meshes"] = [dict(first, transform={"translate": [(i % 127) * 0.01, (i // 127) * 0.01, -3]})
                           if isinstance(first, dict) else first for i in range(n)]
        obj_kind += f" x{n}"
    path = os.path.join(d, "in", "scene.json")
    open(path, "w").write(json.dumps(scene))
    return ["render", path, "-o", os.path.join(d, "out", "g.exr")], obj_kind + " " + json.dumps(scene)[:120]


GENERATORS = {"exr": case_exr, "damaged": case_damaged, "camera": case_camera, "set": case_set,
              "collide": case_collide, "scene": case_scene}


def digest_tree(root):
    out = {}
    for base, _, files in os.walk(root):
        for f in files:
            p = os.path.join(base, f)
            if os.path.islink(p):
                continue
            out[os.path.relpath(p, root)] = hashlib.sha1(open(p, "rb").read()).hexdigest()
    return out


def non_finite_in(path):
    inp = oiio.ImageInput.open(path)
    if not inp:
        return f"{path}: unreadable EXR written"
    bad = []
    subimage = 0
    while inp.seek_subimage(subimage, 0):
        px = inp.read_image(oiio.FLOAT)
        if px is not None and not np.all(np.isfinite(px)):
            bad.append(f"part {subimage}: {int(np.sum(~np.isfinite(px)))} non-finite values")
        subimage += 1
    inp.close()
    return "; ".join(bad)


def run_case(cli, kind, index, seed, root, timeout, keep):
    rng = random.Random(f"{seed}/{kind}/{index}")
    d = os.path.join(root, f"{kind}_{index}")
    os.makedirs(os.path.join(d, "in"))
    os.makedirs(os.path.join(d, "out"))
    args, what = GENERATORS[kind](rng, d)
    before = digest_tree(os.path.join(d, "in"))
    start = time.monotonic()
    proc = subprocess.Popen([cli] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=d)
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return kind, None, 0, [f"{kind} {index}: no answer within {timeout} s: {what}"]
    rss_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # the largest child so far
    problems = []
    rc = proc.returncode
    tag = f"{kind} {index} ({what})"
    if rc < 0:
        problems.append(f"{tag}: killed by signal {-rc}")
    elif rc not in (0, 2, 3):
        problems.append(f"{tag}: exit {rc}: {err.decode(errors='replace').strip()[:300]}")
    if rc in (2, 3) and not err.strip():
        problems.append(f"{tag}: exit {rc} without a message")
    after = digest_tree(os.path.join(d, "in"))
    if after != before:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        problems.append(f"{tag}: inputs changed or added: {changed}")
    for base, _, files in os.walk(d):
        for f in files:
            p = os.path.join(base, f)
            if ".tmp" in f or ".old-" in f:
                problems.append(f"{tag}: temporary file left: {os.path.relpath(p, d)}")
            elif f.endswith(".exr") and base.endswith("out"):
                bad = non_finite_in(p)
                if bad:
                    problems.append(f"{tag}: {os.path.relpath(p, d)}: {bad}")
    if not keep:
        shutil.rmtree(d, ignore_errors=True)
    else:
        print(" ".join([cli] + args) + "\n" + err.decode(errors="replace"))
    return kind, rc, time.monotonic() - start, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("--cases", type=int, default=240)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--max-rss-mib", type=float, default=2048)
    ap.add_argument("--keep", default="", help="work folder to use (kept); default a temporary one")
    ap.add_argument("--only", default="", help="KIND:INDEX: that one case, its folder kept under --keep")
    a = ap.parse_args()
    root = a.keep or tempfile.mkdtemp(prefix="inkwell_hostile_")
    os.makedirs(root, exist_ok=True)
    # Each run lives under an address-space limit well above the RSS bound: an allocation that
    # runs away fails inside the process (exit 3 "out of memory") instead of taking the machine.
    limit = int(8 * 1024 ** 3)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    jobs = [(KINDS[i % len(KINDS)], i // len(KINDS)) for i in range(a.cases)]
    if a.only:
        kind, index = a.only.split(":")
        jobs = [(kind, int(index))]
    results = []
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(run_case, a.cli, k, i, a.seed, root, a.timeout, bool(a.only)) for k, i in jobs]
        for f in futures:
            results.append(f.result())
    problems = [p for r in results for p in r[3]]
    for kind in KINDS:
        rows = [r for r in results if r[0] == kind]
        codes = {}
        for r in rows:
            codes[r[1]] = codes.get(r[1], 0) + 1
        code_text = ", ".join(f"exit {c}: {n}" for c, n in sorted(codes.items(), key=lambda x: str(x[0])))
        slowest = max((r[2] for r in rows), default=0)
        print(f"hostile {kind:8s} {len(rows):4d} runs  {code_text}  slowest {slowest:.1f} s")
    rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"hostile: {len(results)} runs (seed {a.seed}), largest child RSS {rss:.0f} MiB (bound {a.max_rss_mib:.0f})")
    if rss > a.max_rss_mib:
        problems.append(f"a run peaked at {rss:.0f} MiB, above the bound {a.max_rss_mib:.0f} MiB")
    if not a.keep:
        shutil.rmtree(root, ignore_errors=True)
    for p in problems:
        print("FAIL: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
