#!/usr/bin/env python3
"""A small glTF asset for the glTF in -> glTF out tests (gltf_asset.sh):
written here, with nothing but the standard library, so that the tests run
without shared data.

  gltf_asset_make.py OUT.gltf

The scene: node "Root" (translated, turned 30 degrees about y) with two
children: "Body" shows mesh "Rod" and "Plate" shows mesh "Plate". "Rod" is a
capped-free tube of 8 sides and 9 rings along z (length 4, radius 0.5) in two
primitives (rings 0-4 and 4-8, the middle ring in both), with POSITION,
NORMAL, TEXCOORD_0, COLOR_0 and indices, a textured material (an 8 x 8
red/blue checker PNG as a data URI, NEAREST sampler), and two morph targets:
"bend" (the rod bent by 90 degrees about y, POSITION and NORMAL deltas) and
"bulge" (radius x 1.2, POSITION only); mesh.weights [0, 0]. An animation
"wiggle" plays "bulge" on "Body" (LINEAR, 0 -> 1 in 1 s). "Plate" is a quad
with an untextured material.
"""
import base64
import json
import math
import struct
import sys
import zlib

SIDES, RINGS, LENGTH, RADIUS = 8, 9, 4.0, 0.5


def png_checker(n=8):
    rows = b""
    for y in range(n):
        rows += b"\x00" + b"".join(
            (b"\xff\x20\x20" if (x + y) % 2 == 0 else b"\x20\x20\xff") for x in range(n))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data +
                                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", n, n, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def bent(x, y, z):
    """The rod bent by 90 degrees about y: the axis becomes a quarter circle."""
    r = LENGTH / (math.pi / 2)  # the axis keeps its length
    a = z / LENGTH * (math.pi / 2)
    # local frame along the arc: tangent (sin a, 0, cos a), normal (cos a, 0, -sin a)
    cx, cz = r * (1 - math.cos(a)), r * math.sin(a)
    return (cx + x * math.cos(a), y, cz - x * math.sin(a))


def bent_normal(nx, ny, a):
    return (nx * math.cos(a), ny, -nx * math.sin(a))


class Bin:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, fmt, values, comps, ctype, kind, target=None, bounds=False, normalized=False):
        while len(self.data) % 4:
            self.data += b"\x00"
        offset = len(self.data)
        self.data += struct.pack("<%d%s" % (len(values), fmt), *values)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset}
        if target:
            view["target"] = target
        self.views.append(view)
        acc = {"bufferView": len(self.views) - 1, "componentType": ctype, "count": len(values) // comps, "type": kind}
        if normalized:
            acc["normalized"] = True
        if bounds:
            acc["min"] = [min(values[i::comps]) for i in range(comps)]
            acc["max"] = [max(values[i::comps]) for i in range(comps)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def vec3(self, values):
        flat = [float(c) for v in values for c in v]
        # min/max of float32 values, as the validator checks them
        flat = list(struct.unpack("<%df" % len(flat), struct.pack("<%df" % len(flat), *flat)))
        return self.add("f", flat, 3, 5126, "VEC3", 34962, bounds=True)


def rod_primitive(b, rings, material):
    pos, nor, uv, col, bend_d, bend_n, bulge_d = [], [], [], [], [], [], []
    for r in rings:
        z = LENGTH * r / (RINGS - 1)
        a = z / LENGTH * (math.pi / 2)
        for s in range(SIDES):
            t = 2 * math.pi * s / SIDES
            x, y = RADIUS * math.cos(t), RADIUS * math.sin(t)
            pos.append((x, y, z))
            nor.append((math.cos(t), math.sin(t), 0.0))
            uv.extend([s / SIDES, r / (RINGS - 1)])
            col.extend([1.0, 1.0 - 0.5 * r / (RINGS - 1), 1.0, 1.0])
            bx, by, bz = bent(x, y, z)
            bend_d.append((bx - x, by - y, bz - z))
            n = bent_normal(math.cos(t), math.sin(t), a)
            bend_n.append((n[0] - math.cos(t), n[1] - math.sin(t), n[2]))
            bulge_d.append((0.2 * x, 0.2 * y, 0.0))
    idx = []
    for r in range(len(rings) - 1):
        for s in range(SIDES):
            i, j = r * SIDES + s, r * SIDES + (s + 1) % SIDES
            idx += [i, j, j + SIDES, i, j + SIDES, i + SIDES]
    return {
        "attributes": {"POSITION": b.vec3(pos), "NORMAL": b.vec3(nor),
                       "TEXCOORD_0": b.add("f", uv, 2, 5126, "VEC2", 34962),
                       "COLOR_0": b.add("f", col, 4, 5126, "VEC4", 34962)},
        "indices": b.add("H", idx, 1, 5123, "SCALAR", 34963),
        "material": material,
        "targets": [{"POSITION": b.vec3(bend_d), "NORMAL": b.vec3(bend_n)}, {"POSITION": b.vec3(bulge_d)}],
    }


def main(out):
    b = Bin()
    rod = [rod_primitive(b, range(0, 5), 0), rod_primitive(b, range(4, RINGS), 0)]
    plate = {"attributes": {"POSITION": b.vec3([(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1)]),
                            "NORMAL": b.vec3([(0, 0, 1)] * 4)},
             "indices": b.add("H", [0, 1, 2, 0, 2, 3], 1, 5123, "SCALAR", 34963), "material": 1}
    times = b.add("f", [0.0, 1.0], 1, 5126, "SCALAR", bounds=True)
    weights = b.add("f", [0.0, 0.0, 0.0, 1.0], 1, 5126, "SCALAR")
    half = math.sin(math.radians(15))
    asset = {
        "asset": {"version": "2.0", "generator": "morph tests/cli/gltf_asset_make.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "Root", "translation": [1, 0, 0], "rotation": [0, half, 0, math.cos(math.radians(15))],
                   "children": [1, 2]},
                  {"name": "Body", "mesh": 0},
                  {"name": "Plate", "mesh": 1, "translation": [0, 0, -0.5]}],
        "meshes": [{"name": "Rod", "primitives": rod, "weights": [0, 0], "extras": {"targetNames": ["bend", "bulge"]}},
                   {"name": "Plate", "primitives": [plate]}],
        "materials": [{"name": "Checker", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                                   "metallicFactor": 0, "roughnessFactor": 1},
                       "doubleSided": True},
                      {"name": "Grey", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
                                                                "metallicFactor": 0}}],
        "textures": [{"sampler": 0, "source": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728}],
        "images": [{"name": "checker", "uri": "data:image/png;base64," + base64.b64encode(png_checker()).decode()}],
        "animations": [{"name": "wiggle", "samplers": [{"input": times, "output": weights, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 1, "path": "weights"}}]}],
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(b.data)).decode()}],
    }
    with open(out, "w") as f:
        json.dump(asset, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1])
