# Blender (3.4) script: renders inkwell's test sequences (tests/sequences/<name>/), for the
# flicker measure (flicker.py): per frame a G-buffer with Blender's Vector (motion) pass and
# Freestyle's lines, exactly as the public scenes are made (../shared/data/tools/render_lib.py).
#
#   blender -b --factory-startup --python-exit-code 1 -P tests/sequences/make_sequence.py -- \
#       [--out DIR] [--frames N] [SEQUENCE ...]
#
# SEQUENCE: see SEQUENCES at the bottom (default: all). --out: parent folder (default: the folder
# of this script). Writes DIR/<name>/NNNN/{gbuffer.exr, camera.json, freestyle.png} for
# frames 1..N, then keeps in gbuffer.exr only what the ink and the measure read: Depth, IndexMA,
# IndexOB (float32), Normal and Vector Z, W (half: 3e-4 of a unit normal, 1/100 px of motion at
# the 20 px these sequences move; half-float normals are one of the hard cases the reader
# handles), ZIP. Vector X, Y (the motion to the previous frame) are dropped: the measure, and a
# mode that looks back, carry frame t-1 forward with its own Z, W. (orbit_trio, rendered first,
# still has them.) Combined and beauty.png are dropped to keep the folder small (the ink does not read them).
#
# Blender's Vector pass (motion blur off), in pixels, +Y up the image: X, Y relate the pixel to
# the previous frame, Z, W to the next (their signs: flicker.py frame_motion, checked on the
# sequence itself with --check-convention).
# NEEDS render_lib.py from ../shared/data/tools (or $INKWELL_SHARED_DATA/tools) and oiiotool.
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


sys.path.insert(0, os.path.join(HERE, "..", "scenes"))
import render_lib_path  # noqa: E402

render_lib_path.add("make_sequence.py")
import bpy  # noqa: E402
import render_lib as R  # noqa: E402

W, H = 480, 270  # 1 px lines: render_lib draws 2 px per 540 rows
KEEP = {"ViewLayer.Depth.Z": "float", "ViewLayer.IndexMA.X": "float", "ViewLayer.IndexOB.X": "float",
        "ViewLayer.Normal.X": "half", "ViewLayer.Normal.Y": "half", "ViewLayer.Normal.Z": "half",
        "ViewLayer.Vector.Z": "half", "ViewLayer.Vector.W": "half"}


def grey(v, a=1.0):
    return (v, v, v, a)


def linear(obj, path, values_by_frame):
    """Keyframe obj.<path> at each (frame, value), linear between them (constant speed)."""
    for frame, value in values_by_frame:
        setattr(obj, path, value)
        obj.keyframe_insert(data_path=path, frame=frame)
    for fc in obj.animation_data.action.fcurves:
        for k in fc.keyframe_points:
            k.interpolation = "LINEAR"


def sequence_orbit_trio(frames):
    """The public suzanne_trio's kind of scene: Suzanne, a torus and a cube on a ground plane;
    the camera orbits the group by 40 degrees while Suzanne turns 120 degrees about her axis."""
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    suz_m = R.material("suzanne", (0.75, 0.22, 0.18, 1), 2, roughness=0.45)
    tor_m = R.material("torus", (0.20, 0.45, 0.80, 1), 3, roughness=0.35)
    cube_m = R.material("cube", (0.30, 0.70, 0.30, 1), 4, roughness=0.55)
    R.ground_plane(200.0, ground_m, 1)
    suz = R.import_obj("suzanne.obj", "suzanne", 2, [suz_m], location=(-1.2, -1.0, 0.70),
                       rotation_deg=(0, 0, -20), scale=0.7)
    R.primitive("torus", "torus", 3, tor_m, location=(0.9, 0.8, 1.35), rotation_deg=(70, 0, 15),
                major_segments=64, minor_segments=24, major_radius=1.0, minor_radius=0.35)
    R.primitive("cube", "cube", 4, cube_m, location=(2.4, 3.5, 1.0), rotation_deg=(0, 0, 30),
                smooth=True, auto_smooth_deg=30.0, size=2.0)
    R.sun((48, 0, 35), 3.0)
    cam = R.camera((0.0, -8.0, 1.6), (0.3, 1.0, 0.7), lens_mm=35.0, clip_start=0.1, clip_end=250.0)
    pivot = R.link(bpy.data.objects.new("orbit", None))
    pivot.location = (0.3, 1.0, 0.0)
    cam.location = (0.0 - 0.3, -8.0 - 1.0, 1.6)
    cam.parent = pivot
    linear(pivot, "rotation_euler", [(1, (0, 0, 0)), (frames, (0, 0, math.radians(40)))])
    z0 = suz.rotation_euler[2]
    linear(suz, "rotation_euler", [(1, (suz.rotation_euler[0], suz.rotation_euler[1], z0)),
                                  (frames, (suz.rotation_euler[0], suz.rotation_euler[1], z0 + math.radians(120)))])
    return ("suzanne_trio's kind of scene, %d frames: the camera orbits the group by 40 degrees about a vertical "
            "axis while Suzanne turns 120 degrees about hers (both at constant speed)" % frames)


