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
    cli = morph_quality(tmp_path, v0, v1, t, "linear,uniform,arap", 9)
    for method, expected in cli.items():
        q = morph.Morph(v0, v1, t, method=method).quality(frames=9)
        for key in MAXIMA:
            assert q[key] == expected[key], (method, key)
        for key in CURVES:
            assert q[key].dtype == np.float64 and q[key].tolist() == expected[key], (method, key)
        assert "reference_rms" not in q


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
