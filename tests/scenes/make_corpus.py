# Blender (3.4) script: builds and renders inkwell's own test-scene corpus (tests/scenes/).
#
#   blender -b --factory-startup --python-exit-code 1 -P tests/scenes/make_corpus.py -- \
#       [--out DIR] [--preview] [SCENE ...]
#
# SCENE: see SCENES at the bottom (default: all). --out: parent folder of the scene folders
# (default: the folder of this script). --preview: 1/4 resolution, 4 samples (composition only).
#
# NEEDS the shared data tools: this script imports render_lib.py (scene helpers, Cycles / pass /
# Freestyle / EXR settings, camera.json writer) from ../shared/data/tools next to the repository
# (i.e. ../../../shared/data/tools from this file), or from $INKWELL_SHARED_DATA/tools. A clone
# without ../shared cannot regenerate the scenes (the rendered files are in the repository).
# It also needs `oiiotool` (Debian: openimageio-tools) for the last step below.
#
# It is a render_lib scene script like ../shared/data/tools/scenes_public.py, so the shared
# export_scene_obj.py and freestyle_types.py run it with --script (see README.md here).
#
# Per scene folder, render_lib.render writes gbuffer.exr, camera.json, beauty.png and
# freestyle.png; then, only after a real render (beauty.png present), this script
#   - rewrites gbuffer.exr with oiiotool keeping Depth, IndexMA, IndexOB and Normal only (float32,
#     ZIP, Blender's channel names): Combined is dropped to save space, Freestyle because it is
#     the answer (kept as freestyle.png), as was done for the public scenes;
#   - removes beauty.png.
# Object and material ids stay float32, as Blender 3.4 writes them (it cannot write uint).
# Geometry is built from primitives, bmesh and modifiers only, with fixed random seeds.
import math
import os
import random
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


sys.path.insert(0, HERE)
import render_lib_path  # noqa: E402

render_lib_path.add("make_corpus.py")
import bmesh  # noqa: E402
import bpy  # noqa: E402
import mathutils  # noqa: E402
import render_lib as R  # noqa: E402

KEEP_CHANNELS = ("ViewLayer.Depth.Z", "ViewLayer.IndexMA.X", "ViewLayer.IndexOB.X",
                 "ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z")


def grey(v, a=1.0):
    return (v, v, v, a)


# ------------------------------------------------------------------ geometry helpers
def box(bm, center, size, rot_z_deg=0.0, rot_x_deg=0.0):
    """Axis-aligned (then rotated) box into bm; size = full extents (x, y, z)."""
    m = (mathutils.Matrix.Translation(center)
         @ mathutils.Matrix.Rotation(math.radians(rot_z_deg), 4, "Z")
         @ mathutils.Matrix.Rotation(math.radians(rot_x_deg), 4, "X")
         @ mathutils.Matrix.Diagonal((size[0], size[1], size[2], 1.0)))
    bmesh.ops.create_cube(bm, size=1.0, matrix=m)


def join(objs, name):
    """Join objects into the first one (one mesh, one pass_index: the first object's)."""
    bpy.ops.object.select_all(action="DESELECT")
    for o in objs:
        o.select_set(True)
    bpy.context.view_layer.objects.active = objs[0]
    for o in objs:  # bake each part's transform, so the joined object has none
        o.data.transform(o.matrix_basis)
        o.matrix_basis = mathutils.Matrix.Identity(4)
    bpy.ops.object.join()
    o = bpy.context.view_layer.objects.active
    o.name = name
    return o


def tube_along(name, pass_index, mat, fn, n_along, n_around, radius):
    """Closed tube (no border) around the closed curve fn(t), t in [0, 2pi). The ring frame uses
    the fixed up vector Z (the curve's tangent must never be vertical)."""
    bm = bmesh.new()
    rings = []
    up = mathutils.Vector((0, 0, 1))
    for i in range(n_along):
        t = 2 * math.pi * i / n_along
        p = mathutils.Vector(fn(t))
        tan = (mathutils.Vector(fn(t + 1e-4)) - mathutils.Vector(fn(t - 1e-4))).normalized()
        nrm = tan.cross(up).normalized()
        bin_ = tan.cross(nrm).normalized()
        ring = []
        for j in range(n_around):
            a = 2 * math.pi * j / n_around
            ring.append(bm.verts.new(p + radius * (math.cos(a) * nrm + math.sin(a) * bin_)))
        rings.append(ring)
    for i in range(n_along):
        r0, r1 = rings[i], rings[(i + 1) % n_along]
        for j in range(n_around):
            k = (j + 1) % n_around
            bm.faces.new((r0[j], r0[k], r1[k], r1[j]))
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    obj = R.mesh_from_bmesh(name, bm, pass_index, [mat])
    R.set_smooth(obj, True)
    return obj


