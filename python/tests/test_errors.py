"""Bad arrays and names are ValueErrors with one clear line (the engine's own
message where the engine checks), preprocessing failures RuntimeErrors."""
import re

import numpy as np
import pytest

import meshes
import morph


V0, V1, T = meshes.bent_pair(rings=4, sides=5)
N = len(V0)


def changed(a, index, value, dtype=None):
    """A copy of `a` (as dtype) with a[index] = value."""
    b = a.astype(dtype or a.dtype)
    b[index] = value
    return b


def raises(exc, message, fn, *args, **kwargs):
    with pytest.raises(exc, match="^" + re.escape(message) + "$"):
        fn(*args, **kwargs)


# (id, keyword arguments of morph.Morph over the good pair, the message).
ARRAY_CASES = [
    ("v_from_2_columns", dict(v_from=V0[:, :2]),
     f"v_from: expected an array of shape (N, 3) of float32, got shape ({N}, 2)"),
    ("v_to_flat", dict(v_to=V1.ravel()), f"v_to: expected an array of shape (N, 3) of float32, got shape ({3 * N},)"),
    ("v_from_3d", dict(v_from=np.zeros((1, 2, 3), np.float32)),
     "v_from: expected an array of shape (N, 3) of float32, got shape (1, 2, 3)"),
    ("v_from_none", dict(v_from=None), "v_from: expected an array of shape (N, 3) of float32, got shape ()"),
    ("v_from_ragged", dict(v_from=[[0, 0, 0], [1, 2]]),
     "v_from: expected an array of shape (N, 3) of float32, got list"),
    ("v_from_int64", dict(v_from=V0.astype(np.int64)), "v_from: expected float32 (or float64) values, got int64"),
    ("v_to_float16", dict(v_to=V1.astype(np.float16)), "v_to: expected float32 (or float64) values, got float16"),
    ("v_from_big_endian", dict(v_from=V0.astype(">f4")), "v_from: expected float32 (or float64) values, got >f4"),
    ("triangles_2_columns", dict(triangles=T[:, :2]),
     f"triangles: expected an array of shape (N, 3) of integers, got shape ({len(T)}, 2)"),
    ("triangles_float", dict(triangles=T.astype(np.float64)),
     "triangles: expected integer indices (uint32, int32, int64, …), got float64"),
    ("triangles_bool", dict(triangles=T.astype(bool)),
     "triangles: expected integer indices (uint32, int32, int64, …), got bool"),
    ("v_from_nan", dict(v_from=changed(V0, (3, 1), np.nan)), "initial mesh: vertex 3 has a non-finite coordinate"),
    ("v_to_inf", dict(v_to=changed(V1, (5, 2), -np.inf)), "target mesh: vertex 5 has a non-finite coordinate"),
    ("v_from_float64_beyond_float32", dict(v_from=changed(V0, (0, 0), 1e39, np.float64)),
     "initial mesh: vertex 0 has a non-finite coordinate"),
    ("index_past_the_end", dict(triangles=changed(T, (2, 1), N, np.int64)),
     f"initial mesh: triangle 2 has vertex index {N} out of range ({N} vertices)"),
    ("index_negative", dict(triangles=changed(T, (1, 0), -1, np.int32)),
     "triangles: triangle 1 has vertex index -1 out of range (indices are 32-bit unsigned)"),
    ("index_beyond_32_bits", dict(triangles=changed(T, (4, 2), 2**40, np.uint64)),
     f"triangles: triangle 4 has vertex index {2**40} out of range (indices are 32-bit unsigned)"),
    # Without the top fan (the last 5 triangles) no triangle uses the last vertex.
    ("vertex_counts_differ", dict(v_to=V1[:-1], triangles=T[:-5]),
     f"the meshes have different vertex counts ({N} and {N - 1})"),
    ("no_vertices", dict(v_from=V0[:0], v_to=V1[:0]), "initial mesh: the mesh has no vertices"),
    ("no_triangles", dict(triangles=T[:0]), "initial mesh: the mesh has no triangles"),
    ("method_unknown", dict(method="cubic"), "'cubic' is not linear, paper, uniform, axis, midpoint, keyed or arap"),
    ("normals_unknown", dict(normals="phong"), "normals must be paper, gouraud, angle or area (got 'phong')"),
    ("scope_unknown", dict(scope="all"), "scope must be mesh, parts or regions (got 'all')"),
    ("scope_without_planes", dict(method="axis", scope="parts"),
     "scope 'parts' applies to method paper, uniform or linear (axis uses no planes)"),
    ("planes_count", dict(planes=5), "planes must be 3, 9 or 12 (got 5)"),
    ("planes_zero_normal", dict(planes=(0, 0, 0)), "planes: plane '0.0,0.0,0.0' has a zero or non-finite normal"),
    ("planes_two_components", dict(planes=(0, 1)), "planes: a normal has 3 components, got 2"),
    ("threads_negative", dict(threads=-1), "threads must be 0 (one per core) to 65536 (got -1)"),
]


