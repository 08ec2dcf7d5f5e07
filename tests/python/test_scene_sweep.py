"""A filter-parameter sweep over the public scenes, written as test authors write one: every
combination inks the scene through the Python module and is scored against Blender Freestyle
by the reference scorer (../shared/tools/ink_score.py, F1 within 2 px), and must keep the
per-scene floor of its kernel: sobel3 (the default) the golden suite's 0.94
(tests/golden/CMakeLists.txt); sobel5, whose wider footprint draws wider lines (precision 0.91
on bunny), 0.93: its lowest measured score (bunny, 0.9398) less 0.01, as the golden floors are
set. CPU and GLSL ink must score the same."""
import importlib.util
import json
import os

import numpy as np
import pytest

import inkwell

SCENES = ["bunny", "far", "mechanical", "open", "suzanne_trio"]
SCENE_FLOOR = {"sobel3": 0.94, "sobel5": 0.93}  # sobel3: tests/golden/CMakeLists.txt --scene-floor
SCORES = {}  # (scene, kernel, crease_deg, backend) -> F1, to hold the backends to each other
SWEEP = {"ink.kernel": ["sobel3", "sobel5"], "ink.crease_deg": [45, 60], "backend": ["cpu", "gl"]}


@pytest.fixture(scope="module")
def scorer(shared_data):
    spec = importlib.util.spec_from_file_location("ink_score", os.path.join(shared_data, "..", "tools", "ink_score.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # the reference scorer itself, not a copy of it
    return module


@pytest.mark.parametrize("backend", SWEEP["backend"])
@pytest.mark.parametrize("crease_deg", SWEEP["ink.crease_deg"])
@pytest.mark.parametrize("kernel", SWEEP["ink.kernel"])
@pytest.mark.parametrize("scene", SCENES)
def test_every_setting_keeps_the_scene_floor(shared_data, scorer, scene, kernel, crease_deg, backend):
    d = os.path.join(shared_data, "scenes", scene)
    out = inkwell.run(os.path.join(os.path.dirname(__file__), "..", "..", "samples", "graphs", "default.json"),
                      inputs={"read": os.path.join(d, "gbuffer.exr")}, outputs=["ink"], backend=backend,
                      set={"read.camera": os.path.join(d, "camera.json"), "ink.kernel": kernel,
                           "ink.crease_deg": crease_deg})
    ref = scorer.load_ink(os.path.join(d, "freestyle.png")) > 0.5
    r = scorer.score(out["ink"] > 0.5, ref, 2.0)
    line = json.dumps({"scene": scene, "kernel": kernel, "crease_deg": crease_deg, "backend": backend,
                       **{k: round(v, 4) if isinstance(v, float) else v for k, v in r.items()}})
    print(line)
    assert r["f1"] >= SCENE_FLOOR[kernel], line
    SCORES[(scene, kernel, crease_deg, backend)] = r["f1"]
    other = SCORES.get((scene, kernel, crease_deg, "cpu" if backend == "gl" else "gl"))
    assert other is None or abs(other - r["f1"]) <= 0.002, f"CPU and GLSL ink score {other} and {r['f1']}"
