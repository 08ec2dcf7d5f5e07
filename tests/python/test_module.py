"""The Python module against the CLI and the file: the same pixels, bytes and errors."""
import os
import threading
import time

import numpy as np
import OpenImageIO as oiio
import pytest

import inkwell
from conftest import ROOT, SAMPLE, SAMPLE_CAMERA, run_cli

DEFAULT_GRAPH = os.path.join(ROOT, "samples", "graphs", "default.json")
INK_GRAPH = {
    "nodes": {
        "in": {"type": "gbuffer_input"},
        "ink": {"type": "ink_lines", "inputs": {"gbuffer": "in.gbuffer"}},
    },
    "outputs": {"ink": "ink.coverage", "image": "ink.image"},
}


def exr_channels(path, names):
    """The named channels of an EXR as float32 (H, W, len(names)), read by OpenImageIO."""
    inp = oiio.ImageInput.open(path)
    spec = inp.spec()
    pixels = inp.read_image(0, 0, 0, spec.nchannels, "float")
    inp.close()
    index = [spec.channelnames.index(n) for n in names]
    return pixels[:, :, index]


def test_read_gbuffer_gives_views_of_the_file_planes():
    gb = inkwell.read_gbuffer(SAMPLE)
    assert gb["color"].shape == (270, 480, 4) and gb["normal"].shape == (270, 480, 3)
    assert gb["depth"].shape == (270, 480) and gb["valid"].dtype == np.uint8
    for name in ("color", "normal", "depth", "object_id", "material_id", "valid"):
        a = gb[name]
        assert not a.flags.owndata and a.base is not None, f"{name} was copied"
        assert not a.flags.writeable, f"{name} is writeable, but results are shared"
    raw = exr_channels(SAMPLE, ["ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B",
                                "ViewLayer.Combined.A", "ViewLayer.Depth.Z", "ViewLayer.Normal.X",
                                "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"])
    np.testing.assert_array_equal(gb["color"], raw[:, :, 0:4])
    hit = gb["valid"] == 1
    assert 0 < hit.sum() < hit.size
    np.testing.assert_array_equal(gb["depth"][hit], raw[:, :, 4][hit])
    np.testing.assert_array_equal(gb["normal"][hit], raw[:, :, 5:8][hit])  # no camera: the file's world space
    assert gb["normal_space"] == "world" and gb["intrinsics"] is None


def test_a_view_outlives_its_dict():
    depth = inkwell.read_gbuffer(SAMPLE)["depth"]  # the dict and the G-buffer go; the array keeps it
    import gc
    gc.collect()
    assert np.isfinite(depth).all() and depth.max() > 0


def test_run_gives_the_cli_pixels(cli, tmp_path):
    out = inkwell.run(DEFAULT_GRAPH, inputs={"read": SAMPLE}, outputs=["ink", "image"],
                      set={"read.camera": SAMPLE_CAMERA, "ink.crease_deg": 45})
    assert sorted(out) == ["image", "ink"]
    exr = str(tmp_path / "cli.exr")
    rc, _, err = run_cli(cli, "composite", SAMPLE, "--camera", SAMPLE_CAMERA, "--set", "ink.crease_deg=45",
                         "--output", "ink,image", "--bits", "32", "-o", exr)
    assert rc == 0, err
    # The CLI's EXR of image + ink: the image as R, G, B, A, the ink as channel "ink".
    np.testing.assert_array_equal(out["ink"], exr_channels(exr, ["ink"])[:, :, 0])
    np.testing.assert_array_equal(out["image"], exr_channels(exr, ["R", "G", "B", "A"]))
    assert out["ink"].max() == 1.0 and out["ink"].sum() > 1000


def test_a_numpy_gbuffer_inks_as_the_file_does():
    from_file = inkwell.run(DEFAULT_GRAPH, inputs={"read": SAMPLE}, outputs=["ink"], set={"read.camera": SAMPLE_CAMERA})
    # A renderer's buffers in memory: the raw channels, world-space normals and the camera.
    raw = exr_channels(SAMPLE, ["ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B",
                                "ViewLayer.Combined.A", "ViewLayer.Normal.X", "ViewLayer.Normal.Y",
                                "ViewLayer.Normal.Z", "ViewLayer.Depth.Z", "ViewLayer.IndexOB.X", "ViewLayer.IndexMA.X"])
    planes = {"color": raw[:, :, 0:4], "normal": raw[:, :, 4:7], "depth": raw[:, :, 7], "object_id": raw[:, :, 8],
              "material_id": raw[:, :, 9], "normal_space": "world", "camera": SAMPLE_CAMERA}
    graph = dict(INK_GRAPH)
    graph["nodes"] = dict(INK_GRAPH["nodes"], ink={"type": "ink_lines", "inputs": {"gbuffer": "in.gbuffer"},
                                                   "params": {"preset": "toon", "width_px": 2}})
    from_memory = inkwell.run(graph, inputs={"gbuffer": planes}, outputs=["ink"])
    np.testing.assert_array_equal(from_memory["ink"], from_file["ink"])
    # read_gbuffer's dict goes back in unchanged.
    again = inkwell.run(graph, inputs={"gbuffer": inkwell.read_gbuffer(SAMPLE, camera=SAMPLE_CAMERA)}, outputs=["ink"])
    np.testing.assert_array_equal(again["ink"], from_file["ink"])


