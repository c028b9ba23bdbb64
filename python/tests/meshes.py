"""Small generated meshes for the tests and the timing (numpy only)."""
import os

import numpy as np


def capsule(rings=12, sides=10, radius=0.3, length=4.0):
    """A closed tube along z: `rings` rings of `sides` vertices from z = 0 to
    `length`, closed by a fan to one vertex at each end. Returns (V, T):
    (rings·sides + 2, 3) float32 and (2·sides·rings, 3) uint32, wound
    counter-clockwise seen from outside."""
    k = np.arange(sides)
    a = 2.0 * np.pi * k / sides
    z = np.linspace(0.0, length, rings)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)
    v = np.empty((rings * sides + 2, 3), np.float64)
    v[: rings * sides, 0] = np.tile(ring[:, 0], rings)
    v[: rings * sides, 1] = np.tile(ring[:, 1], rings)
    v[: rings * sides, 2] = np.repeat(z, sides)
    v[-2] = (0.0, 0.0, -radius)
    v[-1] = (0.0, 0.0, length + radius)
    r = np.arange(rings - 1)[:, None] * sides
    i0 = (r + k).ravel()
    i1 = (r + (k + 1) % sides).ravel()
    i2, i3 = i0 + sides, i1 + sides
    side = np.concatenate([np.stack([i0, i1, i3], 1), np.stack([i0, i3, i2], 1)])
    bottom = np.stack([np.full(sides, rings * sides), (k + 1) % sides, k], 1)
    top_ring = (rings - 1) * sides
    top = np.stack([np.full(sides, rings * sides + 1), top_ring + k, top_ring + (k + 1) % sides], 1)
    return v.astype(np.float32), np.concatenate([side, bottom, top]).astype(np.uint32)


def bent(v, angle=np.pi / 2, length=4.0):
    """The capsule bent about the y axis: height z along an arc of `angle`
    radians and length `length` (the paper's trunk-raising case)."""
    v = v.astype(np.float64)
    radius = length / angle
    theta = np.clip(v[:, 2], 0.0, length) / length * angle
    out = v.copy()
    over = v[:, 2] - np.clip(v[:, 2], 0.0, length)  # the end caps continue straight
    out[:, 0] = radius - (radius - v[:, 0]) * np.cos(theta) + over * np.sin(theta)
    out[:, 2] = (radius - v[:, 0]) * np.sin(theta) + over * np.cos(theta)
    return out.astype(np.float32)


def bent_pair(rings=12, sides=10, angle=np.pi / 2):
    """(v_from, v_to, triangles): a capsule and the same capsule bent."""
    v, t = capsule(rings, sides)
    return v, bent(v, angle), t


def two_parts():
    """Two capsules side by side, one bent about y, one turned about x: a mesh
    of two connected parts whose best planes differ."""
    v, t = capsule(10, 8)
    a_from, a_to = v, bent(v)
    b_from = v + np.float32([3.0, 0.0, 0.0])
    c, s = np.cos(np.pi / 3), np.sin(np.pi / 3)
    turn = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    b_to = (v.astype(np.float64) @ turn.T + [3.0, 0.0, 0.0]).astype(np.float32)
    tris = np.concatenate([t, t + len(v)]).astype(np.uint32)
    return np.concatenate([a_from, b_from]), np.concatenate([a_to, b_to]), tris


def write_obj(path, v, t):
    """An OBJ whose coordinates read back as the same float32 values: each is
    written as the shortest decimal of its (exact) double."""
    with open(path, "w") as f:
        for x, y, z in v.astype(np.float64).tolist():
            f.write(f"v {x!r} {y!r} {z!r}\n")
        for a, b, c in (np.asarray(t, np.int64) + 1).tolist():
            f.write(f"f {a} {b} {c}\n")


def bits(a):
    """The array's float32 bits, for bit-for-bit comparisons (-0.0 != 0.0)."""
    return np.ascontiguousarray(a, np.float32).view(np.uint32)


def shared_data(*parts):
    """A path under ../shared/data (MORPH_SHARED_DATA), or None when absent."""
    root = os.environ.get("MORPH_SHARED_DATA", "")
    path = os.path.join(root, *parts)
    return path if root and os.path.exists(path) else None
