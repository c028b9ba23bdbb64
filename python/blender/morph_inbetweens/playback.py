"""What plays the baked keys: the object's custom property morph_t (0..1),
one driver per key, and optionally an action that runs morph_t from 0 to 1
over the scene's frame range.

The scheme (docs/python.md, "Blender add-on"): the N keys are the frames at
t_k = k/N, k = 1..N (the Basis is t = 0, key N the target, t = 1). Key k's
value is the tent

    w_k(t) = max(0, 1 - |clamp(t, 0, 1)·N - k|)

so for t in [t_(k-1), t_k] only keys k-1 and k are non-zero, with weights
1 - s and s (s = t·N - (k-1)), and Blender's relative blending
Basis + Σ w_j (key_j - Basis) gives (1 - s)·key_(k-1) + s·key_k: the
piecewise-linear path through the baked frames, each frame exactly at its t_k.
The expressions use only max, min and abs: Blender's simple expressions,
evaluated without Python, so they run with Auto Run Python Scripts off.
"""
PROPERTY = "morph_t"
PATH = f'["{PROPERTY}"]'


def expression(k, n):
    """The driver expression of key k of n (the variable t is morph_t)."""
    return f"max(0.0, 1.0 - abs(min(max(t, 0.0), 1.0) * {n} - {k}))"


def ensure_property(obj):
    """Gives obj the float property morph_t in 0..1 (kept when it has one)."""
    if not isinstance(obj.get(PROPERTY), float):
        obj[PROPERTY] = 0.0
    obj.id_properties_ui(PROPERTY).update(
        min=0.0, max=1.0, soft_min=0.0, soft_max=1.0, step=1, precision=3,
        description="The morph's parameter: drives the baked in-between shape keys")


def add_drivers(obj, blocks):
    """Drives each key block's value by morph_t of obj, key k of N by the tent
    expression(k, N)."""
    n = len(blocks)
    for k, kb in enumerate(blocks, 1):
        kb.driver_remove("value")
        fcurve = kb.driver_add("value")
        driver = fcurve.driver
        driver.type = 'SCRIPTED'
        var = driver.variables.new()
        var.name = "t"
        var.type = 'SINGLE_PROP'
        var.targets[0].id_type = 'OBJECT'
        var.targets[0].id = obj
        var.targets[0].data_path = PATH
        driver.expression = expression(k, n)


def animate(obj, scene):
    """An action on obj taking morph_t linearly from 0 at the scene's first frame
    to 1 at its last (replacing an earlier animation of morph_t)."""
    if obj.animation_data and obj.animation_data.action:
        old = obj.animation_data.action.fcurves.find(PATH)
        if old is not None:
            obj.animation_data.action.fcurves.remove(old)
    for frame, value in ((scene.frame_start, 0.0), (scene.frame_end, 1.0)):
        obj[PROPERTY] = value
        obj.keyframe_insert(data_path=PATH, frame=frame)
    fcurve = obj.animation_data.action.fcurves.find(PATH)
    for point in fcurve.keyframe_points:
        point.interpolation = 'LINEAR'
    obj[PROPERTY] = 0.0