def test_composite_writes_the_cli_bytes(cli, tmp_path):
    ours, theirs = str(tmp_path / "py.png"), str(tmp_path / "cli.png")
    trace = inkwell.composite(SAMPLE, ours, camera=SAMPLE_CAMERA, set={"ink.width_px": 3, "ink.crease": False})
    assert "ink_lines" in trace
    rc, _, err = run_cli(cli, "composite", SAMPLE, "--camera", SAMPLE_CAMERA, "--set", "ink.width_px=3",
                         "--set", "ink.crease=false", "-o", theirs)
    assert rc == 0, err
    with open(ours, "rb") as a, open(theirs, "rb") as b:
        assert a.read() == b.read()


@pytest.mark.parametrize("case", [
    {"set": {"ink.bogus": 3}, "cli": ["--set", "ink.bogus=3"]},
    {"set": {"ink.crease_deg": "steep"}, "cli": ["--set", "ink.crease_deg=steep"]},
    {"set": {"nobody.width_px": 2}, "cli": ["--set", "nobody.width_px=2"]},
    {"output_name": "nothing", "cli": ["--output", "nothing"]},
    {"input": "/no/such/shot.exr", "cli": []},
    {"ch": {"normal": "ViewLayer.Nope"}, "cli": ["--ch", "normal=ViewLayer.Nope"]},
], ids=["unknown key", "bad value", "unknown node", "unknown output", "missing file", "missing channel"])
def test_errors_are_the_cli_errors(cli, tmp_path, case):
    src = case.get("input", SAMPLE)
    out = str(tmp_path / "out.png")
    with pytest.raises(inkwell.Error) as caught:
        inkwell.composite(src, out, set=case.get("set"), output_name=case.get("output_name", "image"),
                          ch=case.get("ch", {}))
    rc, _, err = run_cli(cli, "composite", src, "-o", out, *case["cli"])
    assert rc == caught.value.exit_code != 0
    assert "inkwell: " + str(caught.value) == err.strip().splitlines()[-1]
    kind_class = {"usage": inkwell.UsageError, "input": inkwell.InputError, "internal": inkwell.InternalError}
    assert isinstance(caught.value, kind_class[caught.value.kind])
    assert not os.path.exists(out)


@pytest.mark.parametrize("planes, message", [
    ({"normal": np.zeros((4, 5))}, 'input "gbuffer": "normal" has shape (4, 5), expected (H, W, 3)'),
    ({"depth": np.ones((4, 5)), "normal": np.zeros((3, 5, 3))}, '"normal" is 5x3, the other planes 5x4'),
    ({"depth": np.ones((4, 5)), "albedo": np.ones((4, 5))}, 'unknown key "albedo"'),
    ({"depth": "deep"}, '"depth" is not an array of numbers'),
])
def test_a_bad_numpy_gbuffer_is_a_usage_error_naming_the_key(planes, message):
    with pytest.raises(inkwell.UsageError) as caught:
        inkwell.run(INK_GRAPH, inputs={"gbuffer": planes})
    assert message in str(caught.value)


def test_frames_run_from_several_threads():
    gb = inkwell.read_gbuffer(SAMPLE, camera=SAMPLE_CAMERA)
    widths = [1, 2, 3, 4, 2, 1, 4, 3]
    serial = [inkwell.run(INK_GRAPH, inputs={"gbuffer": gb}, outputs=["ink"], set={"ink.width_px": w})["ink"]
              for w in widths]
    results = [None] * len(widths)

    def job(i):
        results[i] = inkwell.run(INK_GRAPH, inputs={"gbuffer": gb}, outputs=["ink"], set={"ink.width_px": widths[i]})["ink"]

    threads = [threading.Thread(target=job, args=(i,)) for i in range(len(widths))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i, w in enumerate(widths):
        np.testing.assert_array_equal(results[i], serial[i], err_msg=f"width {w}")
    assert not np.array_equal(serial[0], serial[3])  # the widths do change the ink


def test_the_gil_is_released_while_a_graph_runs():
    # A Python thread counts while the main thread runs one long graph (the sample tiled 5x5,
    # 2400x1350). With the GIL held through the call the counter stands still: it can only run
    # in the switch interval (5 ms) before the call takes the GIL. Released, it keeps at least
    # a third of a core. The counter's rate alone is measured first, over as long.
    gb = inkwell.read_gbuffer(SAMPLE, camera=SAMPLE_CAMERA)
    big = {k: np.ascontiguousarray(np.tile(gb[k], (5, 5, 1) if gb[k].ndim == 3 else (5, 5)))
           for k in ("color", "normal", "depth", "object_id", "material_id")}
    big["normal_space"] = "view"
    count = [0]
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    def one_call():
        t0 = time.perf_counter()
        inkwell.run(INK_GRAPH, inputs={"gbuffer": big}, outputs=["ink"], set={"ink.width_px": 4})
        return time.perf_counter() - t0

    one_call()  # warm
    t = threading.Thread(target=counter)
    t.start()
    c0 = count[0]
    time.sleep(0.3)
    rate_alone = (count[0] - c0) / 0.3
    c0 = count[0]
    seconds = one_call()
    during = count[0] - c0
    stop.set()
    t.join()
    share = during / (rate_alone * seconds)
    assert seconds > 0.1, f"the call took {seconds:.3f} s: too short to tell"
    assert share > 0.15, f"the counter ran {share:.1%} of its free rate during a {seconds:.3f} s call"
