"""morph.Morph's frames and report equal the C++ engine's, bit for bit: the
endpoints equal the inputs, and every frame of `morph run` (written with 9
significant digits, which round-trip float32) equals m.frame(t)."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import meshes
import morph

METHODS = ["linear", "paper", "uniform", "axis", "midpoint", "keyed", "arap"]


def morph_exe():
    exe = os.environ.get("MORPH_EXE", "")
    if not exe or not os.path.exists(exe):
        pytest.skip("MORPH_EXE (the morph command of this build) is not set: no comparison with `morph run`")
    return exe


def morph_run(tmp_path, v_from, v_to, tris, frames, *args):
    """`morph run` on the pair: its frames (via morph.read_mesh) and report.json."""
    meshes.write_obj(tmp_path / "from.obj", v_from, tris)
    meshes.write_obj(tmp_path / "to.obj", v_to, tris)
    out = tmp_path / "out"
    subprocess.run([morph_exe(), "run", str(tmp_path / "from.obj"), str(tmp_path / "to.obj"), "-o", str(out),
                    "-n", str(frames), "-q", *args], check=True)
    shapes = [morph.read_mesh(out / f"frame_{k:04d}.obj")[0] for k in range(frames)]
    with open(out / "report.json") as f:
        return shapes, json.load(f)


def run_ts(frames):
    """The t of `morph run`'s frames: float(k) / float(frames - 1) in float32."""
    return [np.float32(k) / np.float32(frames - 1) for k in range(frames)]


@pytest.mark.parametrize("method", METHODS)
def test_endpoints_are_the_inputs(method):
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t, method=method)
    assert m.method == method
    for at, expected in [(0.0, v0), (1.0, v1), (-2.0, v0), (3.0, v1)]:
        shape = m.frame(at)
        assert shape.dtype == np.float32 and shape.shape == v0.shape and shape.flags.c_contiguous
        assert np.array_equal(meshes.bits(shape), meshes.bits(expected)), (method, at)


@pytest.mark.parametrize("method", METHODS)
def test_frames_equal_morph_run(tmp_path, method):
    v0, v1, t = meshes.bent_pair()
    frames = 7
    shapes, report = morph_run(tmp_path, v0, v1, t, frames, "--method", method)
    m = morph.Morph(v0, v1, t, method=method)
    for k, at in enumerate(run_ts(frames)):
        assert np.array_equal(meshes.bits(m.frame(at)), meshes.bits(shapes[k])), (method, k)
    assert m.report["chosen_plane"] == report["chosen_plane"]


# The fields of report.json that only a run of frames has (its inputs, device
# and frame measures): everything else is m.report's too.
RUN_ONLY = {"inputs", "device", "frames", "volume_per_frame", "max_volume_deviation", "max_edge_distortion",
            "max_area_deviation"}


@pytest.mark.parametrize("method,args,kw", [
    ("uniform", [], {}), ("paper", ["--planes", "3", "--normals", "area"], {"planes": 3, "normals": "area"}),
    ("midpoint", [], {}), ("keyed", ["--segments", "3"], {"segments": 3}), ("arap", [], {}),
    ("uniform", ["--per-part-planes"], {"scope": "parts"}), ("uniform", ["--region-planes"], {"scope": "regions"})])
def test_report_equals_report_json(tmp_path, method, args, kw):
    """m.report has report.json's keys, in its order, and its values (both
    come from morph/plan_report.h; timings aside)."""
    v0, v1, t = meshes.two_parts() if "scope" in kw else meshes.bent_pair()
    _, report = morph_run(tmp_path, v0, v1, t, 3, "--method", method, *args)
    mine = morph.Morph(v0, v1, t, method=method, **kw).report
    assert list(mine) == [k for k in report if k not in RUN_ONLY]
    for key, value in mine.items():
        if key != "timing_ms":
            assert report[key] == value, key
    assert list(mine["timing_ms"]) == ["preprocess"] and "preprocess" in report["timing_ms"]
    assert ("midpoint" in mine) == (method in ("midpoint", "arap"))
    assert ("keyed" in mine) == (method == "keyed")
    assert ("per_part_planes" in mine) == (kw.get("scope") == "parts")
    assert ("regions" in mine) == (kw.get("scope") == "regions")