def half_pipe(name, pass_index, mat, radius, length, segments, smooth=True):
    """Open half cylinder along Y (angles 0..180 deg in the XZ plane, the arch up), normals
    pointing outward (away from the axis): its inside shows back faces."""
    bm = bmesh.new()
    rows = []
    for y in (-length / 2, length / 2):
        rows.append([bm.verts.new((radius * math.cos(math.pi * i / segments), y,
                                   radius * math.sin(math.pi * i / segments)))
                     for i in range(segments + 1)])
    for i in range(segments):
        bm.faces.new((rows[0][i], rows[0][i + 1], rows[1][i + 1], rows[1][i]))
    for f in bm.faces:  # outward: normal . (centre - axis) > 0
        c = f.calc_center_median()
        f.normal_update()
        if f.normal.dot(mathutils.Vector((c.x, 0, c.z))) < 0:
            f.normal_flip()
    obj = R.mesh_from_bmesh(name, bm, pass_index, [mat])
    R.set_smooth(obj, smooth)
    return obj


def modifier(obj, kind, **kw):
    m = obj.modifiers.new(kind.lower(), kind)
    for k, v in kw.items():
        setattr(m, k, v)
    return m


# ------------------------------------------------------------------ scenes
def scene_thin_fence():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    wood = R.material("wood", (0.55, 0.38, 0.22, 1), 2, roughness=0.6)
    chair_m = R.material("chair", (0.20, 0.35, 0.55, 1), 3, roughness=0.5)
    R.ground_plane(200.0, ground_m, 1)
    # fence: 3 cm box posts every 10 cm along x = -1 from y = 1 to y = 41, two rails in front
    bm = bmesh.new()
    n_posts = 400
    for i in range(n_posts):
        box(bm, (-1.0, 1.0 + 0.1 * i, 0.45), (0.03, 0.03, 0.9))
    for z in (0.2, 0.75):
        box(bm, (-0.97, 1.0 + 0.05 * (n_posts - 1), z), (0.02, 0.1 * n_posts, 0.04))
    R.mesh_from_bmesh("fence", bm, 2, [wood])

    def chair(name, idx, loc, rot):
        bm = bmesh.new()
        s, leg, h = 0.42, 0.025, 0.45
        box(bm, (0, 0, h + 0.015), (s, s, 0.03))  # seat
        for sx in (-1, 1):
            for sy in (-1, 1):
                box(bm, (sx * (s - leg) / 2, sy * (s - leg) / 2, h / 2), (leg, leg, h))
        for sx in (-1, 1):  # back posts
            box(bm, (sx * (s - leg) / 2, (s - leg) / 2, h + 0.03 + 0.225), (leg, leg, 0.45))
        box(bm, (0, (s - leg) / 2, h + 0.03 + 0.435), (s, leg, 0.03))  # top rail
        n, w = 5, 0.015
        gap = (s - 2 * leg - n * w) / (n + 1)
        for k in range(n):  # vertical slats, ~5 cm gaps
            x = -s / 2 + leg + gap * (k + 1) + w * (k + 0.5)
            box(bm, (x, (s - leg) / 2, h + 0.03 + 0.21), (w, 0.01, 0.42))
        bmesh.ops.rotate(bm, verts=bm.verts, cent=(0, 0, 0),
                         matrix=mathutils.Matrix.Rotation(math.radians(rot), 3, "Z"))
        o = R.mesh_from_bmesh(name, bm, idx, [chair_m])
        o.location = loc
        return o

    chair("chair_near", 3, (0.6, 3.6, 0.0), 200)
    chair("chair_mid", 4, (0.9, 7.5, 0.0), 160)
    chair("chair_far", 5, (1.6, 16.0, 0.0), 215)
    R.sun((50, 0, 35), 3.0)
    R.camera((0.0, 0.0, 1.2), (-0.3, 10.0, 0.5), lens_mm=35.0, clip_start=0.05, clip_end=250.0)
    return ("Thin structures, flat shaded: a fence of 400 box-section posts (3 x 3 cm, 10 cm apart) "
            "with two rails in front, one mesh, receding from 1 m to 41 m at a grazing angle (posts and "
            "gaps shrink from ~20 px to below a pixel); three chairs (one mesh each) at 3, 7.5 and "
            "16 m with 2.5 cm legs and 1.5 cm back slats ~5 cm apart. Ground 200 x 200.")


