"""The bake's data: the source and target positions read from Blender, the
triangles the morph runs on, and the frames written back as shape keys.

Nothing here imports `morph`: the operator builds the Morph from what
`read_pair` returns and hands its frames to `write_keys`.
"""
import re

import numpy as np


class BakeError(Exception):
    """A one-line message for the operator's ERROR report."""


class Pair:
    """What one bake morphs: the object that receives the keys, its (V, 3)
    float32 start and end positions, and the (T, 3) triangles."""

    def __init__(self, obj, v_from, v_to, triangles, keep=None):
        self.obj = obj
        self.v_from = v_from
        self.v_to = v_to
        self.triangles = triangles
        self.keep = keep  # a key block the bake must not remove (the target key)


def vertex_positions(mesh):
    """The mesh's vertex coordinates as (V, 3) float32 (Blender stores float32:
    no rounding)."""
    out = np.empty(len(mesh.vertices) * 3, np.float32)
    mesh.vertices.foreach_get("co", out)
    return out.reshape(-1, 3)


def key_positions(key_block):
    """A shape key's coordinates as (V, 3) float32."""
    out = np.empty(len(key_block.data) * 3, np.float32)
    key_block.data.foreach_get("co", out)
    return out.reshape(-1, 3)


def rest_positions(mesh):
    """The mesh's rest shape: its reference (Basis) key where it has shape keys,
    else its vertices (the two agree in Object Mode)."""
    if mesh.shape_keys is not None and mesh.shape_keys.reference_key is not None:
        return key_positions(mesh.shape_keys.reference_key)
    return vertex_positions(mesh)


def loop_triangles(mesh):
    """The mesh's loop triangles (Blender's triangulation of its polygons) as
    (T, 3) int32 vertex indices: what the morph runs on. The mesh keeps its
    polygons."""
    mesh.calc_loop_triangles()
    out = np.empty(len(mesh.loop_triangles) * 3, np.int32)
    mesh.loop_triangles.foreach_get("vertices", out)
    return out.reshape(-1, 3)


def _polygons(mesh):
    """Each polygon's corner count and all corners' vertex indices (int32)."""
    sizes = np.empty(len(mesh.polygons), np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    corners = np.empty(len(mesh.loops), np.int32)
    mesh.loops.foreach_get("vertex_index", corners)
    return sizes, corners


def check_topology(source, target):
    """Raises BakeError unless the two meshes have the same vertex count and the
    same polygons over the same vertex indices."""
    if len(source.vertices) != len(target.vertices):
        raise BakeError(f"different topology: the meshes have different vertex counts "
                        f"({len(source.vertices)} and {len(target.vertices)})")
    (sa, ca), (sb, cb) = _polygons(source), _polygons(target)
    if len(sa) != len(sb):
        raise BakeError(f"different topology: the meshes have different polygon counts "
                        f"({len(sa)} and {len(sb)})")
    starts = np.concatenate([[0], np.cumsum(sa)])
    sizes_differ = np.flatnonzero(sa != sb)
    if sizes_differ.size:
        i = sizes_differ[0]
        raise BakeError(f"different topology: polygon {i} has {sa[i]} corners in one mesh "
                        f"and {sb[i]} in the other")
    corners_differ = np.flatnonzero(ca != cb)
    if corners_differ.size:
        i = int(np.searchsorted(starts, corners_differ[0], side="right") - 1)
        a, b = ca[starts[i]:starts[i + 1]], cb[starts[i]:starts[i + 1]]
        raise BakeError(f"different topology: polygon {i} is {tuple(int(x) for x in a)} "
                        f"in one mesh and {tuple(int(x) for x in b)} in the other")


def _to_source_space(source, target, v):
    """Target positions v carried into the source's object space (float64
    matrices, rounded to float32 once)."""
    m = np.array(source.matrix_world.inverted_safe() @ target.matrix_world, np.float64)
    out = v.astype(np.float64) @ m[:3, :3].T + m[:3, 3]
    return out.astype(np.float32)


def _require_mesh(obj):
    if obj.type != 'MESH':
        raise BakeError(f"'{obj.name}' is not a mesh (type {obj.type}): select two meshes "
                        f"of the same topology, or one mesh and its shape key")


def _pair_of_objects(source, target, space):
    _require_mesh(source)
    _require_mesh(target)
    check_topology(source.data, target.data)
    v_to = rest_positions(target.data)
    if space == 'WORLD':
        v_to = _to_source_space(source, target, v_to)
    return Pair(source, rest_positions(source.data), v_to, loop_triangles(source.data))


def _pair_of_key(obj):
    _require_mesh(obj)
    key = obj.data.shape_keys
    target = obj.active_shape_key
    if key is None or target is None or target == key.reference_key:
        raise BakeError(f"'{obj.name}': select a second mesh (the target), or make the "
                        f"target shape key active (not the Basis)")
    return Pair(obj, key_positions(key.reference_key), key_positions(target),
                loop_triangles(obj.data), keep=target)


def read_pair(context, active_role='TARGET', space='LOCAL'):
    """The pair to morph from the selection: two meshes (the active one the
    target, or the source with active_role 'SOURCE'; the keys go on the source),
    or one mesh and its active shape key (from the Basis to that key). With
    space 'WORLD' the target's positions are carried into the source's object
    space, with 'LOCAL' they are taken as they are."""
    active = context.active_object
    if active is None:
        raise BakeError("no active object: select two meshes, or one mesh and its shape key")
    others = [o for o in context.selected_objects if o != active]
    if not others:
        return _pair_of_key(active)
    if len(others) > 1:
        raise BakeError(f"{len(others) + 1} objects selected: select two meshes, "
                        f"or one mesh and its shape key")
    if active_role == 'SOURCE':
        return _pair_of_objects(active, others[0], space)
    return _pair_of_objects(others[0], active, space)


def key_name(method, k):
    """The name of the k-th baked key (k = 1..N) of a method."""
    return f"morph_{method}_{k}"


def _remove_old_keys(obj, methods, keep):
    """Removes the keys (and their drivers) of earlier bakes, of any method:
    morph_t drives them all, so only one bake's keys may be there."""
    names = "|".join(re.escape(m) for m in methods)
    pattern = re.compile(f"morph_({names})_\\d+")
    for kb in list(obj.data.shape_keys.key_blocks):
        if kb != keep and pattern.fullmatch(kb.name):
            kb.driver_remove("value")
            obj.shape_key_remove(kb)


def write_keys(pair, method, frames, methods):
    """Writes frames[k - 1] (float32 (V, 3)) as the key morph_<method>_<k> of
    pair.obj, relative to its Basis (added when the mesh has no shape keys),
    after removing the keys of an earlier bake of any of `methods` (the
    module's method names). Returns the new key blocks in order."""
    obj = pair.obj
    if obj.data.shape_keys is None:
        obj.shape_key_add(name="Basis", from_mix=False)
    key = obj.data.shape_keys
    if not key.use_relative:
        raise BakeError(f"'{obj.name}': its shape keys are absolute (Relative is off); "
                        f"in-betweens need relative keys")
    _remove_old_keys(obj, methods, pair.keep)
    blocks = []
    for k, frame in enumerate(frames, 1):
        kb = obj.shape_key_add(name=key_name(method, k), from_mix=False)
        kb.relative_key = key.reference_key
        kb.data.foreach_set("co", np.ascontiguousarray(frame, np.float32).ravel())
        kb.slider_min, kb.slider_max, kb.value = 0.0, 1.0, 0.0
        blocks.append(kb)
    obj.data.update()
    return blocks
