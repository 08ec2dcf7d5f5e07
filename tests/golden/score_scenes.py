#!/usr/bin/python3
"""Ink every scene of shared/data/scenes with ONE parameter set and score it against
Blender Freestyle with shared/tools/ink_score.py (F1 within 2 px).

  score_scenes.py INKWELL [--mode ids|noids] [--mean-floor F] [--json OUT]

Prints one line per scene (F1, precision, recall, time of the inkwell run) and the
mean; exits 1 when a check fails, 77 when the shared data is missing (unless CI=true).
Checks:
  ids   (default graph): mean F1 >= --mean-floor (the published mean F1 - 0.01),
        and every scene >= --scene-floor.
  noids (--set ink.ids=false, the lecture's normal + depth only): every public scene
        beats Blender's compositor Sobel node with one threshold pair tuned over all
        scenes (figures from the issue that set the target).
"""
import argparse, json, os, subprocess, sys, tempfile, time

PEER_TUNED_ONCE = {"bunny": 0.839, "far": 0.943, "mechanical": 0.564, "open": 0.875, "suzanne_trio": 0.945}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("--mode", choices=["ids", "noids"], default="ids")
    ap.add_argument("--mean-floor", type=float, default=0.0)
    ap.add_argument("--scene-floor", type=float, default=0.0)
    ap.add_argument("--json")
    a = ap.parse_args()

    data = os.environ.get("INKWELL_SHARED_DATA", "")
    scenes_dir = os.path.join(data, "scenes")
    tools = os.path.join(data, "..", "tools")
    if not data or not os.path.isdir(scenes_dir) or not os.path.isfile(os.path.join(tools, "ink_score.py")):
        if os.environ.get("CI") == "true":
            print(f"FAIL: CI=true but the shared scenes are missing ({scenes_dir})")
            return 1
        print(f"SKIP: shared data not found ({scenes_dir}); no ../shared in this clone")
        return 77
    sys.path.insert(0, tools)
    import ink_score  # noqa: E402  (the reference scorer, not a copy of it)

    rows, failures = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for scene in sorted(os.listdir(scenes_dir)):
            d = os.path.join(scenes_dir, scene)
            if not os.path.isfile(os.path.join(d, "gbuffer.exr")) or not os.path.isfile(os.path.join(d, "freestyle.png")):
                continue
            out = os.path.join(tmp, scene + ".png")
            cmd = [a.cli, "composite", os.path.join(d, "gbuffer.exr"), "-o", out, "--output", "ink"]
            if os.path.isfile(os.path.join(d, "camera.json")):
                cmd += ["--camera", os.path.join(d, "camera.json")]
            if a.mode == "noids":
                cmd += ["--set", "ink.ids=false"]
            t0 = time.monotonic()
            r = subprocess.run(cmd, capture_output=True, text=True)
            seconds = time.monotonic() - t0
            if r.returncode != 0:
                failures.append(f"{scene}: inkwell exited {r.returncode}: {r.stderr.strip()}")
                continue
            s = ink_score.score(ink_score.load_ink(out) > 0.5, ink_score.load_ink(os.path.join(d, "freestyle.png")) > 0.5, 2.0)
            s.update(scene=scene, seconds=round(seconds, 3))
            rows.append(s)
            print(f"{a.mode} {scene:20s} f1={s['f1']:.3f} precision={s['precision']:.3f} recall={s['recall']:.3f} "
                  f"time={seconds:.2f}s")
            if a.mode == "ids" and s["f1"] < a.scene_floor:
                failures.append(f"{scene}: F1 {s['f1']:.3f} below the per-scene floor {a.scene_floor}")
            if a.mode == "noids" and scene in PEER_TUNED_ONCE and not s["f1"] > PEER_TUNED_ONCE[scene]:
                failures.append(f"{scene}: F1 {s['f1']:.3f} does not beat the tuned-once Sobel peer {PEER_TUNED_ONCE[scene]}")
    if not rows:
        failures.append("no scene was scored")
    else:
        mean = sum(r["f1"] for r in rows) / len(rows)
        print(f"{a.mode} mean f1={mean:.3f} over {len(rows)} scenes")
        if mean < a.mean_floor:
            failures.append(f"mean F1 {mean:.3f} below the floor {a.mean_floor}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    for msg in failures:
        print("FAIL:", msg)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
