"""Headless test of the Morph In-betweens add-on (python/blender/morph_inbetweens):

    blender -b --factory-startup --python-exit-code 1 \\
        --python python/blender/test_addon.py -- build/python

(ctest: python.blender, through run_test.sh). The add-on is enabled from this
folder, finds `morph` through its preferences (the folder after `--`), and
bakes a subdivided bar into the same bar bent by 90°. Checked:

- every baked key equals morph.Morph(...).frame(k/N) bit for bit (bound 0):
  the morph's frames are float32 and a shape key stores float32 coordinates,
  written with foreach_set from those very arrays, so nothing is rounded;
- the drivers' key values are the tents max(0, 1 - |t·N - k|), and the
  evaluated mesh is the blend of the two keys around t within 2^-20·M
  (M the largest coordinate magnitude): Blender's relative blending
  Basis + Σ w·(key - Basis) in float32 rounds each of its few operations
  (difference, product, sum: at most 2^-24 of a value under 2M each, and the
  weight, a float32, to 2^-24), a few 2^-24·M in all, bounded here by 16 of
  them; at t = k/N that blend is frame(k/N) itself;
- the action plays morph_t from 0 to 1 over the frame range; space WORLD;
- one mesh and its shape key; re-baking replaces the keys;
- the errors: different vertex counts, different polygons, a non-finite
  coordinate (the engine's message), a non-mesh, three objects, nothing to
  morph to;
- a saved copy of the file plays with the add-on disabled and Auto Run
  Python Scripts off.

Prints one line per check and "N passed, N failed"; any failure exits 1.
"""
import os
import sys
import tempfile
import traceback

sys.dont_write_bytecode = True  # no __pycache__ in the source tree (the add-on's folder)

import addon_utils
import bmesh
import bpy
import numpy as np

ADDON = "morph_inbetweens"
HERE = os.path.dirname(os.path.abspath(__file__))
MODULE_DIR = os.path.abspath(sys.argv[sys.argv.index("--") + 1]) if "--" in sys.argv else ""
ROUNDING = 2.0 ** -20  # relative to M, see above


def bar_mesh(name, cuts=7, bent=False):
    """A closed box bar 4 × 0.5 × 0.5 along x, every face cut into
    (cuts + 1)² quads but the end at x = 2, one n-gon; bent: the same bar bent
    by 90° about z (same topology)."""
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    bmesh.ops.subdivide_edges(bm, edges=bm.edges[:], cuts=cuts, use_grid_fill=True)
    bmesh.ops.scale(bm, vec=(4.0, 0.5, 0.5), verts=bm.verts)
    end = [f for f in bm.faces if all(v.co.x > 1.999 for v in f.verts)]
    bmesh.ops.dissolve_faces(bm, faces=end, use_verts=True)
    if bent:
        radius = 4.0 / (np.pi / 2)
        for v in bm.verts:
            theta = (v.co.x + 2.0) / 4.0 * (np.pi / 2)
            r = radius - v.co.y
            v.co.x, v.co.y = r * np.sin(theta) - 2.0, radius - r * np.cos(theta)
    mesh = bpy.data.meshes.new(name)
    bm.to_mesh(mesh)
    bm.free()
    return mesh


def add_object(name, data):
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def select(*objects, active):
    """Selects exactly these objects, `active` the active one."""
    for obj in bpy.context.scene.objects:
        obj.select_set(obj in objects)
    bpy.context.view_layer.objects.active = active


def positions(data):
    """(n, 3) float32 of a mesh's vertices or a shape key's data."""
    seq = data.vertices if hasattr(data, "vertices") else data.data
    out = np.empty(len(seq) * 3, np.float32)
    seq.foreach_get("co", out)
    return out.reshape(-1, 3)


def triangles(mesh):
    mesh.calc_loop_triangles()
    out = np.empty(len(mesh.loop_triangles) * 3, np.int32)
    mesh.loop_triangles.foreach_get("vertices", out)
    return out.reshape(-1, 3)


