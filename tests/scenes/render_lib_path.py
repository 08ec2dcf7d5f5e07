"""Puts ../shared/data/tools (render_lib.py) on sys.path for inkwell's Blender scripts
(tests/scenes/make_corpus.py, tests/sequences/make_sequence.py): $INKWELL_SHARED_DATA/tools,
or ../shared/data/tools next to the repository. Exits naming the places looked at."""
import os
import sys

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def add(script):
    if "render_lib" in sys.modules:  # run by export_scene_obj.py / freestyle_types.py
        return
    cands = []
    if os.environ.get("INKWELL_SHARED_DATA"):
        cands.append(os.path.join(os.environ["INKWELL_SHARED_DATA"], "tools"))
    cands.append(os.path.normpath(os.path.join(REPO, "..", "shared", "data", "tools")))
    for c in cands:
        if os.path.exists(os.path.join(c, "render_lib.py")):
            sys.path.insert(0, c)
            return
    raise SystemExit("%s: render_lib.py not found in %s (set INKWELL_SHARED_DATA)" % (script, ", ".join(cands)))
