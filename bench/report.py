#!/usr/bin/python3
"""What accuracy costs in time: one run that measures every accuracy/time knob of inkwell side
by side with the physical floors and the peer tools, and writes report/README.md plus PNG plots.

Usage (from the repository root, after a Release build; bench/report.sh does both):
    /usr/bin/python3 bench/report.py [--build build/release] [--data ../shared/data] [--out report]
        [--frames 100]

Every number comes from this run on this machine: nothing is copied in. Times are wall clock
on a shared machine: each is the median of several runs, and ratios are taken between runs made
back to back. No figure here is asserted anywhere (STYLE.md section 7). Needs Debian's
python3-opencv, python3-numpy, python3-openimageio and python3-matplotlib.
"""
import argparse
import csv
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("report.py: needs matplotlib (apt-get install python3-matplotlib)")
import numpy as np
import OpenImageIO as oiio

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, **kw):
    """Runs cmd (a list), returns (seconds, stdout+stderr). Raises with the output on failure."""
    t0 = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-3000:]))
    return dt, p.stdout


def timed(cmd, repeat=3, **kw):
    """Median wall time in ms of `repeat` runs of cmd."""
    return statistics.median(run(cmd, **kw)[0] for _ in range(repeat)) * 1000.0


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


class Report:
    def __init__(self, args):
        self.a = args
        self.cli = os.path.join(args.build, "compositor", "inkwell")
        self.bench = os.path.join(args.build, "bench")
        self.tmp = tempfile.mkdtemp(prefix="inkwell_report_")
        self.md = []
        self.pareto = {}  # knob -> [(label, ms, error)]
        os.makedirs(args.out, exist_ok=True)

    def scenes(self, size=(960, 540)):
        root = os.path.join(self.a.data, "scenes")
        out = []
        for name in sorted(os.listdir(root)):
            d = os.path.join(root, name)
            if not os.path.exists(os.path.join(d, "freestyle.png")):
                continue
            spec = oiio.ImageInput.open(os.path.join(d, "freestyle.png"))
            w, h = spec.spec().width, spec.spec().height
            spec.close()
            if (w, h) == size:
                out.append((name, d))
        return out

    def section(self, title, text=""):
        self.md.append("\n## " + title + "\n")
        if text:
            self.md.append(text.strip() + "\n")

    # --- knobs through `inkwell sweep`: F1 and in-memory ink time per value, per scene -----
    def sweep_knob(self, key, values, title, note, warm_each=False):
        rows, per_value = [], {v: [] for v in values}
        for name, d in self.scenes():
            metrics = os.path.join(self.tmp, "sweep_%s_%s.csv" % (key.replace(".", "_"), name))
            # The first combination of a sweep pays one-time costs (thread pools, first-touch
            # pages): a warm-up copy of the first value goes first and is dropped. warm_each:
            # every value pays its own (the GL backend makes a context and builds programs), so
            # all values run once as warm-up first.
            warm = values if warm_each else [values[0]]
            run([self.cli, "sweep", os.path.join(d, "gbuffer.exr"), "--camera", os.path.join(d, "camera.json"),
                 "--vary", "%s=%s" % (key, ",".join(warm + values)), "-o", os.path.join(self.tmp, "sheet.png"),
                 "--ref", os.path.join(d, "freestyle.png"), "--output", "ink", "--metrics", metrics])
            for r in read_csv(metrics)[len(warm):]:
                per_value[r[key]].append((float(r["f1"]), float(r["ms"])))
                rows.append((name, r[key], "%.3f" % float(r["f1"]), "%.1f" % float(r["ms"])))
        summary = []
        for v in values:
            f1 = statistics.mean(x[0] for x in per_value[v])
            ms = statistics.mean(x[1] for x in per_value[v])
            summary.append((v, "%.3f" % f1, "%.1f" % ms))
            self.pareto.setdefault(title, []).append((v, ms, 1 - f1))
        self.section(title, note)
        self.md.append("Mean over the public scenes at 960×540 (F1 against Freestyle, ink time in memory "
                       "as `inkwell sweep` measures it):\n")
        self.md.append(md_table([key, "mean F1", "mean ink ms"], summary))
        self.md.append("\n<details><summary>per scene</summary>\n\n" +
                       md_table(["scene", key, "F1", "ink ms"], rows) + "\n\n</details>\n")
        return per_value

    def backend_difference(self):
        """Max |coverage difference| between the CPU and GLSL ink, per scene (32-bit EXR outputs)."""
        rows = []
        for name, d in self.scenes():
            planes = []
            for backend in ("cpu", "gl"):
                out = os.path.join(self.tmp, "ink_%s_%s.exr" % (name, backend))
                run([self.cli, "composite", os.path.join(d, "gbuffer.exr"), "--camera",
                     os.path.join(d, "camera.json"), "-o", out, "--output", "ink", "--bits", "32",
                     "--backend", backend])
                planes.append(oiio.ImageBuf(out).get_pixels(oiio.FLOAT))
            diff = np.abs(planes[0] - planes[1])
            rows.append((name, "%.2e" % diff.max(), int((diff > 0.5).sum())))
        self.md.append("\nCPU vs GLSL ink coverage on the same inputs (32-bit EXR):\n")
        self.md.append(md_table(["scene", "max abs difference", "pixels differing by > 0.5"], rows))

    # --- G-buffer format: ink from packed planes, the encode apart -------------------------
    def packed_ink_time(self):
        rows, ratios = [], {}
        for name, d in self.scenes():
            _, out = run([os.path.join(self.bench, "inkwell_bench_packed_ink"), os.path.join(d, "gbuffer.exr"),
                          os.path.join(d, "camera.json")])
            for line in out.splitlines():
                if not line.startswith("packed_ink "):
                    continue
                kv = dict(t.split("=", 1) for t in line.split()[2:])
                ratios.setdefault(kv["format"], []).append(float(kv["ratio"]))
                rows.append((name, kv["format"], kv["encode_ms"], kv["decode_ms"], kv["ink_ms"], kv["ratio"],
                             "%s / %s" % (kv["target_bytes_px"], kv["memory_bytes_px"]), kv["depth_step_rel"]))
        summary = [(f, "%.3f" % statistics.mean(v), "%.3f" % max(v)) for f, v in ratios.items()]
        self.md.append("\nInk from the packed planes, in memory (`inkwell_bench_packed_ink`, 960×540, medians of 6 "
                       "alternated rounds): ink ms = decode (`unpack_gbuffer`) + `detect_ink` on what it "
                       "decodes; float32 = `detect_ink` on the float planes. The encode is the simulation of "
                       "a renderer writing the target, apart. Bytes per pixel of normal + depth: the target's / "
                       "as held in memory (PackedGBuffer keeps rgba8 codes in 16-bit words). Target: ratio <= 1.0.\n")
        self.md.append(md_table(["ink.format", "mean ratio to float32", "worst scene"], summary))
        self.md.append("\n<details><summary>per scene</summary>\n\n" +
                       md_table(["scene", "format", "encode ms", "decode ms", "ink ms", "ratio", "bytes/px",
                                 "depth step (rel.)"], rows) + "\n\n</details>\n")

    # --- G-buffer format: depth error and render time of our own G-buffer pass ---------------
    def format_depth_error(self):
        rows = []
        for name, d in self.scenes():
            depth = {}
            for fmt in ("float32", "rgba16", "rgba8"):
                out = os.path.join(self.tmp, "render_%s_%s.exr" % (name, fmt))
                ms = timed([self.cli, "render", os.path.join(d, "scene.json"), "-o", out, "--format", fmt], 3)
                buf = oiio.ImageBuf(out)
                names = list(buf.spec().channelnames)
                z = [i for i, c in enumerate(names) if c.endswith("Depth.Z") or c in ("Z", "depth.Z")]
                px = buf.get_pixels(oiio.FLOAT)
                depth[fmt] = (px[:, :, z[0]], ms)
            ref = depth["float32"][0]
            valid = ref < 1e9
            for fmt in ("float32", "rgba16", "rgba8"):
                z, ms = depth[fmt]
                both = valid & (z < 1e9)
                rel = np.abs(z[both] - ref[both]) / ref[both]
                rows.append((name, fmt, "%.2e" % np.median(rel), "%.2e" % np.percentile(rel, 99), "%.0f" % ms))
        self.md.append("\nDepth decoded from each G-buffer pass target against the float32 target "
                       "(our own render of scene.json; relative error where both hit), and the "
                       "whole `inkwell render` process time (median of 3):\n")
        self.md.append(md_table(["scene", "format", "median rel. depth error", "p99", "render ms"], rows))

    # --- supersampling: render k x, ink at k x width, area-downsample, score ------------------
    def supersampling(self):
        score = os.path.join(os.path.dirname(self.a.data), "tools", "ink_score.py")
        rows, agg = [], {}
        for name, d in self.scenes():
            for k in (1, 2, 3):
                g = os.path.join(self.tmp, "ss_%s_%d.exr" % (name, k))
                cam = g.replace(".exr", ".camera.json")
                ink = os.path.join(self.tmp, "ss_%s_%d.png" % (name, k))
                t_render, _ = run([self.cli, "render", os.path.join(d, "scene.json"), "-o", g, "--size",
                                   "%dx%d" % (960 * k, 540 * k)])
                t_ink, _ = run([self.cli, "composite", g, "--camera", cam, "-o", ink, "--output", "ink",
                                "--set", "ink.width_px=%g" % (2 * k)])
                import cv2
                img = cv2.imread(ink, cv2.IMREAD_GRAYSCALE)
                small = cv2.resize(img, (960, 540), interpolation=cv2.INTER_AREA)
                down = os.path.join(self.tmp, "ss_%s_%d_down.png" % (name, k))
                cv2.imwrite(down, small)
                _, out = run(["/usr/bin/python3", score, down, os.path.join(d, "freestyle.png")])
                m = re.search(r"f1=([0-9.]+)", out)
                f1 = float(m.group(1)) if m else float("nan")
                ms = (t_render + t_ink) * 1000
                rows.append((name, "%d×" % k, "%.3f" % f1, "%.0f" % ms))
                agg.setdefault(k, []).append((f1, ms))
        summary = [("%d×" % k, "%.3f" % statistics.mean(x[0] for x in v), "%.0f" % statistics.mean(x[1] for x in v))
                   for k, v in sorted(agg.items())]
        for k, v in sorted(agg.items()):
            self.pareto.setdefault("supersampling", []).append(
                ("%dx" % k, statistics.mean(x[1] for x in v), 1 - statistics.mean(x[0] for x in v)))
        self.section("Supersampling",
                     "The scene rendered by our G-buffer pass at k × 960×540, inked at k × the line width, "
                     "area-averaged back to 960×540 and scored by `ink_score.py` against Freestyle. Time = the "
                     "`render` and `composite` processes, whole.")
        self.md.append(md_table(["supersampling", "mean F1", "mean ms"], summary))
        self.md.append("\n<details><summary>per scene</summary>\n\n" +
                       md_table(["scene", "k", "F1", "ms"], rows) + "\n\n</details>\n")

    def silhouettes(self):
        _, out = run([os.path.join(self.bench, "inkwell_bench_silhouette"), self.a.data])
        table = "\n".join(l for l in out.splitlines() if l.startswith("|"))
        cols, per_scene = {}, {}
        for line in out.splitlines():
            p = line.split()
            if len(p) >= 11 and p[1] in ("surface_angle", "backface_bias", "shell", "edge_expansion",
                                         "image_space", "explicit_edges"):
                cols.setdefault(p[1], []).append((float(p[3]), float(p[6])))
                per_scene.setdefault(p[0], {})[p[1]] = float(p[6])
        for m, v in cols.items():
            self.pareto.setdefault("silhouette method", []).append(
                (m, statistics.mean(x[1] for x in v), 1 - statistics.mean(x[0] for x in v)))
        self.section("Silhouette methods",
                     "`gl::render_silhouettes` per method on each public scene's scene.json at 960×540: "
                     "F1 against Freestyle / time of the whole call (`inkwell_bench_silhouette`).")
        self.md.append(table + "\n")
        ratios = [(sc, t["surface_angle"] / t["backface_bias"]) for sc, t in sorted(per_scene.items())
                  if "surface_angle" in t and "backface_bias" in t]
        if ratios:
            worst = max(r for _, r in ratios)
            self.md.append("Target: surface_angle <= 2× the time of backface_bias on every scene. Measured: " +
                           ", ".join("%s %.2f×" % (sc, r) for sc, r in ratios) +
                           "; met: %s.\n" % ("yes" if worst <= 2 else "no"))
        # "<scene> intersections <n> segments, <p> triangle pairs tested, <ms> ms"
        rows = [l.split() for l in out.splitlines() if len(l.split()) >= 10 and l.split()[1] == "intersections"]
        if rows:
            self.md.append("Of `explicit_edges`' time, its intersection curves (`toon::find_intersections` alone, "
                           "median of 5; Freestyle has no such type, so they are not in the F1 above):\n\n"
                           "| scene | segments | triangle pairs tested | ms |\n|---|---|---|---|\n" +
                           "".join("| %s | %s | %s | %s |\n" % (r[0], r[2], r[4], r[8]) for r in rows))

    def fur(self):
        csv_path = os.path.join(self.tmp, "fur.csv")
        _, out = run([os.path.join(self.bench, "inkwell_bench_fur"), "--csv", csv_path, "--picture",
                      os.path.join(self.a.out, "fur_vs_strands.png")])
        rows = read_csv(csv_path)
        plot = os.path.join(self.a.out, "fur_error_time.png")
        run(["/usr/bin/python3", os.path.join(ROOT, "bench", "plot_fur.py"), csv_path, plot])
        table = [("%sx%s" % (r["width"], r["height"]), r["shells"], "on" if r["fins"] == "1" else "off",
                  "%.4f" % float(r["rmse"]), "%.4f" % float(r["ssim"]), "%.4f" % float(r["coverage_error"]),
                  "%.4f" % float(r["rmse_silhouette"]), "%.4f" % float(r["rmse_128"]),
                  "%.1f" % float(r["total_ms"]), "%.1f" % float(r["textures_ms"]), "%.1f" % float(r["floor_ms"]),
                  "%.1f" % (float(r["draw_ms"]) / float(r["floor_ms"]))) for r in rows]
        refs = [l for l in out.splitlines() if l.startswith("reference ")]
        for r in rows:
            if r["width"] == "960":
                self.pareto.setdefault("fur shells", []).append(
                    ("%s%s" % (r["shells"], "+f" if r["fins"] == "1" else ""), float(r["total_ms"]), float(r["rmse"])))
        fins = [r for r in rows if r["fins"] == "1"]
        self.fur_rows = rows
        self.section("Fur: shells and fins",
                     "The sample bunny, against the strands the shell and fin textures are slices of, drawn as "
                     "geometry with the same lighting (`gl::render_fur_reference`, 4×4 samples per pixel; "
                     "gl/include/inkwell/gl/fur_reference.h). Error of the colour over white (RMSE, SSIM of "
                     "luminance), coverage error, RMSE in the silhouette band (within 2 px of partial reference "
                     "coverage), and RMSE against 128 shells + fins (convergence of the shell count alone); time "
                     "of the whole call with the shell and fin textures reused (every frame of a sequence "
                     "after the first), and the time the first call spends making and uploading them; "
                     "floor = one full-screen blended layer per shell, same run.")
        self.md.append("".join("- %s\n" % l for l in refs))
        self.md.append(md_table(["size", "shells", "fins", "RMSE", "SSIM", "coverage error", "silhouette RMSE",
                                 "RMSE vs 128 shells", "total ms", "first call's textures ms", "floor ms",
                                 "draws / floor"], table))
        outlines = [dict(t.split("=", 1) for t in l.split()[2:]) | {"size": l.split()[1]}
                    for l in out.splitlines() if l.startswith("gbuffer_outline ")]
        if outlines:
            self.md.append("\nWhere the ink of the fur's G-buffer goes (default pass, `gbuffer_alpha` 0.5): distance "
                           "from each outline pixel of its surface to the nearest outline pixel of the strand tips "
                           "(reference coverage >= 0.5), and the same for the bare skin's G-buffer:\n")
            self.md.append(md_table(["size", "fur G-buffer mean px", "p95 px", "bare skin mean px", "p95 px"],
                                    [(o["size"], o["fur_mean_px"], o["fur_p95_px"], o["skin_mean_px"],
                                      o["skin_p95_px"]) for o in outlines]))
        self.md.append("\n![fur error against time](fur_error_time.png)\n")
        self.md.append("\nThe default pass (16 shells + fins, left) beside the strands it stands for (right), "
                       "960×540:\n\n![fur against strands](fur_vs_strands.png)\n")
        return fins

    def gpu_chain(self):
        _, out = run([os.path.join(self.bench, "inkwell_bench_gpu_chain"), "5"])
        rows = []
        for line in out.splitlines():
            if line.startswith("gpu_chain "):
                kv = dict(p.split("=", 1) for p in line.split()[1:])
                rows.append((kv["size"], kv["format"], kv["readback_ms"], kv["gpu_ms"], kv["ratio"],
                             kv["differing"], kv["max_diff"]))
        self.section("GPU chain: values kept on the GPU vs read back",
                     "One graph, `render_gbuffer` (format below) → `ink_lines` (backend gl, reading the pass's "
                     "texture) → `over` the `render_toon` image, run whole (`compositor::run`) with the values "
                     "kept on the GPU until the output is downloaded, and with each GL node reading its result "
                     "back (the ink then uploads the planes again). Sample trio, llvmpipe; median of 5 "
                     "alternated runs, ratio pair by pair (`inkwell_bench_gpu_chain`). Differing: channel "
                     "values of the two images that are not equal.")
        self.md.append(md_table(["size", "G-buffer", "read-back chain ms", "GPU chain ms", "GPU / read-back",
                                 "differing values", "max abs difference"], rows))

    # --- ink per edge type: the public scenes and tests/scenes, with ../shared/tools' scorers ------
    def ink_types(self):
        published = os.path.join(self.a.out, "ink_types.json")
        run(["/usr/bin/python3", os.path.join(ROOT, "tests", "golden", "score_ink_types.py"), "--cli", self.cli,
             "--public", "--corpus", "--json", published], env=dict(os.environ, INKWELL_SHARED_DATA=self.a.data))
        with open(published) as f:
            res = json.load(f)

        def cell(t):
            if t["ref_px"] == 0 and t["ours_px"] == 0:
                return "–"
            return "%.3f (%d / %d)" % (t["f1"], t["ours_px"], t["ref_px"])

        rows = []
        for name, r in sorted(res.items()):
            ty = r["types"]
            rows.append((name, "%.3f" % r["total"]["f1"], cell(ty["silhouette"]), cell(ty["border"]),
                         cell(ty["crease"]), cell(ty["material"]), "%.3f" % r["label_acc"],
                         "%.1f / %.1f" % (r["flips_per_100"]["ours"], r["flips_per_100"]["ref"]),
                         "%d / %d" % (r["speckle"]["ours"], r["speckle"]["ref"]), "%.2f" % r["seconds"]))
        totals = [r["total"]["f1"] for r in res.values()]
        self.section("Ink per edge type",
                     "The default ink on every public scene and every scene of tests/scenes, scored by "
                     "../shared/tools/ink_types_score.py against Freestyle's per-type references (rules in its "
                     "header: per-type F1 within 2 px with overlaps resolved by priority, our object lines "
                     "counted as silhouette; label accuracy; label changes between neighbouring skeleton "
                     "pixels per 100 px; speckle = skeleton pieces under 4 px) and the total by ink_score.py "
                     "against freestyle.png (`tests/golden/score_ink_types.py`). Type cells: F1 (our skeleton "
                     "px / reference px). Time: one `inkwell composite` run writing every type, process "
                     "included. `golden.ink_types` fails when a figure drops more than 0.01 below "
                     "report/ink_types.json. Total F1: mean %.3f, lowest %.3f." % (statistics.mean(totals), min(totals)))
        self.md.append(md_table(["scene", "total F1", "silhouette", "border", "crease", "material", "label accuracy",
                                 "label changes / 100 px (ours / Freestyle)", "speckle (ours / Freestyle)", "s"], rows))

    # --- line flicker along the test sequences (tests/sequences) -----------------------------------
    def flicker(self):
        seq_root = os.path.join(ROOT, "tests", "sequences")
        published = os.path.join(self.a.out, "flicker.json")
        env = dict(os.environ, PYTHONPATH=os.path.join(self.a.build, "python"))
        res, rows = {}, []
        for name in sorted(d for d in os.listdir(seq_root) if os.path.isdir(os.path.join(seq_root, d, "0001"))):
            out = os.path.join(self.tmp, name + ".flicker.json")
            seconds, _ = run(["/usr/bin/python3", os.path.join(seq_root, "flicker.py"), os.path.join(seq_root, name),
                              "--json", out, "--check-convention"], env=env)
            with open(out) as f:
                r = json.load(f)
            res[name] = r
            fs, ours = r["freestyle"], r["inkwell"]
            rows.append((name, "%d x %dx%d" % (r["frames"], r["size"][0], r["size"][1]), "%.2f" % fs["flicker_per_100px"],
                         "%.2f" % ours["flicker_per_100px"], "%.2f" % (ours["flicker_per_100px"] / fs["flicker_per_100px"]),
                         "%.2f %%" % ours["type_flicker_pct"], "%.3f / %.3f" % (ours["f1_mean"], ours["f1_min"]),
                         "%.2f" % (seconds / r["frames"])))
        with open(published, "w") as f:
            json.dump(res, f, indent=2)
        self.section("Line flicker along a sequence",
                     "Each sequence of tests/sequences (Blender, Cycles, with the Vector pass and Freestyle's lines "
                     "per frame: tests/sequences/make_sequence.py) inked frame by frame with the default graph at "
                     "1 px lines, and Freestyle's own lines, measured by tests/sequences/flicker.py: skeleton "
                     "pixels of frame t moved by the motion pass to t+1; ink that appears or vanishes beyond 2 px, "
                     "per 100 px of line. Type flicker: tracked line pixels whose type differs in the next frame. "
                     "Targets (issue 24): flicker at most half of Freestyle's, type flicker at most 0.3 %, per-frame "
                     "F1 kept within 0.005. `golden.flicker.<sequence>` fails when inkwell's figures get worse than "
                     "report/flicker.json. Time: the whole measure per frame (inking through the Python module, "
                     "scoring).")
        self.md.append(md_table(["sequence", "frames", "Freestyle flicker / 100 px", "inkwell flicker / 100 px",
                                 "ratio (target <= 0.5)", "inkwell type flicker (target <= 0.3 %)",
                                 "inkwell F1 mean / min", "s per frame"], rows))

    # --- floors and peers, on the 1080p scene ----------------------------------------------------
    def floors(self):
        d = os.path.join(self.a.data, "scenes", "suzanne_trio_1080p")
        exr, cam = os.path.join(d, "gbuffer.exr"), os.path.join(d, "camera.json")
        _, out = run([os.path.join(self.bench, "inkwell_bench_ink_floor"), exr, cam])
        kv = dict(re.findall(r"(\w+)=([0-9.]+)", out))
        ink_ms, floor_ms, read_bytes = float(kv["ink_ms"]), float(kv["floor_ms"]), int(kv["read_bytes"])
        # I/O floor: oiiotool reading the beauty channels and writing the PNG, vs our whole process.
        spec = oiio.ImageInput.open(exr)
        names = list(spec.spec().channelnames)
        spec.close()
        beauty = [c for c in names if "Combined" in c] or names[:4]
        png = os.path.join(self.tmp, "io_floor.png")
        t_oiio = timed(["oiiotool", exr, "--ch", ",".join(beauty), "-o", png], 5)
        ours = os.path.join(self.tmp, "ours.png")
        t_ours = timed([self.cli, "composite", exr, "--camera", cam, "-o", ours], 5)
        # The same at oiiotool's PNG level (6): what the default zlib level 1 buys.
        t_ours6 = timed([self.cli, "composite", exr, "--camera", cam, "-o", ours, "--png-compression", "6"], 5)
        # GLSL vs CPU: in-memory ink of the same frame by the two backends (sweep, one read).
        metrics = os.path.join(self.tmp, "backend_1080p.csv")
        # Alternating, three each; the first run of each backend is its warm-up (the GL one makes
        # the context and builds the programs, ~0.4 s) and is dropped.
        run([self.cli, "sweep", exr, "--camera", cam, "--vary", "ink.backend=cpu,gl,cpu,gl,cpu,gl", "-o",
             os.path.join(self.tmp, "s.png"), "--output", "ink", "--metrics", metrics])
        ms = {}
        for r in read_csv(metrics):
            ms.setdefault(r["ink.backend"], []).append(float(r["ms"]))
        ms = {k: v[1:] for k, v in ms.items()}
        gl_ratio = statistics.median(ms["gl"]) / statistics.median(ms["cpu"])
        # Threads: a frame sequence of the same file, on one core vs both.
        seq = os.path.join(self.tmp, "seq")
        os.makedirs(seq, exist_ok=True)
        for i in range(1, self.a.frames + 1):
            link = os.path.join(seq, "f.%04d.exr" % i)
            if not os.path.exists(link):
                os.symlink(exr, link)
        outd = os.path.join(self.tmp, "seq_out")
        os.makedirs(outd, exist_ok=True)
        frames_cmd = [self.cli, "composite", os.path.join(seq, "f.####.exr"), "--frames", "1-%d" % self.a.frames,
                      "--camera", cam, "-o", os.path.join(outd, "o.####.png")]
        t1, _ = run(["taskset", "-c", "0"] + frames_cmd)
        t2, _ = run(frames_cmd)
        # Peak memory of one 1080p composite against the bytes of the channels it reads.
        _, tv = run(["/usr/bin/time", "-v", self.cli, "composite", exr, "--camera", cam, "-o", ours])
        rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1))
        _, tv0 = run(["/usr/bin/time", "-v", self.cli, "nodes"])
        # Start-up: the cheapest whole process (`inkwell nodes` lists the registry and exits), and
        # the shared libraries the dynamic loader maps and binds for it.
        t_start = timed([self.cli, "nodes"], 9)
        libs = len([l for l in run(["ldd", self.cli])[1].splitlines() if "=>" in l])
        base_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv0).group(1))
        peers = []
        blender = shutil.which("blender")
        peers.append(("Blender compositor Sobel", "installed: " + blender if blender else
                      "not installed on this machine (not measured)"))
        for tool, probe in (("gmic", ["gmic", "-version"]), ("ImageMagick", ["convert", "-version"])):
            exe = shutil.which(probe[0])
            real = False
            if exe:
                p = subprocess.run(probe, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                real = "Version: ImageMagick" in p.stdout or (tool == "gmic" and p.returncode == 0)
            peers.append((tool + " gradient magnitude", "installed" if real else
                          "not installed on this machine (not measured)"))
        self.targets = [
            ("ink pass in memory vs memory floor", "≤ 3×", "%.1f ms / %.1f ms = %.1f×" % (ink_ms, floor_ms, ink_ms / floor_ms),
             "no" if ink_ms / floor_ms > 3 else "yes"),
            ("`inkwell composite` whole process vs oiiotool I/O floor", "≤ 0.8×",
             "%.0f ms / %.0f ms = %.2f× (PNG at zlib level 1; at oiiotool's level 6: %.0f ms = %.2f×)"
             % (t_ours, t_oiio, t_ours / t_oiio, t_ours6, t_ours6 / t_oiio), "no" if t_ours / t_oiio > 0.8 else "yes"),
            ("GLSL ink (llvmpipe) vs CPU ink, in memory", "≤ 2×",
             "%.0f ms / %.0f ms = %.2f×" % (statistics.median(ms["gl"]), statistics.median(ms["cpu"]), gl_ratio),
             "no" if gl_ratio > 2 else "yes"),
            ("%d-frame sequence, 2 cores vs 1 (throughput)" % self.a.frames, "≥ 1.9×",
             "%.1f s / %.1f s = %.2f×" % (t1, t2, t1 / t2), "no" if t1 / t2 < 1.9 else "yes"),
            # Two readings: the whole process, and above the RSS of `inkwell nodes` (the same binary with
            # its ~270 shared libraries loaded: OIIO and its plugins, OpenCV; LLVM comes only with a GL context), which no
            # image size changes. The "bytes of the channels it reads" is about data, so the
            # second is the one that scales; both are reported.
            ("peak RSS of the 1080p composite vs bytes of the channels read", "≤ 3×",
             "%.0f MiB / %.0f MiB = %.2f× whole process; %.0f MiB above the process baseline (%.0f MiB) = %.2f×"
             % (rss_kb / 1024, read_bytes / 2**20, rss_kb * 1024 / read_bytes, (rss_kb - base_kb) / 1024,
                base_kb / 1024, (rss_kb - base_kb) * 1024 / read_bytes),
             "%s whole; %s above baseline" % ("no" if rss_kb * 1024 / read_bytes > 3 else "yes",
                                              "no" if (rss_kb - base_kb) * 1024 / read_bytes > 3 else "yes")),
            ("process start-up (`inkwell nodes`, median of 9)", "stated",
             "%.0f ms, %d shared libraries (OpenImageIO brings most); %.0f %% of the 1080p composite. One "
             "process per frame pays it every frame (%.0f s per 1000 frames); `--frames` pays it once per process"
             % (t_start, libs, 100 * t_start / t_ours, t_start), "stated"),
        ]
        self.section("Targets (1080p scene suzanne_trio_1080p)",
                     "Each ratio from runs made back to back in this report's run. The memory floor streams "
                     "the planes the ink reads once and writes the output once (memcpy of the same bytes).")
        self.md.append(md_table(["target", "goal", "measured", "met"], self.targets))
        isa = re.search(r"isa=(\w+)", out).group(1)
        if isa != "baseline":
            self.md.append("\nThe ink above runs the filters' loops on %s; on baseline x86-64 (SSE2) the same run "
                           "takes %.1f ms (detect_ink %.1f ms against %.1f ms). Same masks bit for bit "
                           "(tests/filters/vector_isa_test.cpp): this knob costs no accuracy.\n"
                           % (isa, float(kv["baseline_ink_ms"]), float(kv["baseline_detect_ms"]), float(kv["detect_ms"])))
        self.section("Peers")
        self.md.append(md_table(["peer", "status"], peers + [
            ("oiiotool (I/O floor)", "%.0f ms: read the beauty channels, write the PNG" % t_oiio)]))

    # --- scaling ------------------------------------------------------------------------------
    def scaling(self):
        d = os.path.join(self.a.data, "scenes", "suzanne_trio")
        sizes = [(854, 480), (1280, 720), (1920, 1080), (2560, 1440), (3840, 2160)]
        px, ink, whole = [], [], []
        for w, h in sizes:
            g = os.path.join(self.tmp, "scale_%d.exr" % w)
            run([self.cli, "render", os.path.join(d, "scene.json"), "-o", g, "--size", "%dx%d" % (w, h)])
            cam = g.replace(".exr", ".camera.json")
            _, out = run([os.path.join(self.bench, "inkwell_bench_ink_floor"), g, cam])
            ink.append(float(re.search(r"ink_ms=([0-9.]+)", out).group(1)))
            whole.append(timed([self.cli, "composite", g, "--camera", cam, "-o",
                                os.path.join(self.tmp, "scale.png")], 2))
            px.append(w * h)
        slope_ink = np.polyfit(np.log(px), np.log(ink), 1)[0]
        slope_whole = np.polyfit(np.log(px), np.log(whole), 1)[0]
        fins = [r for r in self.fur_rows if r["fins"] == "1" and r["width"] == "960"]
        shells = [int(r["shells"]) for r in fins]
        fur_ms = [float(r["draw_ms"]) for r in fins]
        slope_fur = np.polyfit(np.log(shells), np.log(fur_ms), 1)[0]
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
        a.loglog(px, ink, "o-", label="ink in memory (slope %.2f)" % slope_ink)
        a.loglog(px, whole, "s-", label="composite, whole process (slope %.2f)" % slope_whole)
        a.set_xlabel("pixels")
        a.set_ylabel("ms")
        a.set_title("time against resolution (480p ... 4K)")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
        b.loglog(shells, fur_ms, "o-", base=2, label="fur draws, 960x540, fins on (slope %.2f)" % slope_fur)
        b.set_xlabel("shells")
        b.set_ylabel("ms")
        b.set_title("time against shell count")
        b.grid(True, which="both", alpha=0.3)
        b.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(self.a.out, "scaling.png"), dpi=110)
        self.section("Scaling",
                     "Fitted slopes of log time against log pixels (1 = linear in pixels) and log shells.")
        self.md.append(md_table(["size", "pixels", "ink in memory ms", "composite whole ms"],
                                [("%dx%d" % s, p, "%.1f" % i, "%.0f" % wt) for s, p, i, wt in
                                 zip(sizes, px, ink, whole)]))
        self.md.append("\nSlopes: ink %.2f, whole composite %.2f per log pixel; fur draws %.2f per log shell.\n"
                       % (slope_ink, slope_whole, slope_fur))
        self.md.append("![scaling](scaling.png)\n")

    def pareto_plot(self):
        knobs = list(self.pareto.items())
        cols = 3
        rows = math.ceil(len(knobs) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows), squeeze=False)
        for ax, (knob, pts) in zip(axes.flat, knobs):
            for label, ms, err in pts:
                ax.scatter(ms, err)
                ax.annotate(label, (ms, err), textcoords="offset points", xytext=(4, 3), fontsize=7)
            ax.set_xscale("log")
            ax.set_xlabel("ms")
            ax.set_ylabel("1 - F1" if "fur" not in knob else "RMSE")
            ax.set_title(knob)
            ax.grid(True, which="both", alpha=0.3)
        for ax in list(axes.flat)[len(knobs):]:
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(self.a.out, "pareto.png"), dpi=110)
        self.md.insert(0, "\n![error against time per knob](pareto.png)\n")

    def machine(self):
        cpu = "unknown"
        try:
            cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
        except (OSError, StopIteration):
            pass
        _, info = run([self.cli, "render", os.path.join(self.a.data, "scenes", "bunny", "scene.json"), "-o",
                       os.path.join(self.tmp, "probe.exr"), "--trace"])
        gl = re.search(r"renderer\s+([^\n]*)", info)
        return ("%s; %d cores; %s; Mesa renderer: %s; load average %s" %
                (cpu, os.cpu_count(), platform.platform(), gl.group(1).strip() if gl else "unknown",
                 open("/proc/loadavg").read().split()[0]))

    def splice(self):
        """Replaces (or appends) the sections this run made in the existing report/README.md."""
        path = os.path.join(self.a.out, "README.md")
        text = open(path).read() if os.path.exists(path) else "# inkwell: what accuracy costs in time\n"
        stamp = "\n_This section: %s (UTC), %s._\n" % (time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
                                                       self.machine_text)
        new = "\n".join(self.md)  # as write() joins them
        for chunk in re.split(r"(?=\n## )", new):
            title = re.match(r"\n## ([^\n]*)\n", chunk)
            if not title:
                continue
            body = chunk.rstrip("\n") + "\n" + stamp
            pat = re.compile(r"\n## " + re.escape(title.group(1)) + r"\n.*?(?=\n## |\Z)", re.S)
            text = pat.sub(lambda _: body, text, count=1) if pat.search(text) else text.rstrip("\n") + "\n" + body
        with open(path, "w") as f:
            f.write(text)
        print("updated %s" % path)

    def write(self):
        head = ["# inkwell: what accuracy costs in time",
                "\nGenerated by `bash bench/report.sh` on %s (UTC). Machine: %s.\n" %
                (time.strftime("%Y-%m-%d %H:%M", time.gmtime()), self.machine_text)]
        with open(os.path.join(self.a.out, "README.md"), "w") as f:
            f.write("\n".join(head + self.md) + "\n")
        print("wrote %s" % os.path.join(self.a.out, "README.md"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--data", default=os.environ.get("INKWELL_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data")))
    ap.add_argument("--out", default=os.path.join(ROOT, "report"))
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--only", default="", help="comma-separated steps: run these alone and replace their "
                                                "sections in the existing report (each then says when it ran)")
    args = ap.parse_args()
    args.data = os.path.abspath(args.data)
    r = Report(args)
    r.machine_text = r.machine()
    steps = [
        ("G-buffer format", lambda: (r.sweep_knob("ink.format", ["float32", "rgba16", "rgba8"], "G-buffer format",
                                                   "The ink on the EXR G-buffer as the filter would see the "
                                                   "lecture's packed targets (quantize_through: the sweep's "
                                                   "ink time includes the encode and decode)."),
                                      r.packed_ink_time(), r.format_depth_error())),
        ("kernel", lambda: r.sweep_knob("ink.kernel", ["sobel3", "sobel5", "scharr3", "prewitt3"], "Edge kernel", "")),
        ("backend", lambda: (r.sweep_knob("ink.backend", ["cpu", "gl"], "Backend: CPU vs GLSL (llvmpipe)", "", warm_each=True),
                             r.backend_difference())),
        ("supersampling", r.supersampling),
        ("silhouettes", r.silhouettes),
        ("fur", r.fur),
        ("gpu chain", r.gpu_chain),
        ("ink types", r.ink_types),
        ("flicker", r.flicker),
        ("floors", r.floors),
        ("scaling", r.scaling),
    ]
    if args.only:
        only = [n.strip() for n in args.only.split(",")]
        unknown = [n for n in only if n not in dict(steps)]
        if unknown:
            sys.exit("report.py: --only: unknown step(s) %s (steps: %s)" % (", ".join(unknown), ", ".join(dict(steps))))
        for name in only:
            dict(steps)[name]()
        r.splice()
        shutil.rmtree(r.tmp, ignore_errors=True)
        return
    for name, step in steps:
        t0 = time.perf_counter()
        print("report: %s ..." % name, flush=True)
        step()
        print("report: %s done in %.0f s" % (name, time.perf_counter() - t0), flush=True)
    r.pareto_plot()
    r.write()
    shutil.rmtree(r.tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