def evaluated(obj):
    """The object's evaluated vertex positions and key values after a
    depsgraph update (drivers and animation run)."""
    obj.update_tag()
    bpy.context.view_layer.update()
    ob = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    values = {kb.name: kb.value for kb in ob.data.shape_keys.key_blocks}
    mesh = ob.to_mesh()
    out = positions(mesh)
    ob.to_mesh_clear()
    return out, values


def morph_keys(obj, method):
    return [kb for kb in obj.data.shape_keys.key_blocks if kb.name.startswith(f"morph_{method}_")]


def check_blend(method, frames, t, values, got):
    """Key values are the tents at t; the evaluated mesh blends the keys
    around t (frames[0] the Basis, frames[k] key k) within rounding."""
    n = len(frames) - 1
    tc = min(max(t, 0.0), 1.0)
    for k in range(1, n + 1):
        want = max(0.0, 1.0 - abs(tc * n - k))
        value = values[f"morph_{method}_{k}"]
        assert abs(value - want) <= 1e-6, f"t={t}: key {k} is {value}, want {want}"
    k = min(int(np.floor(tc * n)), n - 1)
    s = tc * n - k
    want = (1.0 - s) * frames[k].astype(np.float64) + s * frames[k + 1]
    bound = ROUNDING * max(np.abs(f).max() for f in frames)
    err = np.abs(got - want).max()
    assert err <= bound, f"t={t}: evaluated mesh {err:.3g} from the keys' blend (bound {bound:.3g})"
    return err


def test_methods(src, tgt, morph):
    """Every method: keys equal the module's frames bit for bit; the drivers
    blend them."""
    n = 4
    v0, v1, tri = positions(src.data), positions(tgt.data), triangles(src.data)
    polygons = len(src.data.polygons)
    for method in morph.methods():
        select(src, tgt, active=tgt)
        bpy.ops.object.morph_bake_inbetweens(method=method, count=n)
        names = [kb.name for kb in src.data.shape_keys.key_blocks]
        assert names == ["Basis"] + [f"morph_{method}_{k}" for k in range(1, n + 1)], names
        keys = morph_keys(src, method)
        m = morph.Morph(v0, v1, tri, method=method)
        frames = [v0] + [m.frame(k / n) for k in range(1, n + 1)]
        for k, kb in enumerate(keys, 1):
            assert np.array_equal(positions(kb), frames[k]), f"{method}: key {k} != frame({k}/{n})"
            drivers = src.data.shape_keys.animation_data.drivers
            fcurve = drivers.find(f'key_blocks["{kb.name}"].value')
            assert fcurve.driver.is_simple_expression, f"{method}: key {k}'s driver needs Python"
        assert np.array_equal(positions(keys[-1]), v1), f"{method}: the last key is not the target"
        assert len(src.data.polygons) == polygons, "the mesh lost its polygons"
        for t in (0.0, 0.25, 0.37, 0.5, 0.9, 1.0, 1.5, -0.5):
            src["morph_t"] = t
            got, values = evaluated(src)
            check_blend(method, frames, t, values, got)
            if t * n == round(t * n) and 0 <= t <= 1:
                bound = ROUNDING * max(np.abs(f).max() for f in frames)
                assert np.abs(got - frames[round(t * n)]).max() <= bound, f"{method}: t={t}"
        src["morph_t"] = 0.37
        chord = np.abs(evaluated(src)[0] - m.frame(0.37)).max()
        print(f"  {method}: keys = frames; blend at t=0.37 is {chord:.3g} from frame(0.37)")
        src["morph_t"] = 0.0