@pytest.mark.parametrize("scope,flag,key", [("parts", "--per-part-planes", "per_part_planes"),
                                            ("regions", "--region-planes", "regions")])
def test_scopes_equal_morph_run(tmp_path, scope, flag, key):
    v0, v1, t = meshes.two_parts()
    frames = 5
    shapes, report = morph_run(tmp_path, v0, v1, t, frames, flag, "--method", "uniform")
    m = morph.Morph(v0, v1, t, scope=scope, method="uniform")
    for k, at in enumerate(run_ts(frames)):
        assert np.array_equal(meshes.bits(m.frame(at)), meshes.bits(shapes[k])), (scope, k)
    assert m.report[key] == report[key]
    assert m.report["counts"] == report["counts"]


def test_planes_normals_and_one_plane_equal_morph_run(tmp_path):
    v0, v1, t = meshes.bent_pair()
    shapes, report = morph_run(tmp_path, v0, v1, t, 3, "--planes", "3", "--normals", "area", "--method", "uniform")
    m = morph.Morph(v0, v1, t, planes=3, normals="area", method="uniform")
    assert np.array_equal(meshes.bits(m.frame(np.float32(0.5))), meshes.bits(shapes[1]))
    assert m.report["planes"] == report["planes"] and m.report["normals"] == "area"
    shapes, report = morph_run(tmp_path, v0, v1, t, 3, "--plane", "0,1,0", "--method", "uniform")
    m = morph.Morph(v0, v1, t, planes=(0, 1, 0), method="uniform")
    assert np.array_equal(meshes.bits(m.frame(np.float32(0.5))), meshes.bits(shapes[1]))
    assert [p["normal"] for p in m.report["planes"]] == [[0.0, 1.0, 0.0]]


def test_frames_stack_frame():
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t)
    ts = np.linspace(0, 1, 9)
    stack = m.frames(ts)
    assert stack.shape == (9, len(v0), 3) and stack.dtype == np.float32
    for k, at in enumerate(ts):
        assert np.array_equal(meshes.bits(stack[k]), meshes.bits(m.frame(at)))
    assert m.frames([]).shape == (0, len(v0), 3)


def test_t_is_rounded_to_float32():
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t)
    assert np.array_equal(meshes.bits(m.frame(0.1)), meshes.bits(m.frame(np.float32(0.1))))


def test_out_is_written_and_returned():
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t)
    buf = np.zeros_like(v0)
    got = m.frame(0.25, out=buf)
    assert got is buf
    assert np.array_equal(meshes.bits(buf), meshes.bits(m.frame(0.25)))


def test_float64_and_strided_inputs_equal_float32():
    v0, v1, t = meshes.bent_pair()
    ref = morph.Morph(v0, v1, t).frame(0.4)
    wide = np.zeros((len(v0), 6), np.float32)
    wide[:, ::2] = v0
    strided = morph.Morph(wide[:, ::2], v1.astype(np.float64), t.astype(np.int64)).frame(0.4)
    assert np.array_equal(meshes.bits(ref), meshes.bits(strided))
    fortran = morph.Morph(np.asfortranarray(v0), v1, np.asfortranarray(t.astype(np.int32))).frame(0.4)
    assert np.array_equal(meshes.bits(ref), meshes.bits(fortran))


def test_threads_give_the_same_plan_and_frames_run_concurrently():
    v0, v1, t = meshes.bent_pair(rings=30, sides=16)
    one = morph.Morph(v0, v1, t, threads=1)
    many = morph.Morph(v0, v1, t, threads=3)
    assert np.array_equal(meshes.bits(one.frame(0.3)), meshes.bits(many.frame(0.3)))
    results = {}

    def work(k):
        results[k] = many.frames(np.linspace(0, 1, 20) + k * 0.0)

    workers = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    for k in range(4):
        assert np.array_equal(meshes.bits(results[k]), meshes.bits(results[0]))


def test_methods_and_repr():
    assert morph.methods() == METHODS
    v0, v1, t = meshes.bent_pair()
    m = morph.Morph(v0, v1, t, method="axis")
    assert m.vertex_count == len(v0)
    assert repr(m).startswith("<morph.Morph axis, ")