def scene_self_overlap():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    skin = R.material("skin", (0.85, 0.60, 0.45, 1), 2, roughness=0.5)
    eye = R.material("eye", grey(0.05), 3, roughness=0.3)
    tube_m = R.material("tube", (0.25, 0.55, 0.65, 1), 4, roughness=0.4)
    R.ground_plane(100.0, ground_m, 1)
    parts = [
        R.primitive("uv_sphere", "body", 2, skin, location=(0, 0, 0.78), scale=(0.34, 0.28, 0.44),
                    segments=48, ring_count=24),
        R.primitive("uv_sphere", "head", 2, skin, location=(0, -0.02, 1.42), scale=(0.25, 0.24, 0.24),
                    segments=48, ring_count=24),
        # ears bent forward and down over the head (in front of it from the camera)
        R.primitive("uv_sphere", "ear_l", 2, skin, location=(-0.16, -0.16, 1.62),
                    rotation_deg=(-55, 0, -15), scale=(0.06, 0.035, 0.22), segments=24, ring_count=12),
        R.primitive("uv_sphere", "ear_r", 2, skin, location=(0.16, -0.16, 1.62),
                    rotation_deg=(-55, 0, 15), scale=(0.06, 0.035, 0.22), segments=24, ring_count=12),
        # arms crossing in front of the belly
        R.primitive("cylinder", "arm_l", 2, skin, location=(-0.05, -0.30, 0.86),
                    rotation_deg=(0, 70, 25), vertices=20, radius=0.06, depth=0.62,
                    auto_smooth_deg=50.0),
        R.primitive("cylinder", "arm_r", 2, skin, location=(0.05, -0.33, 0.74),
                    rotation_deg=(0, -70, -25), vertices=20, radius=0.06, depth=0.62,
                    auto_smooth_deg=50.0),
        R.primitive("uv_sphere", "hand_l", 2, skin, location=(0.24, -0.44, 0.97), scale=(0.075,) * 3,
                    segments=24, ring_count=12),
        R.primitive("uv_sphere", "hand_r", 2, skin, location=(-0.24, -0.46, 0.63), scale=(0.075,) * 3,
                    segments=24, ring_count=12),
        # legs: one straight, one lifted forward across the other
        R.primitive("cylinder", "leg_l", 2, skin, location=(-0.14, 0.0, 0.2), vertices=20,
                    radius=0.085, depth=0.42, auto_smooth_deg=50.0),
        R.primitive("cylinder", "leg_r", 2, skin, location=(0.02, -0.28, 0.38),
                    rotation_deg=(75, 0, -30), vertices=20, radius=0.085, depth=0.5,
                    auto_smooth_deg=50.0),
        R.primitive("cone", "nose", 2, skin, location=(0, -0.27, 1.40), rotation_deg=(90, 0, 0),
                    vertices=16, radius1=0.05, depth=0.12, smooth=False),
        R.primitive("uv_sphere", "eye_l", 2, eye, location=(-0.09, -0.22, 1.50), scale=(0.04,) * 3,
                    segments=16, ring_count=8),
        R.primitive("uv_sphere", "eye_r", 2, eye, location=(0.09, -0.22, 1.50), scale=(0.04,) * 3,
                    segments=16, ring_count=8),
    ]
    ch = join(parts, "character")
    ch.data.use_auto_smooth = True  # keeps the cylinder caps sharp, the spheres smooth
    ch.data.auto_smooth_angle = math.radians(50.0)

    def trefoil(t, s=0.3):
        return (s * (math.sin(t) + 2 * math.sin(2 * t)), s * (math.cos(t) - 2 * math.cos(2 * t)),
                -s * math.sin(3 * t))

    knot = tube_along("knot", 3, tube_m, trefoil, 240, 16, 0.11)
    knot.rotation_euler = (math.radians(80), 0, math.radians(10))
    knot.location = (1.45, 0.6, 1.05)
    R.sun((45, 0, 30), 3.0)
    R.camera((0.45, -4.6, 1.5), (0.55, 0.0, 0.9), lens_mm=40.0, clip_start=0.05, clip_end=200.0)
    return ("Self-overlap: a character joined from 13 primitives into ONE mesh (smooth; flat cone "
            "nose; eye material inside the same object): ears bent forward over the head, arms "
            "crossing in front of the belly, one leg lifted across the other, so its outlines pass "
            "in front of the same object (IndexOB and IndexMA do not change across them). A closed "
            "trefoil-knot tube (one smooth mesh) crosses in front of itself three times.")


def scene_interpenetration():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    block_m = R.material("block", (0.70, 0.70, 0.66, 1), 2, roughness=0.6)
    pipe_m = R.material("pipe", (0.55, 0.58, 0.62, 1), 3, roughness=0.35, metallic=0.6)
    ball_m = R.material("ball", (0.80, 0.30, 0.20, 1), 4, roughness=0.45)
    a_m = R.material("box_a", (0.30, 0.65, 0.30, 1), 5, roughness=0.55)
    b_m = R.material("box_b", (0.25, 0.45, 0.80, 1), 6, roughness=0.55)
    self_m = R.material("self", (0.80, 0.70, 0.30, 1), 7, roughness=0.5)
    R.ground_plane(100.0, ground_m, 1)
    R.primitive("cube", "block", 2, block_m, location=(-1.6, 0.6, 0.5), rotation_deg=(0, 0, 15),
                smooth=False, size=1.0)
    # pipe entering the block's side at an angle, closed caps, auto smooth
    R.primitive("cylinder", "pipe", 3, pipe_m, location=(-0.9, 0.2, 0.55),
                rotation_deg=(0, 70, -20), vertices=32, radius=0.12, depth=1.6,
                auto_smooth_deg=30.0)
    # ball sunk into the ground (centre 0.25 below its radius)
    R.primitive("uv_sphere", "ball_sunk", 4, ball_m, location=(-0.1, -1.0, 0.2), scale=(0.45,) * 3,
                segments=48, ring_count=24)
    # two boxes passing through each other (separate objects)
    R.primitive("cube", "box_a", 5, a_m, location=(1.0, 0.3, 0.45), rotation_deg=(0, 0, 20),
                smooth=False, size=0.9)
    R.primitive("cube", "box_b", 6, b_m, location=(1.35, 0.0, 0.7), rotation_deg=(30, 20, -10),
                smooth=False, size=0.7)
    # one mesh passing through itself: two crossed bars in one mesh; a ring pierced by a bar
    bm = bmesh.new()
    box(bm, (0, 0, 0), (1.0, 0.18, 0.18), rot_z_deg=30)
    box(bm, (0, 0, 0), (1.0, 0.18, 0.18), rot_z_deg=-40, rot_x_deg=20)
    cross = R.mesh_from_bmesh("cross_self", bm, 7, [self_m])
    cross.location = (1.9, 1.9, 0.45)
    ring = R.primitive("torus", "ring", 8, self_m, location=(-0.6, 2.3, 0.8), rotation_deg=(75, 0, 10),
                       major_segments=48, minor_segments=16, major_radius=0.5, minor_radius=0.12)
    bar = R.primitive("cylinder", "bar", 8, self_m, location=(-0.35, 2.3, 0.45),
                      rotation_deg=(0, 60, 10), vertices=24, radius=0.07, depth=1.4,
                      auto_smooth_deg=30.0)
    r = join([ring, bar], "ring_pierced")
    r.data.use_auto_smooth = True
    r.data.auto_smooth_angle = math.radians(30.0)
    R.sun((48, 0, 30), 3.0)
    R.camera((0.3, -5.2, 2.6), (0.2, 0.8, 0.5), lens_mm=35.0, clip_start=0.05, clip_end=200.0)
    return ("Interpenetration: a pipe (cylinder, auto smooth 30) entering a flat block's side; a "
            "smooth ball sunk into the ground; two flat boxes passing through each other (separate "
            "objects, ids 5 and 6); meshes passing through themselves: two crossed flat bars in one "
            "object (id 7) and a smooth ring pierced by a bar through its tube, joined (id 8), both "
            "material 7. "
            "Intersection curves are not mesh edges: Freestyle draws no line there.")