def test_action(src, tgt, morph):
    """animate=True: morph_t runs 0 → 1 linearly over the frame range."""
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 21
    select(src, tgt, active=tgt)
    bpy.ops.object.morph_bake_inbetweens(method="uniform", count=5, animate=True)
    v0 = positions(src.data)
    m = morph.Morph(v0, positions(tgt.data), triangles(src.data), method="uniform")
    frames = [v0] + [m.frame(k / 5) for k in range(1, 6)]
    for f in (1, 3, 5, 11, 16, 21):
        scene.frame_set(f)
        t = (f - 1) / 20
        assert abs(src["morph_t"] - t) <= 1e-6, f"frame {f}: morph_t {src['morph_t']}, want {t}"
        got, values = evaluated(src)
        check_blend("uniform", frames, t, values, got)
    src.animation_data_clear()
    src["morph_t"] = 0.0
    scene.frame_set(1)


def test_space(src, tgt, morph):
    """space='WORLD': the target as placed (3 along y), in the source's space;
    active_role='SOURCE': the active mesh gets the keys."""
    select(src, tgt, active=src)
    bpy.ops.object.morph_bake_inbetweens(method="linear", count=2, space='WORLD',
                                         active_role='SOURCE')
    v1 = (positions(tgt.data).astype(np.float64) + [0.0, 3.0, 0.0]).astype(np.float32)
    m = morph.Morph(positions(src.data), v1, triangles(src.data), method="linear")
    keys = morph_keys(src, "linear")
    assert len(keys) == 2
    assert np.array_equal(positions(keys[0]), m.frame(0.5))
    assert np.array_equal(positions(keys[1]), v1)


def test_shape_key(morph):
    """One mesh and its active shape key; re-baking with fewer keys replaces them."""
    obj = add_object("keyed", bar_mesh("keyed"))
    bent = positions(bar_mesh("keyed_bent", bent=True))
    obj.shape_key_add(name="Basis", from_mix=False)
    target = obj.shape_key_add(name="Bent", from_mix=False)
    target.data.foreach_set("co", bent.ravel())
    obj.active_shape_key_index = 1
    select(obj, active=obj)
    bpy.ops.object.morph_bake_inbetweens(method="paper", count=3)
    v0 = positions(obj.data.shape_keys.reference_key)
    m = morph.Morph(v0, bent, triangles(obj.data), method="paper")
    keys = morph_keys(obj, "paper")
    assert len(keys) == 3
    for k, kb in enumerate(keys, 1):
        assert np.array_equal(positions(kb), m.frame(k / 3)), f"key {k} != frame({k}/3)"
    obj.active_shape_key_index = 1
    bpy.ops.object.morph_bake_inbetweens(method="paper", count=2)
    names = [kb.name for kb in obj.data.shape_keys.key_blocks]
    assert names == ["Basis", "Bent", "morph_paper_1", "morph_paper_2"], names
    assert np.array_equal(positions(morph_keys(obj, "paper")[0]), m.frame(0.5))


def expect_error(text, **options):
    try:
        bpy.ops.object.morph_bake_inbetweens(**options)
    except RuntimeError as e:
        assert text in str(e), f"expected {text!r}, got {e}"
        print(f"  {str(e).strip()}")
        return
    raise AssertionError(f"no error, expected {text!r}")


def test_errors(src, tgt):
    coarse = add_object("coarse", bar_mesh("coarse", cuts=3))
    select(src, coarse, active=coarse)
    n = len(src.data.vertices)
    expect_error(f"the meshes have different vertex counts ({n} and {len(coarse.data.vertices)})")
    mesh = src.data
    faces = [tuple(p.vertices) for p in mesh.polygons]
    faces[0], faces[1] = faces[1], faces[0]
    swapped = bpy.data.meshes.new("swapped")
    swapped.from_pydata([v.co for v in mesh.vertices], [], faces)
    other = add_object("swapped", swapped)
    select(src, other, active=other)
    expect_error(f"different topology: polygon 0 is {faces[1]} in one mesh and {faces[0]}")
    broken = bpy.data.meshes.new("nan")
    broken.from_pydata([v.co for v in mesh.vertices], [],
                       [tuple(p.vertices) for p in mesh.polygons])
    broken.vertices[5].co.y = float("nan")
    nan = add_object("nan", broken)
    select(src, nan, active=nan)
    expect_error("target mesh: vertex 5 has a non-finite coordinate")  # the engine's message
    empty = add_object("empty", None)
    select(src, empty, active=empty)
    expect_error("'empty' is not a mesh (type EMPTY)")
    select(src, tgt, coarse, active=tgt)
    expect_error("3 objects selected")
    select(coarse, active=coarse)
    expect_error("'coarse': select a second mesh (the target)")


