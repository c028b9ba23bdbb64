"""Repeated calls do not leak.

Two measures, each after a warm-up (allocator pools, numpy's caches):
- tracemalloc sees every Python object and every numpy data buffer: 200 calls
  whose results are dropped must leave under 64 KiB more traced memory. A
  leaked result of the 10,002-vertex mesh is 120 KiB, so one leaked frame in
  200 calls fails; so does a leaked object of 330 bytes or more per call.
- the resident set (/proc/self/statm) also sees what C++ allocates (the
  engine's vectors): 200 calls may add at most 4 MiB. A leak of the frame's
  size per call would add 23 MiB; 4 MiB leaves room for the allocator's
  arenas and page-granular noise.
"""
import gc
import os
import tracemalloc

import numpy as np
import pytest

import meshes
import morph

if os.environ.get("MORPH_PYTHON_SANITIZED"):
    pytest.skip("under AddressSanitizer freed memory is quarantined: memory use says nothing",
                allow_module_level=True)

CALLS = 200
TRACED_BOUND = 64 * 1024
RSS_BOUND = 4 * 1024 * 1024


def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def growth(call, warmup=20):
    """(traced bytes, resident bytes) that CALLS more calls leave behind."""
    for _ in range(warmup):
        call()
    gc.collect()
    tracemalloc.start()
    traced0, rss0 = tracemalloc.get_traced_memory()[0], rss()
    for _ in range(CALLS):
        call()
    gc.collect()
    traced1, rss1 = tracemalloc.get_traced_memory()[0], rss()
    tracemalloc.stop()
    return traced1 - traced0, rss1 - rss0


@pytest.fixture(scope="module")
def pair():
    return meshes.bent_pair(rings=100, sides=100)


@pytest.fixture(scope="module")
def m(pair):
    return morph.Morph(*pair)


def check(call):
    traced, resident = growth(call)
    assert traced < TRACED_BOUND, f"{traced} bytes traced after {CALLS} calls"
    assert resident < RSS_BOUND, f"{resident} bytes resident after {CALLS} calls"


def test_frame_does_not_leak(m):
    check(lambda: m.frame(0.37))


def test_frame_into_out_does_not_leak(m):
    buf = np.empty((m.vertex_count, 3), np.float32)
    check(lambda: m.frame(0.37, out=buf))


def test_frames_does_not_leak(m):
    check(lambda: m.frames([0.2, 0.6]))


def test_report_and_quality_do_not_leak(m):
    check(lambda: (m.report, m.quality(frames=3)))


def test_device_frames_do_not_leak(pair):
    # device="auto": the GPU's frames where there is a device, else the CPU's.
    gpu = morph.Morph(*pair, device="auto")
    check(lambda: (gpu.frame(0.37), gpu.frames([0.2])))


def test_rig_frame_does_not_leak(pair):
    v0, v1, t = pair
    rig = morph.Rig(v0, {"bend": v1}, t)
    check(lambda: rig.frame([0.4]))


def test_morph_creation_does_not_leak():
    v0, v1, t = meshes.bent_pair(rings=20, sides=20)
    traced, resident = growth(lambda: morph.Morph(v0, v1, t, planes=3), warmup=5)
    assert traced < TRACED_BOUND and resident < RSS_BOUND, (traced, resident)


def test_read_mesh_does_not_leak(tmp_path, pair):
    v0, _, t = pair
    meshes.write_obj(tmp_path / "m.obj", v0, t)
    check(lambda: morph.read_mesh(tmp_path / "m.obj"))