def scene_bevelled():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("floor", grey(0.45), 1, roughness=0.8)
    steel = R.material("steel", (0.55, 0.58, 0.62, 1), 2, roughness=0.35, metallic=0.6)
    paint = R.material("paint", (0.85, 0.35, 0.08, 1), 3, roughness=0.5)
    alu = R.material("alu", (0.75, 0.76, 0.78, 1), 4, roughness=0.3, metallic=0.8)
    R.ground_plane(100.0, ground_m, 1)
    # bevelled block, harden normals (auto smooth 30)
    o = R.primitive("cube", "block_hard", 2, steel, location=(-0.9, 0.3, 0.3), rotation_deg=(0, 0, 25),
                    scale=(0.5, 0.35, 0.3), auto_smooth_deg=30.0)
    modifier(o, "BEVEL", width=0.04, segments=3, limit_method="ANGLE", harden_normals=True)
    # hex prism, bevel + weighted normals
    o = R.primitive("cylinder", "hex_weighted", 3, alu, location=(0.35, -0.35, 0.2), vertices=6,
                    radius=0.3, depth=0.4, auto_smooth_deg=30.0)
    modifier(o, "BEVEL", width=0.03, segments=2, limit_method="ANGLE")
    modifier(o, "WEIGHTED_NORMAL", keep_sharp=True, mode="FACE_AREA")
    # L bracket from bmesh, bevel 4 segments, harden normals, painted top faces
    bm = bmesh.new()  # closed L-profile prism: profile in XZ, extruded along Y
    prof = [(-0.45, 0.0), (0.45, 0.0), (0.45, 0.6), (0.35, 0.6), (0.35, 0.1), (-0.45, 0.1)]
    front = bm.faces.new([bm.verts.new((x, -0.175, z)) for x, z in prof])
    ext = bmesh.ops.extrude_face_region(bm, geom=[front])
    bmesh.ops.translate(bm, vec=(0, 0.35, 0),
                        verts=[e for e in ext["geom"] if isinstance(e, bmesh.types.BMVert)])
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    o = R.mesh_from_bmesh("bracket", bm, 4, [steel, paint])
    for p in o.data.polygons:
        if p.normal.z > 0.9:
            p.material_index = 1
    R.set_smooth(o, True, auto_smooth_deg=30.0)
    o.location = (0.9, 0.9, 0.0)
    o.rotation_euler = (0, 0, math.radians(-30))
    modifier(o, "BEVEL", width=0.02, segments=4, limit_method="ANGLE", harden_normals=True)
    # round boss: 32-gon cylinder, bevel + harden normals
    o = R.primitive("cylinder", "boss_hard", 5, alu, location=(-0.25, 1.2, 0.3), vertices=32,
                    radius=0.25, depth=0.6, auto_smooth_deg=30.0)
    modifier(o, "BEVEL", width=0.03, segments=3, limit_method="ANGLE", harden_normals=True)
    # flat-shaded bevelled box: 2 segments, 30 deg steps (no crease at 120 deg)
    o = R.primitive("cube", "block_flat", 6, paint, location=(1.75, -0.2, 0.2), rotation_deg=(0, 0, -15),
                    scale=(0.2, 0.3, 0.2), smooth=False)
    modifier(o, "BEVEL", width=0.05, segments=2, limit_method="ANGLE")
    R.sun((40, 0, 25), 3.0)
    R.camera((2.4, -3.4, 2.2), (0.35, 0.35, 0.2), lens_mm=45.0, clip_start=0.05, clip_end=200.0)
    return ("Bevelled mechanical parts: block (bevel 3 seg, harden normals, auto smooth 30), hex "
            "prism (bevel 2 seg + weighted-normal modifier, keep sharp), L bracket (bevel 4 seg, "
            "harden normals, painted top faces = material boundary in one mesh), 32-gon boss "
            "(bevel 3 seg, harden normals), and a FLAT-shaded box with a 2-segment bevel (30 deg "
            "steps, no Freestyle crease at 120 deg). Bevel steps are 30-45 deg: not creases.")


