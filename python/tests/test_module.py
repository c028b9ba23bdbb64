"""The module as a whole: read_mesh, docstrings, and the .pyi stub beside it."""
import ast
import os
import pathlib

import numpy as np
import pytest

import meshes
import morph

PUBLIC = {"methods", "read_mesh", "Morph", "Rig", "__version__"}


def public_names(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_read_mesh_round_trips_float32(tmp_path):
    v, t = meshes.capsule(5, 6)
    meshes.write_obj(tmp_path / "c.obj", v, t)
    for path in [str(tmp_path / "c.obj"), tmp_path / "c.obj", os.fsencode(tmp_path / "c.obj")]:
        got_v, got_t = morph.read_mesh(path)
        assert got_v.dtype == np.float32 and got_t.dtype == np.uint32
        assert np.array_equal(meshes.bits(got_v), meshes.bits(v)) and np.array_equal(got_t, t)
        assert got_v.flags.c_contiguous and got_v.flags.writeable and got_t.flags.c_contiguous


def test_read_mesh_splits_polygons_into_fans(tmp_path):
    path = tmp_path / "quad.ply"
    path.write_text("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    v, t = morph.read_mesh(path)
    assert v.shape == (4, 3) and t.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_read_mesh_output_is_owned():
    v, t = meshes.capsule(3, 4)
    # The arrays outlive everything else: they own their memory.
    path = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"morph-python-owned-{os.getpid()}.obj"
    meshes.write_obj(path, v, t)
    try:
        got = morph.read_mesh(path)[0]
    finally:
        path.unlink()
    assert np.array_equal(meshes.bits(got.copy()), meshes.bits(v))


def test_everything_public_has_a_docstring():
    assert PUBLIC <= set(dir(morph)) and morph.__doc__.strip()
    assert public_names(morph) == PUBLIC - {"__version__"}
    for name in ["methods", "read_mesh", "Morph", "Rig"]:
        assert getattr(morph, name).__doc__.strip(), name
    for cls in [morph.Morph, morph.Rig]:
        for name in public_names(cls):
            assert (getattr(cls, name).__doc__ or "").strip(), f"{cls.__name__}.{name}"


def stub_tree():
    path = pathlib.Path(morph.__file__).with_name("morph.pyi")
    if not path.exists():
        pytest.fail(f"no stub beside the module: {path}")
    return ast.parse(path.read_text())


def test_stub_names_match_the_module():
    tree = stub_tree()
    top = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    top |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    assert top == PUBLIC
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
            assert members == public_names(getattr(morph, node.name)), node.name


def test_stub_signatures_match_the_docstrings():
    # pybind11 writes each signature into the docstring's first line.
    tree = stub_tree()
    for node in ast.walk(tree):
        if not isinstance(node, ast.FunctionDef) or node.name.startswith("__") and node.name != "__init__":
            continue
        if any(isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list):
            continue
        owner = next((c for c in tree.body if isinstance(c, ast.ClassDef) and node in c.body), None)
        target = getattr(getattr(morph, owner.name), node.name) if owner else getattr(morph, node.name)
        names = [a.arg for a in node.args.args if a.arg != "self"]
        first = target.__doc__.splitlines()[0] if node.name != "__init__" else target.__doc__
        for name in names:
            assert f"{name}:" in first, (node.name, name, first)


def test_version():
    assert morph.__version__.count(".") == 2
