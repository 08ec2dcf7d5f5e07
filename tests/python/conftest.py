"""Shared fixtures of the pytest suite of the Python module (run from ctest: tests/python).

INKWELL_CLI names the CLI the module is compared with; INKWELL_SHARED_DATA the shared scenes
(absent: their tests skip, and fail under CI=true); the module comes from PYTHONPATH."""
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SAMPLE = os.path.join(ROOT, "samples", "gbuffers", "suzanne_trio_480x270.exr")
SAMPLE_CAMERA = os.path.join(ROOT, "samples", "gbuffers", "suzanne_trio_480x270.camera.json")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("INKWELL_CLI", os.path.join(ROOT, "build", "release", "compositor", "inkwell"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"no inkwell CLI at {path} (set INKWELL_CLI)")
    return path


def run_cli(cli_path, *args):
    """(exit code, stdout, stderr) of one CLI run."""
    p = subprocess.run([cli_path, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="session")
def shared_data():
    data = os.environ.get("INKWELL_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data"))
    scenes = os.path.join(data, "scenes")
    if not os.path.isdir(scenes) or not os.path.isfile(os.path.join(data, "..", "tools", "ink_score.py")):
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI=true but the shared scenes are missing ({scenes})")
        pytest.skip(f"shared data not found ({scenes}); no ../shared in this clone")
    return data