def displace_tex(name, kind, **kw):
    t = bpy.data.textures.new(name, kind)
    for k, v in kw.items():
        setattr(t, k, v)
    return t


def scene_displaced():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    rock_m = R.material("rock", (0.55, 0.50, 0.45, 1), 2, roughness=0.7)
    blob_m = R.material("blob", (0.40, 0.60, 0.35, 1), 3, roughness=0.5)
    coral_m = R.material("coral", (0.85, 0.45, 0.40, 1), 4, roughness=0.5)
    R.ground_plane(100.0, ground_m, 1)
    clouds = displace_tex("clouds", "CLOUDS", noise_scale=0.45, noise_depth=2)
    vor = displace_tex("voronoi", "VORONOI", noise_scale=0.25)
    stucci = displace_tex("stucci", "STUCCI", noise_scale=0.3, turbulence=5.0)
    # smooth rock: ico sphere, render-level subdivision, clouds displacement
    o = R.primitive("ico_sphere", "rock", 2, rock_m, location=(-1.0, 0.4, 0.55), subdivisions=4,
                    radius=0.6)
    modifier(o, "SUBSURF", levels=0, render_levels=2)
    modifier(o, "DISPLACE", texture=clouds, strength=0.35, mid_level=0.5, texture_coords="LOCAL")
    # blob with voronoi cells
    o = R.primitive("uv_sphere", "blob", 3, blob_m, location=(0.55, -0.3, 0.45), segments=48,
                    ring_count=24, radius=0.45)
    modifier(o, "SUBSURF", levels=0, render_levels=2)
    modifier(o, "DISPLACE", texture=vor, strength=0.12, mid_level=0.5, texture_coords="LOCAL")
    # coral torus with stucci bumps
    o = R.primitive("torus", "coral", 4, coral_m, location=(0.9, 1.3, 0.45), rotation_deg=(60, 0, 30),
                    major_segments=48, minor_segments=16, major_radius=0.45, minor_radius=0.18)
    modifier(o, "SUBSURF", levels=0, render_levels=2)
    modifier(o, "DISPLACE", texture=stucci, strength=0.08, mid_level=0.5, texture_coords="LOCAL")
    # faceted low-poly rock: FLAT shading, coarse displacement (creases between facets)
    o = R.primitive("ico_sphere", "rock_flat", 5, rock_m, location=(-0.2, -1.3, 0.3), subdivisions=2,
                    radius=0.35, smooth=False)
    modifier(o, "SUBSURF", levels=0, render_levels=1)
    modifier(o, "DISPLACE", texture=clouds, strength=0.3, mid_level=0.5, texture_coords="LOCAL")
    R.sun((45, 0, -35), 3.0)
    R.camera((0.6, -4.2, 2.3), (0.0, 0.2, 0.35), lens_mm=40.0, clip_start=0.05, clip_end=200.0)
    return ("Displacement: an ico-sphere rock (subdivision render level 2, clouds displacement), a "
            "blob (voronoi cells), a torus with stucci bumps (all smooth), and a flat-shaded faceted "
            "rock (render level 1, clouds): procedural-texture displace modifiers after render-level "
            "subdivision, so the rendered mesh is much denser than the viewport one.")


def many_objects(with_ids):
    R.world((0.05, 0.055, 0.06), 1.0)
    idx = (lambda i: i) if with_ids else (lambda i: 0)
    ground_m = R.material("ground", grey(0.55), idx(1), roughness=0.8)
    cols = [(0.75, 0.22, 0.18, 1), (0.20, 0.45, 0.80, 1), (0.30, 0.70, 0.30, 1),
            (0.80, 0.75, 0.30, 1), (0.60, 0.35, 0.70, 1), (0.85, 0.55, 0.20, 1)]
    mats = [R.material("m%d" % k, c, idx(k + 2), roughness=0.5) for k, c in enumerate(cols)]
    R.ground_plane(60.0, ground_m, idx(1))
    rnd = random.Random(20261220)
    kinds = ["cube", "ico_sphere", "uv_sphere", "cylinder", "cone", "torus"]
    n = 0
    for gy in range(14):
        for gx in range(15):
            if n >= 200:
                break
            kind = kinds[rnd.randrange(len(kinds))]
            s = rnd.uniform(0.08, 0.22)
            x = -5.6 + 0.8 * gx + rnd.uniform(-0.2, 0.2)
            y = -2.5 + 0.85 * gy + rnd.uniform(-0.2, 0.2)
            rz = rnd.uniform(0, 360)
            mat = mats[rnd.randrange(len(mats))]
            name = "%s_%03d" % (kind, n)
            pi = idx(n + 2)
            if kind == "cube":
                R.primitive("cube", name, pi, mat, location=(x, y, s), rotation_deg=(0, 0, rz),
                            smooth=False, size=2 * s)
            elif kind == "ico_sphere":
                R.primitive("ico_sphere", name, pi, mat, location=(x, y, s), subdivisions=2, radius=s,
                            smooth=rnd.random() < 0.5)
            elif kind == "uv_sphere":
                R.primitive("uv_sphere", name, pi, mat, location=(x, y, s), segments=16,
                            ring_count=8, radius=s)
            elif kind == "cylinder":
                R.primitive("cylinder", name, pi, mat, location=(x, y, 1.5 * s), rotation_deg=(0, 0, rz),
                            vertices=12, radius=0.7 * s, depth=3 * s, auto_smooth_deg=30.0)
            elif kind == "cone":
                R.primitive("cone", name, pi, mat, location=(x, y, s), rotation_deg=(0, 0, rz),
                            vertices=12, radius1=s, depth=2 * s, smooth=False)
            else:
                R.primitive("torus", name, pi, mat, location=(x, y, 0.3 * s),
                            rotation_deg=(0, 0, rz), major_segments=16, minor_segments=8,
                            major_radius=0.7 * s, minor_radius=0.3 * s)
            n += 1
    R.sun((50, 0, 30), 3.0)
    R.camera((0.0, -7.5, 4.2), (0.0, 3.0, 0.0), lens_mm=35.0, clip_start=0.05, clip_end=200.0)
    return n


