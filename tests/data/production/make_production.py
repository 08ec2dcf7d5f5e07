# Blender (3.4) script: renders the "production" G-buffer, a multilayer EXR laid out the way a
# studio's Blender delivers one: two view layers and Cryptomatte.
#
#   blender -b --factory-startup --python-exit-code 1 -P tests/data/production/make_production.py -- [--out DIR]
#
# Writes into DIR (default: the folder of this script; about 5 s on 2 cores):
#   gbuffer.exr  - as Blender writes it (OPEN_EXR_MULTILAYER, ZIP, 16-bit colour), two view layers:
#                  "ViewLayer"  : Depth, Normal, IndexOB, IndexMA and the CryptoObject,
#                                 CryptoMaterial and CryptoAsset passes (3 ranks of pairs each,
#                                 Blender's default depth 6), the manifests in the header;
#                  "Background" : Depth and Normal of the ground alone (the object collection is
#                                 excluded from it), the layer a compositor puts behind.
#                  Combined is not enabled (no beauty: it only costs space here).
#   camera.json  - render_lib's camera and pass description.
# Nothing is rewritten afterwards: the file is Blender's own, header attributes included.
#
# The scene: objects sharing materials (so object and material lines differ), one object with
# two materials, objects overlapping each other, two objects parented to one empty (one asset),
# on a ground plane. 480x270, 16 samples, Blackman-Harris 1.5 px: edge pixels mix 2-3 ids, which
# is what Cryptomatte's ranks are for.
#
# It imports render_lib.py from ../shared/data/tools next to the repository, or from
# $INKWELL_SHARED_DATA/tools (as tests/scenes/make_corpus.py does).
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def _find_render_lib():
    cands = []
    if os.environ.get("INKWELL_SHARED_DATA"):
        cands.append(os.path.join(os.environ["INKWELL_SHARED_DATA"], "tools"))
    cands.append(os.path.normpath(os.path.join(HERE, "..", "..", "..", "..", "shared", "data", "tools")))
    for c in cands:
        if os.path.exists(os.path.join(c, "render_lib.py")):
            sys.path.insert(0, c)
            return
    raise SystemExit("make_production.py: render_lib.py not found in %s (set INKWELL_SHARED_DATA)"
                     % ", ".join(cands))


_find_render_lib()
import bpy  # noqa: E402
import render_lib as R  # noqa: E402

W, H = 480, 270


def build():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", (0.55, 0.55, 0.55, 1), 1, roughness=0.8)
    red = R.material("red_paint", (0.75, 0.22, 0.18, 1), 2)
    blue = R.material("blue_plastic", (0.20, 0.45, 0.80, 1), 3, roughness=0.4)
    white = R.material("white_enamel", (0.80, 0.80, 0.80, 1), 4)
    R.ground_plane(7.0, ground_m, 1)  # small: background shows behind it
    objects = bpy.data.collections.new("objects")
    bpy.context.scene.collection.children.link(objects)

    made = []
    # three balls of one material, touching and overlapping: object lines, no material line
    for i, (x, y) in enumerate([(-1.6, 0.2), (-1.0, 0.5), (-0.4, 0.1)]):
        made.append(R.primitive("uv_sphere", "ball_%d" % (i + 1), 10 + i, red, location=(x, y, 0.45),
                                segments=48, ring_count=24, radius=0.45))
    # a cube of two materials: a material line inside one object
    cube = R.primitive("cube", "two_tone_box", 20, blue, location=(0.9, 0.4, 0.5), rotation_deg=(0, 0, 25),
                       scale=(0.5, 0.5, 0.5), smooth=False)
    cube.data.materials.append(white)
    for poly in cube.data.polygons:
        poly.material_index = 1 if poly.center.z > 0.5 else 0
    made.append(cube)
    # a lamp: base and shade parented to one empty, one asset of two objects and two materials
    lamp = bpy.data.objects.new("lamp", None)
    objects.objects.link(lamp)
    lamp.location = (2.2, 1.2, 0.0)
    base = R.primitive("cylinder", "lamp_base", 30, white, location=(0, 0, 0.4), vertices=32,
                       radius=0.12, depth=0.8, auto_smooth_deg=30.0)
    shade = R.primitive("cone", "lamp_shade", 31, red, location=(0, 0, 0.95), vertices=32,
                        radius1=0.45, radius2=0.2, depth=0.45, auto_smooth_deg=30.0)
    for o in (base, shade):
        o.parent = lamp
    made += [base, shade]
    # a torus lying across a ball and the box: interpenetration between objects
    made.append(R.primitive("torus", "ring", 40, blue, location=(0.2, -0.4, 0.25), rotation_deg=(0, 0, 0),
                            major_radius=0.5, minor_radius=0.12, major_segments=48, minor_segments=16))
    for o in made:
        for c in list(o.users_collection):
            c.objects.unlink(o)
        objects.objects.link(o)
    R.sun((45, 0, 30), 3.0)
    R.camera((0.4, -4.6, 2.4), (0.3, 0.5, 0.5), lens_mm=40.0, clip_start=0.05, clip_end=200.0)
    return ("Production layout: view layers ViewLayer (everything) and Background (the ground only), "
            "Cryptomatte object / material / asset passes beside IndexOB / IndexMA. Three red balls "
            "(one material, overlapping), a box in blue and white, a lamp asset (base + shade under the "
            "empty 'lamp'), a blue ring crossing a ball, on a grey ground.")


def configure_layers(scene):
    vl = scene.view_layers["ViewLayer"]
    vl.use_pass_combined = False
    vl.use_pass_cryptomatte_object = True
    vl.use_pass_cryptomatte_material = True
    vl.use_pass_cryptomatte_asset = True
    vl.pass_cryptomatte_depth = 6
    bg = scene.view_layers.new("Background")
    bg.use_pass_combined = False
    bg.use_pass_z = True
    bg.use_pass_normal = True
    bg.use_freestyle = False
    for lc in bg.layer_collection.children:
        if lc.name == "objects":
            lc.exclude = True


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    d = os.path.abspath(argv[argv.index("--out") + 1]) if "--out" in argv else HERE
    scene = R.new_scene()
    desc = build()
    settings = R.configure(scene, W, H)
    scene.render.use_freestyle = False  # the reference is IndexOB / IndexMA, not Freestyle
    configure_layers(scene)
    R.write_exr_settings(scene)
    scene.use_nodes = False
    os.makedirs(d, exist_ok=True)
    scene.render.filepath = os.path.join(d, "gbuffer.exr")
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    t = time.perf_counter() - t0
    meta = {"scene": "production", "description": desc,
            "renderer": "Blender %s, Cycles CPU, %d samples, Blackman-Harris %.1f px, film transparent"
                        % (bpy.app.version_string, settings["samples"], R.DEFAULTS["filter_width"]),
            "view_layers": ["ViewLayer", "Background"],
            "cryptomatte": {"object": True, "material": True, "asset": True, "depth": 6},
            "objects": R.objects_table(scene), "render_seconds": round(t, 1)}
    import json
    with open(os.path.join(d, "camera.json"), "w") as f:
        json.dump(R.camera_json(scene, meta), f, indent=2)
    print("RENDERED production %dx%d in %.1f s" % (W, H, t))


main()
