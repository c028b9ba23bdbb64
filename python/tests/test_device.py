"""device="gpu" and "auto": frames from the Vulkan compute kernels (the code
of `morph run --device gpu` and `morph rig --device gpu`,
morph/vk/gpu_frames.h) within the bounds of morph/vk/tolerance.h and
rig_tolerance.h of the CPU's, exact at t = 0 and 1 (a rig: no weight, or one
target whole), with no validation message; the device's failures. Without a Vulkan device the GPU tests skip,
unless MORPH_REQUIRE_GPU is set (CI sets it), when they fail."""
import os
import subprocess
import sys

import numpy as np
import pytest

import meshes
import morph

GPU_METHODS = ["keyed", "uniform", "paper", "linear", "axis", "midpoint"]
TS = [1e-6, 0.001, 0.1, 0.25, 0.37, 0.5, 0.63, 0.75, 0.9, 0.999, 1 - 2**-24]


def pair():
    """A capsule bent by 150 degrees: arcs of every size."""
    return meshes.bent_pair(12, 10, np.radians(150.0))


def gpu_morph(method, **kw):
    """A Morph on the GPU (validation on), or a skip naming why there is none."""
    v0, v1, t = pair()
    m = morph.Morph(v0, v1, t, method=method, device="auto", validation=True, **kw)
    if m.device != "gpu":
        if os.environ.get("MORPH_REQUIRE_GPU"):
            pytest.fail("MORPH_REQUIRE_GPU is set: " + m.device_info)
        pytest.skip("no Vulkan device: " + m.device_info)
    return m


@pytest.mark.parametrize("method", GPU_METHODS)
def test_gpu_frames_within_the_tolerance(method):
    m = gpu_morph(method)
    v0, v1, t = pair()
    cpu = morph.Morph(v0, v1, t, method=method)
    assert cpu.device == "cpu" and cpu.device_info == "cpu"
    for t_ in TS:
        got, want = m.frame(t_), cpu.frame(t_)
        err = np.linalg.norm(got.astype(np.float64) - want.astype(np.float64), axis=1)
        bound = m.gpu_tolerance(t_)
        assert bound.shape == (m.vertex_count,) and np.all(bound > 0)
        assert np.all(err <= bound), f"{method} t={t_}: worst error / bound {np.max(err / bound)}"
    assert m.validation_messages == 0


@pytest.mark.parametrize("method", ["keyed", "uniform"])
def test_gpu_endpoints_are_the_inputs(method):
    m = gpu_morph(method)
    v0, v1, _ = pair()
    for t_, want in [(0.0, v0), (1.0, v1), (-0.5, v0), (1.5, v1)]:
        assert np.array_equal(meshes.bits(m.frame(t_)), meshes.bits(want)), t_
        assert np.all(m.gpu_tolerance(t_) == 0.0)
    assert m.validation_messages == 0


def test_gpu_frames_and_out_equal_frame():
    m = gpu_morph("keyed", segments=3)
    ts = [0.0, 0.2, 0.5, 0.81, 1.0]
    all_ = m.frames(ts)
    out = np.empty((m.vertex_count, 3), np.float32)
    for k, t_ in enumerate(ts):
        assert np.array_equal(meshes.bits(all_[k]), meshes.bits(m.frame(t_)))
        assert m.frame(t_, out=out) is out
        assert np.array_equal(meshes.bits(out), meshes.bits(all_[k]))
    assert m.device_info.startswith("gpu: ") and m.validation_messages == 0


def test_bad_device_is_a_value_error():
    v0, v1, t = pair()
    with pytest.raises(ValueError, match=r"^device must be cpu, gpu or auto \(got 'cuda'\)$"):
        morph.Morph(v0, v1, t, device="cuda")
    with pytest.raises(ValueError, match=r"^method arap runs on the CPU only \(a sparse solve per frame\): "
                                         r"use device \"cpu\" or \"auto\"$"):
        morph.Morph(v0, v1, t, method="arap", device="gpu")
    with pytest.raises(ValueError, match=r"^method arap has no GPU evaluation$"):
        morph.Morph(v0, v1, t, method="arap").gpu_tolerance(0.5)


def test_auto_runs_arap_on_the_cpu():
    v0, v1, t = pair()
    m = morph.Morph(v0, v1, t, method="arap", device="auto")
    assert m.device == "cpu"
    assert m.device_info == "cpu (device auto: method arap runs on the CPU only)"


def gpu_rig(method, **kw):
    """A Rig on the GPU (validation on) of a bend and a widening, or a skip."""
    v, t = meshes.capsule(12, 10)
    targets = {"bend": meshes.bent(v, np.radians(150.0)), "wide": v * np.float32([1.5, 1.0, 1.0])}
    rig = morph.Rig(v, targets, t, method=method, device="auto", validation=True, **kw)
    if rig.device != "gpu":
        if os.environ.get("MORPH_REQUIRE_GPU"):
            pytest.fail("MORPH_REQUIRE_GPU is set: " + rig.device_info)
        pytest.skip("no Vulkan device: " + rig.device_info)
    return v, targets, t, rig


