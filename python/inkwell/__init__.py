"""inkwell: ink lines and NPR compositing on renderer G-buffers.

    import inkwell
    gb = inkwell.read_gbuffer("shot.exr", camera="camera.json")   # NumPy views of the planes
    out = inkwell.run("samples/graphs/default.json", inputs={"read": "shot.exr"}, outputs=["ink"])
    inkwell.composite("shot.exr", "inked.png", camera="camera.json", set={"ink.crease_deg": 45})

Graphs, node and key names, `set` values and error messages are the CLI's (`inkwell nodes`
lists every node type and parameter). Errors raise inkwell.UsageError, InputError or
InternalError (all inkwell.Error: .kind, .exit_code); a guess or approximation the reader
made is an inkwell.Warning through Python's warnings module.
"""
from ._inkwell import (Error, InputError, InternalError, UsageError, Warning, composite, read_gbuffer,
                       run)

__all__ = ["Error", "InputError", "InternalError", "UsageError", "Warning", "composite", "read_gbuffer", "run"]
