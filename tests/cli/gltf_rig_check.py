#!/usr/bin/env python3
"""What a glTF viewer shows of `morph rig … --gltf OUT` (morph/gltf_rig.h),
against the rig's own frames; standard library only.

  gltf_rig_check.py OUT.glb FRAMES_DIR
  gltf_rig_check.py OUT.glb --times       (only the keyframes' times)

At every keyframe f of the animation "morph", the viewer's blend (base +
sum of weight x POSITION delta over every target, sparse accessors applied,
in double) is compared with FRAMES_DIR/frame_f.obj (the rig's frame f, `morph
rig -o`). The bound, derived here: each active rig target (some in-between
weight not 0) errs by at most its chord error, tolerance x the rig's bounding
diagonal (extras.morph.rig.tolerance; the box of the base and every rig
target's full shape, base + its last in-between); plus float: deltas and
weights are float32 (each <= 2^-24 of |delta| <= 2M), the engine's frame is
one float per coordinate and its rig sums one rounding per active target (M
the largest |coordinate|): per vertex sqrt(3)·2^-24·M·(2 + 9·active).
Prints a line per keyframe and the keyframes' times; exits 1 when a frame is
outside its bound.
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gltf_asset_check import accessor, load  # noqa: E402


def obj_positions(path):
    out = []
    for line in open(path):
        if line.startswith("v "):
            out.extend(float(x) for x in line.split()[1:4])
    return out


def main(glb, frames):
    doc, buffers = load(glb)
    mesh = doc["meshes"][0]
    prim = mesh["primitives"][0]
    layout = mesh["extras"]["morph"]["rig"]
    base = accessor(doc, buffers, prim["attributes"]["POSITION"])
    deltas = [accessor(doc, buffers, t["POSITION"]) for t in prim["targets"]]
    n = len(base) // 3
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    shapes = [base] + [[b + d for b, d in zip(base, deltas[t["first"] + t["count"] - 1])] for t in layout["targets"]]
    for s in shapes:
        for i in range(len(s)):
            lo[i % 3], hi[i % 3] = min(lo[i % 3], s[i]), max(hi[i % 3], s[i])
    tol = layout["tolerance"] * math.dist(lo, hi)
    sampler = doc["animations"][0]["samplers"][0]
    times = accessor(doc, buffers, sampler["input"])
    weights = accessor(doc, buffers, sampler["output"])
    total = len(deltas)
    failed = 0
    if frames == "--times":
        print("times " + " ".join("%.9g" % t for t in times))
        return 0
    for f, time in enumerate(times):
        w = weights[f * total:(f + 1) * total]
        blend = list(base)
        for t, wt in enumerate(w):
            if wt != 0.0:
                d = deltas[t]
                for i in range(3 * n):
                    blend[i] += wt * d[i]
        active = sum(1 for t in layout["targets"] if any(w[t["first"]:t["first"] + t["count"]]))
        frame = obj_positions(os.path.join(frames, "frame_%04d.obj" % f))
        m = max(max(abs(x) for x in frame), max(abs(x) for x in blend))
        bound = active * tol + math.sqrt(3) * 2 ** -24 * m * (2 + 9 * active)
        worst = max(math.dist(blend[3 * i:3 * i + 3], frame[3 * i:3 * i + 3]) for i in range(n))
        ok = len(frame) == 3 * n and worst <= bound
        failed += not ok
        print("%s keyframe %d (%.6g s): %d active targets, max distance %.4g <= %.4g" %
              ("ok  " if ok else "FAIL", f, time, active, worst, bound))
    print("times " + " ".join("%.9g" % t for t in times))
    return failed


if __name__ == "__main__":
    sys.exit(1 if main(sys.argv[1], sys.argv[2]) else 0)