@pytest.mark.parametrize("method", ["keyed", "uniform", "paper", "linear", "axis"])
def test_gpu_rig_within_the_tolerance(method):
    v, targets, t, rig = gpu_rig(method)
    cpu = morph.Rig(v, targets, t, method=method)
    assert cpu.device == "cpu"
    for w in [[0.3, 0.0], [0.0, 0.7], [0.5, 0.5], [1.0, 0.25], [0.999, 1e-6], [2.0, -1.0], [float("nan"), 0.4]]:
        got, want = rig.frame(w), cpu.frame(w)
        err = np.linalg.norm(got.astype(np.float64) - want.astype(np.float64), axis=1)
        bound = rig.gpu_tolerance(w)
        assert bound.shape == (len(v),) and np.all(err <= bound), f"{method} {w}: {np.max(err - bound)}"
    # No weight, or one target whole: the bound is 0, the frame exact.
    for w, want in [([0.0, 0.0], v), ([0.0, 1.0], targets["wide"])]:
        assert np.all(rig.gpu_tolerance(w) == 0.0)
        assert np.array_equal(meshes.bits(rig.frame(w)), meshes.bits(want)), w
    assert rig.validation_messages == 0 and rig.device_info.startswith("gpu: ")


def test_bad_rig_device_is_a_value_error():
    v, t = meshes.capsule(6, 6)
    with pytest.raises(ValueError, match=r"^device must be cpu, gpu or auto \(got 'GPU'\)$"):
        morph.Rig(v, {"a": v * np.float32(2.0)}, t, method="uniform", device="GPU")


# The device's failures, each in a fresh interpreter: MORPH_DEVICE picks no
# device, MORPH_VK_FAULT loses it (morph/vk/context.h).
SCRIPT = """
import sys
sys.path.insert(0, {tests!r})
import meshes, morph
import numpy as np
v0, v1, t = meshes.bent_pair(6, 6)
try:
    m = morph.Morph(v0, v1, t, device=sys.argv[1])
    cpu = morph.Morph(v0, v1, t)
    first = m.device
    same = all(np.array_equal(m.frame(x), cpu.frame(x)) for x in (0.3, 0.6)) if first == "cpu" else None
    if first == "gpu":
        m.frame(0.3)
        m.frame(0.6)
        same = np.array_equal(m.frame(0.7), cpu.frame(0.7))
    print("ok", first, m.device, same, m.device_info)
except (RuntimeError, ValueError) as e:
    print(type(e).__name__, str(e))
"""


def run_script(device, **env):
    code = SCRIPT.format(tests=os.path.dirname(os.path.abspath(__file__)))
    r = subprocess.run([sys.executable, "-c", code, device], capture_output=True, text=True,
                       env={**os.environ, **env}, check=True)
    return r.stdout.strip()


def test_gpu_without_a_device_is_a_runtime_error():
    out = run_script("gpu", MORPH_DEVICE="no-such-device-xyz")
    assert out.startswith("RuntimeError device gpu: "), out
    assert "no-such-device-xyz" in out and "\n" not in out
    out = run_script("auto", MORPH_DEVICE="no-such-device-xyz")
    assert out.startswith("ok cpu cpu True cpu (device auto: "), out
    assert "no-such-device-xyz" in out


RIG_SCRIPT = """
import sys
sys.path.insert(0, {tests!r})
import meshes, morph
import numpy as np
v, t = meshes.capsule(6, 6)
targets = {{"bend": meshes.bent(v)}}
try:
    rig = morph.Rig(v, targets, t, method="uniform", device=sys.argv[1])
    cpu = morph.Rig(v, targets, t, method="uniform")
    first = rig.device
    rig.frame([0.3])
    rig.frame([0.6])
    print("ok", first, rig.device, np.array_equal(rig.frame([0.7]), cpu.frame([0.7])), rig.device_info)
except (RuntimeError, ValueError) as e:
    print(type(e).__name__, str(e))
"""


def test_rig_without_or_losing_its_device():
    code = RIG_SCRIPT.format(tests=os.path.dirname(os.path.abspath(__file__)))

    def run(device, **env):
        return subprocess.run([sys.executable, "-c", code, device], capture_output=True, text=True,
                              env={**os.environ, **env}, check=True).stdout.strip()

    out = run("gpu", MORPH_DEVICE="no-such-device-xyz")
    assert out.startswith("RuntimeError device gpu: no Vulkan device: ") and "no-such-device-xyz" in out, out
    out = run("auto", MORPH_DEVICE="no-such-device-xyz")
    assert out.startswith("ok cpu cpu True cpu (device auto: no Vulkan device: "), out
    gpu_rig("uniform")  # the rest needs a device
    out = run("gpu", MORPH_VK_FAULT="device-lost:1")
    assert out.startswith("RuntimeError device gpu: ") and "VK_ERROR_DEVICE_LOST" in out, out
    out = run("auto", MORPH_VK_FAULT="device-lost:1")
    assert out.startswith("ok gpu cpu True cpu (device auto: ") and "VK_ERROR_DEVICE_LOST" in out, out


def test_a_lost_device():
    gpu_morph("uniform")  # skips without a device
    # device-lost:1: the first frame on the GPU, the second one lost.
    out = run_script("gpu", MORPH_VK_FAULT="device-lost:1")
    assert out.startswith("RuntimeError device gpu: ") and "VK_ERROR_DEVICE_LOST" in out, out
    out = run_script("auto", MORPH_VK_FAULT="device-lost:1")
    assert out.startswith("ok gpu cpu True cpu (device auto: ") and "VK_ERROR_DEVICE_LOST" in out, out
