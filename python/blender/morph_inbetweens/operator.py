"""The operator "Bake In-betweens" (object.morph_bake_inbetweens)."""
import importlib
import sys

import bpy
import numpy as np

from . import bake, playback

# morph.methods() in the module's order; the enum's list before the module is
# found (the operator checks the name against the module's own list).
FALLBACK_METHODS = ("linear", "paper", "uniform", "axis", "midpoint", "arap")
_method_items_cache = []  # Blender needs the items' strings kept alive


def module_folder(context):
    """The folder set in the add-on's preferences ('' when none)."""
    addon = context.preferences.addons.get(__package__)
    if addon is None or addon.preferences is None or not addon.preferences.module_dir:
        return ""
    return bpy.path.abspath(addon.preferences.module_dir)


def import_morph(context):
    """The morph module: from the preferences' folder (put first on sys.path),
    else wherever Python finds it (PYTHONPATH, site-packages). Raises
    bake.BakeError with what to do when it cannot be imported."""
    folder = module_folder(context).rstrip("/\\")
    if folder and folder not in sys.path:
        sys.path.insert(0, folder)
        importlib.invalidate_caches()
    try:
        return importlib.import_module("morph")
    except ImportError as e:
        raise bake.BakeError(
            f"cannot import morph ({e}): set the folder of morph.cpython-*.so (build/python) "
            f"in the add-on's preferences, or put it on PYTHONPATH") from None


def _method_items(self, context):
    try:
        names = import_morph(context).methods()
    except bake.BakeError:
        names = FALLBACK_METHODS
    _method_items_cache[:] = [(n, n, f"morph's method '{n}' (docs/methods.md)") for n in names]
    return _method_items_cache


def _planes(op):
    if op.planes == 'NORMAL':
        return tuple(op.plane_normal)
    return int(op.planes)


class MORPH_OT_bake_inbetweens(bpy.types.Operator):
    """Bake the morph from a source mesh to a target of the same topology as
    in-between shape keys on the source, driven by its property morph_t (0..1)"""

    bl_idname = "object.morph_bake_inbetweens"
    bl_label = "Bake In-betweens"
    bl_options = {'REGISTER', 'UNDO'}

    method: bpy.props.EnumProperty(
        name="Method", items=_method_items, default=FALLBACK_METHODS.index("midpoint"),
        description="The morph's method (morph.methods())")
    count: bpy.props.IntProperty(
        name="Keys", default=8, min=1, soft_max=64, max=1024,
        description="N: the keys baked, at t = k/N for k = 1..N (key N is the target)")
    planes: bpy.props.EnumProperty(
        name="Planes", default='12',
        items=[('3', "3", "The paper's 3 candidate planes"),
               ('9', "9", "The paper's 9 candidate planes"),
               ('12', "12", "The paper's 12 candidate planes"),
               ('NORMAL', "Normal", "One plane, of the normal below")],
        description="The candidate transformation planes (linear, paper, uniform)")
    plane_normal: bpy.props.FloatVectorProperty(
        name="Normal", size=3, default=(0.0, 0.0, 1.0), subtype='XYZ',
        description="The plane's normal when Planes is Normal")
    active_role: bpy.props.EnumProperty(
        name="Active Is", default='TARGET',
        items=[('TARGET', "Target", "The active mesh is the target; the keys go on the other"),
               ('SOURCE', "Source", "The active mesh is the source and gets the keys")],
        description="With two meshes selected: which one the active one is")
    space: bpy.props.EnumProperty(
        name="Space", default='LOCAL',
        items=[('LOCAL', "Local", "The target's vertex coordinates as they are"),
               ('WORLD', "World", "The target as placed in the scene, in the source's space")],
        description="With two meshes: how the target's positions are taken")
    animate: bpy.props.BoolProperty(
        name="Animate", default=False,
        description="Also keyframe morph_t from 0 to 1 over the scene's frame range")

    @classmethod
    def poll(cls, context):
        if context.mode != 'OBJECT':
            cls.poll_message_set("Only in Object Mode")
            return False
        if context.active_object is None:
            cls.poll_message_set("No active object")
            return False
        return True

    def execute(self, context):
        try:
            return self._bake(context)
        except bake.BakeError as e:
            self.report({'ERROR'}, str(e))
        except (ValueError, RuntimeError) as e:  # the engine's one-line message
            self.report({'ERROR'}, str(e))
        return {'CANCELLED'}

    def _bake(self, context):
        morph = import_morph(context)
        if self.method not in morph.methods():
            raise bake.BakeError(f"'{self.method}' is not a method of this morph module "
                                 f"({', '.join(morph.methods())})")
        pair = bake.read_pair(context, self.active_role, self.space)
        m = morph.Morph(pair.v_from, pair.v_to, pair.triangles, method=self.method,
                        planes=_planes(self))
        frames = m.frames(np.arange(1, self.count + 1, dtype=np.float64) / self.count)
        blocks = bake.write_keys(pair, self.method, frames, morph.methods())
        playback.ensure_property(pair.obj)
        playback.add_drivers(pair.obj, blocks)
        if self.animate:
            playback.animate(pair.obj, context.scene)
        self.report({'INFO'}, f"{len(blocks)} {self.method} keys on '{pair.obj.name}', "
                              f"played by its property {playback.PROPERTY} (0..1)")
        return {'FINISHED'}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(self, "method")
        layout.prop(self, "count")
        layout.prop(self, "planes")
        if self.planes == 'NORMAL':
            layout.prop(self, "plane_normal")
        layout.prop(self, "active_role")
        layout.prop(self, "space")
        layout.prop(self, "animate")