def sequence_dolly_bunny(frames):
    """The public bunny's kind of scene: the bunny on a ground plane; the camera moves in from
    its distance to 0.85 of it while the bunny turns 45 degrees (its ears' outlines sweep across
    pixels)."""
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    bun_m = R.material("bunny", (0.80, 0.72, 0.60, 1), 2, roughness=0.5)
    R.ground_plane(100.0, ground_m, 1)
    bunny = R.import_obj("bunny.obj", "bunny", 2, [bun_m], location=(0, 0, 0), rotation_deg=(0, 0, 0), scale=0.1)
    R.set_smooth(bunny, True)
    R.sun((45, 0, -40), 3.0)
    target = (0.0, 0.0, 0.5)
    start = (1.65, -2.55, 1.2)
    end = tuple(t + (a - t) * 0.85 for a, t in zip(start, target))  # the same line of sight, 0.85 as far
    cam = R.camera(start, target, lens_mm=50.0, clip_start=0.05, clip_end=200.0)
    linear(cam, "location", [(1, start), (frames, end)])
    linear(bunny, "rotation_euler", [(1, (0, 0, 0)), (frames, (0, 0, math.radians(45)))])
    return ("the public bunny's kind of scene, %d frames: the camera moves in along its line of sight to 0.85 of "
            "the distance while the bunny turns 45 degrees (both at constant speed)" % frames)


def strip(out_dir):
    exr = os.path.join(out_dir, "gbuffer.exr")
    tmp = os.path.join(out_dir, "gbuffer.tmp-strip.exr")
    cmd = ["oiiotool", "--nosoftwareattrib", exr, "--ch", ",".join(KEEP)]
    for name, kind in KEEP.items():
        cmd += ["-d", "%s=%s" % (name, kind)]
    subprocess.run(cmd + ["--compression", "zip", "-o", tmp], check=True)
    os.replace(tmp, exr)
    os.remove(os.path.join(out_dir, "beauty.png"))


SEQUENCES = {"orbit_trio": sequence_orbit_trio, "dolly_bunny": sequence_dolly_bunny}


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out, frames, names, i = HERE, 24, [], 0
    while i < len(argv):
        if argv[i] in ("--out", "--frames"):
            if argv[i] == "--out":
                out = argv[i + 1]
            else:
                frames = int(argv[i + 1])
            i += 2
            continue
        if argv[i] not in SEQUENCES:
            raise SystemExit("make_sequence.py: unknown sequence %r (known: %s)" % (argv[i], " ".join(SEQUENCES)))
        names.append(argv[i])
        i += 1
    for name in names or list(SEQUENCES):
        scene = R.new_scene()
        desc = SEQUENCES[name](frames)
        settings = R.configure(scene, W, H)
        scene.view_layers[0].use_pass_vector = True
        scene.render.use_motion_blur = False  # the Vector pass needs it off
        scene.frame_start, scene.frame_end = 1, frames
        for f in range(1, frames + 1):
            scene.frame_set(f)
            d = os.path.join(out, name, "%04d" % f)
            t = R.render(scene, d, name, desc + "; frame %d" % f, settings)
            strip(d)
            print("RENDERED %s frame %d %dx%d in %.1f s" % (name, f, W, H, t))


main()