@pytest.mark.parametrize("kwargs,message", [c[1:] for c in ARRAY_CASES], ids=[c[0] for c in ARRAY_CASES])
def test_bad_input_is_value_error(kwargs, message):
    args = dict(v_from=V0, v_to=V1, triangles=T)
    args.update(kwargs)
    raises(ValueError, message, morph.Morph, **args)


def test_preprocessing_failure_is_runtime_error():
    # tests/bad_input/obj_arap_sliver.obj: a sliver whose ARAP system is
    # singular in floating point.
    v = np.array([[0, 0, 0], [1, 0, 0], [1.01, 1.05e-8, 0]], np.float32)
    t = np.array([[0, 1, 2]], np.uint32)
    with pytest.raises(RuntimeError, match="^arap: the system matrix is not positive definite in floating point"):
        morph.Morph(v, v, t, method="arap")
    morph.Morph(v, v, t, method="uniform")  # the other methods need no solve


def frozen(shape):
    a = np.zeros(shape, np.float32)
    a.flags.writeable = False
    return a


# (id, a call on a Morph of the good pair, the message).
CALL_CASES = [
    ("t_nan", lambda m: m.frame(float("nan")), "t is NaN"),
    ("ts_nan", lambda m: m.frames([0.0, float("nan")]), "ts: a value is NaN"),
    ("ts_2d", lambda m: m.frames([[0.0, 1.0]]), "ts: expected a 1-D sequence of numbers, got shape (1, 2)"),
    ("ts_strings", lambda m: m.frames(["a"]), "ts: expected numbers, got <U1"),
    ("out_float64", lambda m: m.frame(0.5, out=np.zeros((N, 3))),
     f"out: expected a float32 numpy array of shape ({N}, 3)"),
    ("out_short", lambda m: m.frame(0.5, out=np.zeros((N - 1, 3), np.float32)),
     f"out: expected shape ({N}, 3), got ({N - 1}, 3)"),
    ("out_transposed", lambda m: m.frame(0.5, out=np.zeros((3, N), np.float32).T), "out: must be C-contiguous"),
    ("out_read_only", lambda m: m.frame(0.5, out=frozen((N, 3))), "out: is read-only"),
    ("quality_one_frame", lambda m: m.quality(frames=1), "frames must be at least 2 (got 1)"),
    ("quality_reference_short", lambda m: m.quality(reference=np.zeros((3, 3), np.float32)),
     f"reference: has 3 vertices, the morph {N}"),
    ("quality_reference_inf", lambda m: m.quality(reference=changed(V0, (2, 0), np.inf)),
     "reference: vertex 2 has a non-finite coordinate"),
]


@pytest.mark.parametrize("call,message", [c[1:] for c in CALL_CASES], ids=[c[0] for c in CALL_CASES])
def test_bad_call_is_value_error(call, message):
    raises(ValueError, message, call, morph.Morph(V0, V1, T))


def test_t_of_wrong_type_is_type_error():
    with pytest.raises(TypeError):
        morph.Morph(V0, V1, T).frame("half")


def test_read_mesh_errors(tmp_path):
    missing = str(tmp_path / "missing.obj")
    with pytest.raises(FileNotFoundError, match="^" + re.escape(missing + ": cannot open (")):
        morph.read_mesh(missing)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 x\n")
    with pytest.raises(ValueError, match="^" + re.escape(str(bad) + ":2: vertex coordinate 'x' is not a number")):
        morph.read_mesh(bad)
    raises(ValueError, str(tmp_path / "mesh.stl") + ": unknown mesh format '.stl' (expected .obj or .ply)",
           morph.read_mesh, str(tmp_path / "mesh.stl"))
