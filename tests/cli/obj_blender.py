# Blender's own OBJ importer on a morph frame (tests/cli/obj_blender.sh):
# Blender -b --python obj_blender.py -- FRAME.obj VERTICES POLYGONS QUADS [MATERIAL R G B]
# The frame must import as one mesh with those counts and a UV layer; with
# MATERIAL (the textured flag), the frame's mtllib must have reached the .mtl:
# that material's base colour is R G B (its Kd); and the vertex colours and
# UVs are the flag's.
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, want = args[0], [int(a) for a in args[1:4]]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=path)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
assert len(meshes) == 1, f"{path}: {len(meshes)} mesh objects"
m = meshes[0].data
got = [len(m.vertices), len(m.polygons), sum(1 for p in m.polygons if p.loop_total == 4)]
print(f"{path}: {got[0]} vertices, {got[1]} polygons, {got[2]} quads, UV layers {[u.name for u in m.uv_layers]}, "
      f"materials {[s.name for s in m.materials]}")
assert got == want, f"{path}: vertices, polygons, quads {got}, want {want}"
assert len(m.uv_layers) == 1, f"{path}: {len(m.uv_layers)} UV layers"
if len(args) > 4:
    name, rgb = args[4], [float(a) for a in args[5:8]]
    bsdf = bpy.data.materials[name].node_tree.nodes["Principled BSDF"]
    colour = list(bsdf.inputs["Base Color"].default_value)[:3]
    assert all(abs(a - b) < 1e-6 for a, b in zip(colour, rgb)), f"{name}: base colour {colour}, want {rgb}"
    # The colours are the vertices' own ((column/4, row/3, 0.5) at t = 0).
    colours = m.attributes["Color"]
    assert colours.domain == "POINT", f"Color on {colours.domain}"
    for vertex in m.vertices:
        x, y, _ = vertex.co
        got = list(colours.data[vertex.index].color)[:3]
        assert all(abs(a - b) < 1e-6 for a, b in zip(got, (x / 4, y / 3, 0.5))), f"vertex {vertex.index}: {got}"
    # The UVs follow the vertices (vt k = (column/4, row/3) of vertex k at t = 0).
    for loop in m.loops:
        x, y, _ = m.vertices[loop.vertex_index].co
        u, v = m.uv_layers[0].data[loop.index].uv
        assert abs(u - x / 4) < 1e-6 and abs(v - y / 3) < 1e-6, f"loop {loop.index}: uv {u, v} at {x, y}"