def scene_many_objects():
    n = many_objects(True)
    return ("Many small objects: %d closed primitives (cubes flat, cones flat, ico spheres smooth or "
            "flat, uv spheres and tori smooth, cylinders auto smooth 30; 8-22 cm) on a jittered grid on "
            "an open 60 x 60 ground plane, seen from above at ~30 deg; every object has its own "
            "pass_index (2..%d), six materials (2..7), ground 1." % (n, n + 1))


def scene_many_objects_noid():
    n = many_objects(False)
    return ("many_objects with NO ids: the same %d primitives, but every object and material keeps "
            "Blender's default pass_index 0 (as users who never set them), so IndexOB = IndexMA = 0 "
            "everywhere, the same value as the background." % n)


def scene_depth_range():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    ring_m = R.material("ring", (0.80, 0.75, 0.30, 1), 2, roughness=0.4)
    suz_m = R.material("suzanne", (0.75, 0.22, 0.18, 1), 3, roughness=0.45)
    box_m = R.material("box", (0.30, 0.70, 0.30, 1), 4, roughness=0.55)
    tower_m = R.material("tower", (0.60, 0.62, 0.66, 1), 5, roughness=0.6)
    sph_m = R.material("sphere", (0.20, 0.45, 0.80, 1), 6, roughness=0.5)
    R.ground_plane(8000.0, ground_m, 1)
    # near: a torus 0.3 m in front of the camera (camera at (0, 0, 1.6) looking along +Y)
    R.primitive("torus", "ring_near", 2, ring_m, location=(-0.11, 0.3, 1.52), rotation_deg=(80, 0, 25),
                major_segments=48, minor_segments=16, major_radius=0.045, minor_radius=0.015)
    R.import_obj("suzanne.obj", "suzanne", 3, [suz_m], location=(0.8, 5.0, 0.9), rotation_deg=(0, 0, 160),
                 scale=0.5)
    R.primitive("cube", "box_20m", 4, box_m, location=(-3.0, 20.0, 1.0), rotation_deg=(0, 0, 30),
                smooth=False, size=2.0)
    R.primitive("cube", "box_80m", 7, box_m, location=(9.0, 80.0, 2.0), rotation_deg=(0, 0, 10),
                smooth=False, size=4.0)
    for k, (x, y, w, h) in enumerate([(-120, 500, 30, 110), (80, 900, 40, 160), (-400, 1500, 60, 220),
                                      (300, 2400, 80, 120)]):
        R.primitive("cube", "tower_%dm" % y, 8 + k, tower_m, location=(x, y, h / 2),
                    rotation_deg=(0, 0, 20 * k + 10), scale=(w / 2, w / 2, h / 2), smooth=False)
    R.primitive("uv_sphere", "sphere_3000m", 12, sph_m, location=(650, 3000, 150), segments=48,
                ring_count=24, radius=150)
    R.sun((60, 0, 30), 3.0)
    R.camera((0.0, 0.0, 1.6), (0.0, 100.0, 1.0), lens_mm=35.0, clip_start=0.01, clip_end=10000.0)
    return ("Very large depth range: a small torus 0.3 m from the camera, Suzanne at 5 m, flat boxes "
            "at 20 and 80 m, four flat towers at 500-2400 m, a smooth sphere (r 150 m) at 3000 m, on an "
            "8 km ground plane seen from 1.6 m (its far edge lies under the horizon); clip 0.01..10000 "
            "(near/far 1e6).")


