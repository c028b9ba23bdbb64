"""Morph.quality() measures what `morph quality` measures, to the bit."""
import json
import math
import subprocess

import numpy as np
import pytest

import meshes
import morph
from test_frames import morph_exe

CURVES = ["t", "volume", "area", "edge_distortion"]
MAXIMA = ["max_volume_deviation", "max_area_deviation", "max_edge_distortion"]
PATH = ["max_path_mean", "max_path_vertex"]


def morph_quality(tmp_path, v0, v1, t, methods, frames, reference=None):
    meshes.write_obj(tmp_path / "from.obj", v0, t)
    meshes.write_obj(tmp_path / "to.obj", v1, t)
    args = [morph_exe(), "quality", str(tmp_path / "from.obj"), str(tmp_path / "to.obj"), "--method", methods,
            "-n", str(frames), "--json", str(tmp_path / "q.json"), "-q"]
    if reference is not None:
        meshes.write_obj(tmp_path / "ref.obj", reference, t)
        args += ["--reference", str(tmp_path / "ref.obj")]
    subprocess.run(args, check=True)
    with open(tmp_path / "q.json") as f:
        return {entry["method"]: entry for entry in json.load(f)["methods"]}


def test_quality_equals_morph_quality(tmp_path):
    v0, v1, t = meshes.bent_pair()
    cli = morph_quality(tmp_path, v0, v1, t, "linear,uniform,keyed,arap", 9)
    for method, expected in cli.items():
        q = morph.Morph(v0, v1, t, method=method).quality(frames=9)
        for key in MAXIMA + PATH + ["max_collapsed_triangles"]:
            assert q[key] == expected[key], (method, key)
        for key in CURVES + ["path_mean"]:
            assert q[key].dtype == np.float64 and q[key].tolist() == expected[key], (method, key)
        assert "reference_rms" not in q


def test_distance_to_the_arap_path():
    # ARAP's own frames are its path: distance 0. Keyed arcs pass through
    # ARAP's shapes at t = j/8 and stay near it between; straight lines cut
    # through the 150-degree fold, far from it.
    v0, v1, t = meshes.bent_pair(12, 10, np.radians(150.0))
    q = {name: morph.Morph(v0, v1, t, method=name).quality(frames=17) for name in ["arap", "keyed", "linear"]}
    assert q["arap"]["max_path_mean"] == 0.0 and q["arap"]["max_path_vertex"] == 0.0
    assert np.all(q["arap"]["path_mean"] == 0.0) and len(q["arap"]["path_mean"]) == 17
    assert 0.0 < q["keyed"]["max_path_mean"] < q["linear"]["max_path_mean"]
    assert q["keyed"]["max_path_vertex"] < q["linear"]["max_path_vertex"]
    for name in q:  # t = 0 and 1 are the inputs on every path
        assert q[name]["path_mean"][0] == 0.0 and q[name]["path_mean"][-1] == 0.0


def test_no_path_and_a_failed_path():
    v0, v1, t = meshes.bent_pair()
    q = morph.Morph(v0, v1, t, method="uniform").quality(frames=3, path=False)
    assert not {"max_path_mean", "max_path_vertex", "path_mean"} & set(q)
    # tests/bad_input/obj_arap_sliver.obj: ARAP's system is singular, the
    # other measures are still taken.
    v = np.array([[0, 0, 0], [1, 0, 0], [1.01, 1.05e-8, 0]], np.float32)
    sliver = morph.Morph(v, v, np.array([[0, 1, 2]], np.uint32), method="uniform")
    with pytest.warns(RuntimeWarning, match="^no distance to the ARAP path: arap: the system matrix is not positive"):
        q = sliver.quality(frames=3)
    assert "max_path_mean" not in q and q["max_edge_distortion"] == 0.0


def test_quality_with_reference_equals_morph_quality(tmp_path):
    v0, v1, t = meshes.bent_pair()
    reference = morph.Morph(v0, v1, t, method="arap").frame(0.5)
    expected = morph_quality(tmp_path, v0, v1, t, "uniform", 5, reference)["uniform"]
    q = morph.Morph(v0, v1, t, method="uniform").quality(frames=5, reference=reference)
    for key in ["reference_rms", "reference_max", "reference_t"] + MAXIMA:
        assert q[key] == expected[key], key


def test_quality_sees_linear_shrink():
    # A bend is nearly isometric: ARAP keeps its edges, the axes nearly, the
    # straight lines shorten them and lose volume.
    v0, v1, t = meshes.bent_pair()
    q = {name: morph.Morph(v0, v1, t, method=name).quality() for name in ["linear", "axis", "arap"]}
    assert len(q["linear"]["t"]) == 41 and q["linear"]["t"][0] == 0.0 and q["linear"]["t"][-1] == 1.0
    assert q["arap"]["max_edge_distortion"] < q["axis"]["max_edge_distortion"] < q["linear"]["max_edge_distortion"]
    assert q["arap"]["max_volume_deviation"] < q["linear"]["max_volume_deviation"]
    assert all(math.isfinite(q["linear"][k]) for k in MAXIMA)


@pytest.mark.parametrize("method", ["uniform", "axis"])
def test_self_reference_is_zero(method):
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t, method=method)
    q = m.quality(frames=3, reference=m.frame(0.5))
    assert q["reference_t"] == 0.5 and q["reference_rms"] == 0.0 and q["reference_max"] == 0.0
