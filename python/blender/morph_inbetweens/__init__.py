"""Morph In-betweens: bakes the morph of the `morph` Python module from one
mesh to another of the same topology (or to one of its shape keys) as
in-between shape keys, played by the object's property morph_t
(docs/python.md, "Blender add-on")."""
import bpy

from . import operator

bl_info = {
    "name": "Morph In-betweens",
    "description": "Bake a morph between two meshes of the same topology as in-between shape keys",
    "author": "morph",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Object > Bake In-betweens; Properties > Data > Shape Keys",
    "category": "Animation",
}


class MorphInbetweensPreferences(bpy.types.AddonPreferences):
    """Where the `morph` module is: the folder holding morph.cpython-*.so."""

    bl_idname = __package__

    module_dir: bpy.props.StringProperty(
        name="morph module folder", subtype='DIR_PATH', default="",
        description="The folder of morph.cpython-*.so (the build's python/ folder); "
                    "empty: PYTHONPATH or site-packages")

    def draw(self, context):
        self.layout.prop(self, "module_dir")


def _menu_entry(self, context):
    self.layout.separator()
    self.layout.operator(operator.MORPH_OT_bake_inbetweens.bl_idname, icon='SHAPEKEY_DATA')


_classes = (MorphInbetweensPreferences, operator.MORPH_OT_bake_inbetweens)


def register():
    """Registers the preferences and the operator, and adds the operator to the
    Object menu and the Shape Keys panel."""
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.VIEW3D_MT_object.append(_menu_entry)
    bpy.types.DATA_PT_shape_keys.append(_menu_entry)


def unregister():
    """Undoes register()."""
    bpy.types.DATA_PT_shape_keys.remove(_menu_entry)
    bpy.types.VIEW3D_MT_object.remove(_menu_entry)
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