def scene_grazing_open():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    tube_m = R.material("tube", (0.25, 0.55, 0.65, 1), 2, roughness=0.45)
    pipe_m = R.material("halfpipe", (0.80, 0.60, 0.30, 1), 3, roughness=0.5)
    sheet_m = R.material("sheet", (0.70, 0.30, 0.50, 1), 4, roughness=0.5)
    box_m = R.material("box", (0.30, 0.70, 0.30, 1), 5, roughness=0.55)
    R.ground_plane(200.0, ground_m, 1)
    # open cylinder lying on the ground, its axis 30 deg off the view direction: outside and inside
    R.primitive("cylinder", "open_tube", 2, tube_m, location=(-0.9, 2.5, 0.305),
                rotation_deg=(90, 0, 30), vertices=32, radius=0.3, depth=1.6,
                end_fill_type="NOTHING")
    # half-pipe standing as a curved wall, concave (back-face) side toward the camera
    hp = half_pipe("half_pipe", 3, pipe_m, 0.6, 0.9, 24)
    hp.rotation_euler = (math.radians(-90), 0, math.radians(15))
    hp.location = (0.9, 4.0, 0.47)
    # flat sheet (one quad) standing, its back face toward the camera, slightly above the ground
    R.primitive("plane", "sheet_back", 4, sheet_m, location=(2.3, 7.0, 0.61),
                rotation_deg=(-80, 0, 20), size=1.2, smooth=False)
    # closed references on the grazing ground
    R.primitive("cube", "box", 5, box_m, location=(-2.4, 6.0, 0.4), rotation_deg=(0, 0, 35),
                smooth=False, size=0.8)
    R.primitive("uv_sphere", "ball", 6, box_m, location=(0.1, 9.0, 0.5), segments=48, ring_count=24,
                radius=0.5)
    R.primitive("cone", "cone_far", 7, tube_m, location=(-1.2, 25.0, 0.6), vertices=24, radius1=0.6,
                depth=1.2, auto_smooth_deg=30.0)
    R.sun((55, 0, 20), 3.0)
    R.camera((0.0, -3.0, 0.28), (0.0, 8.0, -0.35), lens_mm=35.0, clip_start=0.05, clip_end=250.0)
    return ("Grazing ground and open meshes from both sides: camera 0.28 m above a 200 x 200 plane "
            "(looking ~3.3 deg down, the plane's far border under the horizon); an open cylinder lying "
            "30 deg off the view axis (outside front faces, inside back faces, both rims = borders); a "
            "half-pipe standing as a curved wall whose concave back-face side faces the camera; a "
            "single quad seen from its back; a flat box, a smooth ball and a cone for comparison.")


def scene_material_paint():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    red = R.material("red", (0.75, 0.22, 0.18, 1), 2, roughness=0.5)
    white = R.material("white", grey(0.80), 3, roughness=0.5)
    blue = R.material("blue", (0.20, 0.45, 0.80, 1), 4, roughness=0.4)
    yellow = R.material("yellow", (0.80, 0.75, 0.30, 1), 5, roughness=0.5)
    R.ground_plane(100.0, ground_m, 1)
    # checker cube: each face cut 4 x 4, alternate quads painted (coplanar boundaries)
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    bmesh.ops.subdivide_edges(bm, edges=bm.edges[:], cuts=3, use_grid_fill=True)
    o = R.mesh_from_bmesh("checker_cube", bm, 2, [red, white])
    for poly in o.data.polygons:
        c = poly.center
        k = sum(int(math.floor((v + 0.5) * 4 + 1e-6)) for v in c)
        poly.material_index = k % 2
    o.location = (-1.3, 0.4, 0.5)
    o.rotation_euler = (0, 0, math.radians(30))
    # two-tone smooth sphere: lower half blue, a white band, upper half yellow
    o = R.primitive("uv_sphere", "two_tone_ball", 3, blue, location=(0.3, -0.5, 0.5), segments=48,
                    ring_count=24, radius=0.5)
    o.data.materials.append(white)
    o.data.materials.append(yellow)
    for poly in o.data.polygons:
        z = poly.center.z
        poly.material_index = 0 if z < -0.05 else (1 if z < 0.12 else 2)
    # smooth cylinder with a painted band (auto smooth 30: caps sharp)
    o = R.primitive("cylinder", "banded_can", 4, white, location=(1.5, 0.9, 0.5), vertices=48,
                    radius=0.35, depth=1.0, auto_smooth_deg=30.0)
    bm = bmesh.new()
    bm.from_mesh(o.data)
    bmesh.ops.bisect_plane(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:], plane_co=(0, 0, -0.1),
                           plane_no=(0, 0, 1))
    bmesh.ops.bisect_plane(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:], plane_co=(0, 0, 0.15),
                           plane_no=(0, 0, 1))
    bm.to_mesh(o.data)
    bm.free()
    o.data.materials.append(red)
    for poly in o.data.polygons:
        if abs(poly.normal.z) < 0.5 and -0.1 < poly.center.z < 0.15:
            poly.material_index = 1
    # flat sign board: a thin box, its front face cut 6 x 3 with a painted inset
    bm = bmesh.new()
    box(bm, (0, 0, 0), (1.2, 0.05, 0.6))
    front = [f for f in bm.faces if f.normal.y < -0.9]
    bmesh.ops.subdivide_edges(bm, edges=list({e for f in front for e in f.edges}), cuts=2,
                              use_grid_fill=True)
    o = R.mesh_from_bmesh("sign", bm, 5, [white, blue])
    for poly in o.data.polygons:
        c = poly.center
        if poly.normal.y < -0.9 and abs(c.x) < 0.25 and abs(c.z) < 0.15:
            poly.material_index = 1
    o.location = (-0.2, 1.8, 0.9)
    o.rotation_euler = (0, 0, math.radians(-10))
    R.sun((45, 0, 30), 3.0)
    R.camera((0.6, -4.2, 2.2), (0.1, 0.5, 0.55), lens_mm=40.0, clip_start=0.05, clip_end=200.0)
    return ("Material boundaries inside one mesh: a flat cube whose faces are cut 4 x 4 with alternate "
            "quads painted (coplanar boundaries plus boundaries on its edges), a smooth uv sphere in "
            "three bands (blue / white / yellow), a smooth can (auto smooth 30) with a painted band, "
            "and a flat sign board with a painted inset on its front. IndexMA changes where no "
            "geometric edge is.")


