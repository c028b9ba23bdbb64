#!/usr/bin/env python3
"""Writes the example's two meshes: arm_straight.obj, a closed tube along x
(12 sides, 17 rings, radius 0.25, length 2, one vertex closing each end) and
arm_bent.obj, the same vertices with the half beyond x = 0 turned by 120°
about z, blended over |x| < 0.25 like an elbow. Same vertices, same faces."""
import math

SIDES, RINGS, RADIUS, LENGTH, ANGLE = 12, 17, 0.25, 2.0, math.radians(120)


def tube():
    vertices = [(-LENGTH / 2 - RADIUS / 2, 0.0, 0.0)]
    for r in range(RINGS):
        x = -LENGTH / 2 + LENGTH * r / (RINGS - 1)
        for s in range(SIDES):
            a = 2 * math.pi * s / SIDES
            vertices.append((x, RADIUS * math.cos(a), RADIUS * math.sin(a)))
    vertices.append((LENGTH / 2 + RADIUS / 2, 0.0, 0.0))
    faces, last = [], len(vertices) - 1
    ring = lambda r, s: 1 + r * SIDES + s % SIDES
    for s in range(SIDES):  # counter-clockwise seen from outside
        faces.append((0, ring(0, s + 1), ring(0, s)))
        faces.append((last, ring(RINGS - 1, s), ring(RINGS - 1, s + 1)))
        for r in range(RINGS - 1):
            faces.append((ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)))
            faces.append((ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)))
    return vertices, faces


def bent(vertices):
    out = []
    for x, y, z in vertices:
        w = min(max((x + 0.25) / 0.5, 0.0), 1.0)
        a = ANGLE * w * w * (3 - 2 * w)  # smoothstep
        out.append((x * math.cos(a) - y * math.sin(a), x * math.sin(a) + y * math.cos(a), z))
    return out


def write(path, vertices, faces):
    with open(path, "w") as f:
        f.write("# written by make_arms.py\n")
        f.writelines("v %.5f %.5f %.5f\n" % v for v in vertices)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)


vertices, faces = tube()
write("arm_straight.obj", vertices, faces)
write("arm_bent.obj", bent(vertices), faces)