def test_registration(addon):
    assert hasattr(bpy.types, "OBJECT_OT_morph_bake_inbetweens")
    assert addon._menu_entry in bpy.types.VIEW3D_MT_object._dyn_ui_initialize()
    assert addon._menu_entry in bpy.types.DATA_PT_shape_keys._dyn_ui_initialize()


def test_saved_file(path):
    """The saved file plays without the add-on and with Auto Run Python Scripts
    off: the drivers are simple expressions. Runs after the add-on is disabled."""
    bpy.context.preferences.filepaths.use_scripts_auto_execute = False
    bpy.ops.wm.open_mainfile(filepath=path)
    src = bpy.data.objects["bar"]
    keys = [kb for kb in src.data.shape_keys.key_blocks if kb.name != "Basis"]
    n = len(keys)
    for t in (0.0, 0.3, 0.5, 1.0):
        src["morph_t"] = t
        _, values = evaluated(src)
        for k, kb in enumerate(keys, 1):
            want = max(0.0, 1.0 - abs(t * n - k))
            assert abs(values[kb.name] - want) <= 1e-6, f"t={t}: {kb.name} is {values[kb.name]}"


def run(tests):
    """Runs (name, function) pairs, printing ok or FAILED and the traceback;
    returns the number failed."""
    failed = 0
    for name, test in tests:
        try:
            test()
            print(f"ok {name}")
        except Exception:
            failed += 1
            print(f"FAILED {name}")
            traceback.print_exc()
    return failed


def save_and_disable(src, tgt, folder):
    """Bakes uniform × 5, saves a copy of the file, disables the add-on."""
    select(src, tgt, active=tgt)
    bpy.ops.object.morph_bake_inbetweens(method="uniform", count=5)
    path = os.path.join(folder, "baked.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path, copy=True)
    addon_utils.disable(ADDON, default_set=True)
    assert not hasattr(bpy.types, "OBJECT_OT_morph_bake_inbetweens"), "not unregistered"
    return path


def main():
    sys.path.insert(0, HERE)
    addon = addon_utils.enable(ADDON, default_set=True, handle_error=None)
    assert addon is not None, "the add-on did not enable"
    bpy.context.preferences.addons[ADDON].preferences.module_dir = MODULE_DIR
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    src = add_object("bar", bar_mesh("bar"))
    tgt = add_object("bent", bar_mesh("bent", bent=True))
    tgt.location = (0.0, 3.0, 0.0)
    select(src, tgt, active=tgt)
    bpy.ops.object.morph_bake_inbetweens()  # the defaults: midpoint, 8 keys
    import morph
    assert os.path.dirname(morph.__file__) == MODULE_DIR, morph.__file__
    assert len(morph_keys(src, "midpoint")) == 8
    assert max(len(p.vertices) for p in src.data.polygons) == 32, "no n-gon to triangulate"
    tests = [("registration", lambda: test_registration(addon)),
             ("methods", lambda: test_methods(src, tgt, morph)),
             ("action", lambda: test_action(src, tgt, morph)),
             ("space", lambda: test_space(src, tgt, morph)),
             ("shape key", lambda: test_shape_key(morph)),
             ("errors", lambda: test_errors(src, tgt))]
    failed = run(tests)
    with tempfile.TemporaryDirectory(prefix="morph_blender_") as folder:
        path = save_and_disable(src, tgt, folder)
        tests.append(("saved file", lambda: test_saved_file(path)))
        failed += run(tests[-1:])
    print(f"blender: {len(tests) - failed} passed, {failed} failed")
    if failed:
        raise SystemExit(1)


main()