def scene_low_poly_smooth():
    R.world((0.05, 0.055, 0.06), 1.0)
    ground_m = R.material("ground", grey(0.55), 1, roughness=0.8)
    m = [R.material("lp%d" % k, c, k + 2, roughness=0.5) for k, c in enumerate(
        [(0.75, 0.22, 0.18, 1), (0.20, 0.45, 0.80, 1), (0.30, 0.70, 0.30, 1), (0.80, 0.75, 0.30, 1),
         (0.60, 0.35, 0.70, 1), (0.85, 0.55, 0.20, 1)])]
    R.ground_plane(100.0, ground_m, 1)
    # smooth shading everywhere, no auto smooth: normals hide the sharp geometry
    R.primitive("ico_sphere", "ico1_smooth", 2, m[0], location=(-1.5, 0.3, 0.5), subdivisions=1,
                radius=0.5)
    R.primitive("cube", "cube_smooth", 3, m[1], location=(-0.2, -0.6, 0.4), rotation_deg=(0, 0, 25),
                size=0.8)
    R.primitive("cylinder", "cyl8_smooth", 4, m[2], location=(0.9, 0.6, 0.5), vertices=8, radius=0.35,
                depth=1.0)
    R.primitive("torus", "torus_12x6_smooth", 5, m[3], location=(1.45, -1.0, 0.3),
                rotation_deg=(20, 0, 0), major_segments=12, minor_segments=6, major_radius=0.4,
                minor_radius=0.15)
    R.primitive("cone", "cone6_smooth", 6, m[4], location=(-0.7, 1.6, 0.5), vertices=6, radius1=0.45,
                depth=1.0)
    # for comparison: the same cube flat
    R.primitive("cube", "cube_flat", 7, m[5], location=(2.2, 1.8, 0.4), rotation_deg=(0, 0, 25),
                size=0.8, smooth=False)
    R.sun((45, 0, 30), 3.0)
    R.camera((0.4, -4.6, 2.3), (0.2, 0.4, 0.45), lens_mm=40.0, clip_start=0.05, clip_end=200.0)
    return ("Low-poly meshes shaded smooth WITHOUT auto smooth (common in exported assets): an ico "
            "sphere (subdivision 1, 80 faces), a cube, an 8-sided cylinder (caps smoothed into the "
            "sides), a 12 x 6 torus and a 6-sided cone; their geometric creases (Freestyle draws the "
            "cube's and caps' 90 deg edges) have continuous normals, and their outlines are polygons. "
            "A flat cube for comparison.")


SCENES = {
    "thin_fence": scene_thin_fence,
    "self_overlap": scene_self_overlap,
    "interpenetration": scene_interpenetration,
    "bevelled": scene_bevelled,
    "displaced": scene_displaced,
    "many_objects": scene_many_objects,
    "many_objects_noid": scene_many_objects_noid,
    "depth_range": scene_depth_range,
    "grazing_open": scene_grazing_open,
    "material_paint": scene_material_paint,
    "low_poly_smooth": scene_low_poly_smooth,
}
W, H = 960, 540


def strip_gbuffer(out_dir):
    """After a real render: keep Depth, IndexMA, IndexOB, Normal (float32, ZIP); drop beauty.png."""
    exr = os.path.join(out_dir, "gbuffer.exr")
    tmp = os.path.join(out_dir, "gbuffer.tmp-strip.exr")
    subprocess.run(["oiiotool", "--nosoftwareattrib", exr, "--ch", ",".join(KEEP_CHANNELS),
                    "-d", "float", "--compression", "zip", "-o", tmp], check=True)
    os.replace(tmp, exr)
    os.remove(os.path.join(out_dir, "beauty.png"))


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out = HERE
    preview = False
    names = []
    i = 0
    while i < len(argv):
        if argv[i] == "--out":
            out = argv[i + 1]
            i += 2
            continue
        if argv[i] == "--preview":
            preview = True
        else:
            if argv[i] not in SCENES:
                raise SystemExit("make_corpus.py: unknown scene %r (known: %s)"
                                 % (argv[i], " ".join(SCENES)))
            names.append(argv[i])
        i += 1
    names = names or list(SCENES)
    for name in names:
        scene = R.new_scene()
        desc = SCENES[name]()
        if preview:
            settings = R.configure(scene, W // 4, H // 4, samples=4)
        else:
            settings = R.configure(scene, W, H)
        d = os.path.join(out, name)
        if os.path.exists(os.path.join(d, "beauty.png")):
            os.remove(os.path.join(d, "beauty.png"))
        t = R.render(scene, d, name, desc, settings)
        if not preview and os.path.exists(os.path.join(d, "beauty.png")):  # a real render
            strip_gbuffer(d)
        print("RENDERED %s %dx%d in %.1f s" % (name, scene.render.resolution_x,
                                               scene.render.resolution_y, t))


main()
