"""Makes and checks the PLY inputs and frames of tests/cli/ply_frames.sh.

  ply_frames.py make DIR        writes DIR/{a,b}.obj (a tube and its twist,
                                with vn so OBJ frames get fresh normals) and
                                the same shapes as PLY in three encodings,
                                each with extra vertex properties (colour with
                                alpha, quality, u v), an extra element, and
                                comments: DIR/{a,b}_{ascii,le,be}.ply (be:
                                double coordinates), and DIR/{a,b}_int.ply
                                (integer coordinates).
  ply_frames.py check PLY_IN PLY_FRAME OBJ_FRAME
                                checks that PLY_FRAME is PLY_IN with one
                                comment line added after `format` and only x,
                                y, z, nx, ny, nz changed, and that those equal
                                OBJ_FRAME's v and vn (the same morph written
                                by the OBJ writer) as floats.
This reader is the test's own, independent of the engine's.
"""
import math
import struct
import sys

SIDES, RINGS = 8, 6


def tube(twist):
    verts = []
    for j in range(RINGS):
        for i in range(SIDES):
            a = 2 * math.pi * i / SIDES
            x, y, z = math.cos(a), math.sin(a), float(j)
            t = twist * math.pi * z / 5
            p = (x * math.cos(t) - y * math.sin(t), x * math.sin(t) + y * math.cos(t), z)
            verts.append(tuple(float("%.6f" % c) for c in p))  # what the OBJ twin holds
    quads = []
    for j in range(RINGS - 1):
        for i in range(SIDES):
            a, b = j * SIDES + i, j * SIDES + (i + 1) % SIDES
            quads.append((a, b, b + SIDES, a + SIDES))
    return verts, quads


def write_obj(path, verts, quads):
    with open(path, "w") as f:
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        f.write("vn 0 0 1\n")
        for q in quads:
            f.write("f " + " ".join("%d//1" % (k + 1) for k in q) + "\n")


PROPS = [("x", "f"), ("y", "f"), ("z", "f"), ("nx", "f"), ("ny", "f"), ("nz", "f"), ("red", "B"),
         ("green", "B"), ("blue", "B"), ("alpha", "B"), ("quality", "f"), ("u", "f"), ("v", "f")]
NAMES = {"f": "float", "d": "double", "B": "uchar", "i": "int"}


def vertex_values(k, v):
    return [v[0], v[1], v[2], 0.0, 0.0, 1.0, (k * 7) % 256, (k * 13) % 256, (k * 29) % 256, 200, k * 0.5,
            (k % SIDES) / SIDES, (k // SIDES) / RINGS]


def write_ply(path, verts, quads, encoding):
    props = list(PROPS)
    if encoding == "be":
        props[0:3] = [("x", "d"), ("y", "d"), ("z", "d")]
    if encoding == "int":
        props[0:3] = [("x", "i"), ("y", "i"), ("z", "i")]
    fmt = {"ascii": "ascii", "le": "binary_little_endian", "be": "binary_big_endian", "int": "ascii"}[encoding]
    head = ["ply", "format %s 1.0" % fmt, "comment made by ply_frames.py", "element vertex %d" % len(verts)]
    head += ["property %s %s" % (NAMES[t], n) for n, t in props]
    head += ["element face %d" % len(quads), "property list uchar int vertex_indices",
             "element edge 2", "property int vertex1", "property int vertex2", "comment the end", "end_header"]
    out = ("\n".join(head) + "\n").encode()
    order = ">" if encoding == "be" else "<"
    for k, v in enumerate(verts):
        values = vertex_values(k, v)
        if encoding == "int":
            values[0:3] = [round(c) for c in values[0:3]]
        if fmt == "ascii":
            out += (" ".join(("%d" % x) if t in "Bi" else ("%.6f" % x) for (n, t), x in zip(props, values)) + "\n").encode()
        else:
            out += b"".join(struct.pack(order + t, x) for (n, t), x in zip(props, values))
    for q in quads:
        out += ("4 %d %d %d %d\n" % q).encode() if fmt == "ascii" else struct.pack(order + "B4i", 4, *q)
    for e in ((0, 1), (1, 2)):
        out += ("%d %d\n" % e).encode() if fmt == "ascii" else struct.pack(order + "2i", *e)
    open(path, "wb").write(out)


def make(folder):
    for name, twist in (("a", 0.0), ("b", 0.5)):
        verts, quads = tube(twist)
        write_obj("%s/%s.obj" % (folder, name), verts, quads)
        for enc in ("ascii", "le", "be", "int"):
            write_ply("%s/%s_%s.ply" % (folder, name, enc), verts, quads, enc)


def parse_ply(data):
    """(header lines, format, vertex props, vertex rows, rest): rows are lists
    of (value, raw bytes or token)."""
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")[:-1]
    fmt = header[1].split()[1]
    props, count, in_vertex = [], 0, False
    for line in header:
        w = line.split()
        if w[0] == "element":
            in_vertex = w[1] == "vertex"
            if in_vertex:
                count = int(w[2])
        elif w[0] == "property" and in_vertex:
            props.append((w[2], w[1]))
    body, rows = data[end:], []
    if fmt == "ascii":
        lines = body.split(b"\n")
        for line in lines[:count]:
            rows.append([(float(tok), tok) for tok in line.split()])
        rest = b"\n".join(lines[count:])
    else:
        order = ">" if fmt == "binary_big_endian" else "<"
        codes = {"float": "f", "double": "d", "uchar": "B", "int": "i"}
        pos = 0
        for _ in range(count):
            row = []
            for name, t in props:
                size = struct.calcsize(codes[t])
                raw = body[pos:pos + size]
                row.append((struct.unpack(order + codes[t], raw)[0], raw))
                pos += size
            rows.append(row)
        rest = body[pos:]
    return header, fmt, props, rows, rest


def obj_vectors(path, keyword):
    return [tuple(float(x) for x in line.split()[1:4]) for line in open(path) if line.startswith(keyword + " ")]


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def check(ply_in, ply_frame, obj_frame):
    h0, fmt, props, rows0, rest0 = parse_ply(open(ply_in, "rb").read())
    h1, _, _, rows1, rest1 = parse_ply(open(ply_frame, "rb").read())
    problems = []
    if h1[:2] != h0[:2] or h1[3:] != h0[2:] or not h1[2].startswith("comment morph "):
        problems.append("header: %r is not the input's with one comment after format" % h1)
    if rest1 != rest0:
        problems.append("the elements after the vertices differ")
    positions, normals = obj_vectors(obj_frame, "v"), obj_vectors(obj_frame, "vn")
    names = [n for n, _ in props]
    replaced = {"x": (positions, 0), "y": (positions, 1), "z": (positions, 2),
                "nx": (normals, 0), "ny": (normals, 1), "nz": (normals, 2)}
    for k, (r0, r1) in enumerate(zip(rows0, rows1)):
        for name, (a, b) in zip(names, zip(r0, r1)):
            if name in replaced:
                values, c = replaced[name]
                if f32(b[0]) != f32(values[k][c]):
                    problems.append("vertex %d %s = %r, the OBJ frame has %r" % (k, name, b[0], values[k][c]))
            elif a[1] != b[1]:
                problems.append("vertex %d %s changed: %r -> %r" % (k, name, a[1], b[1]))
    if len(rows1) != len(rows0) or len(positions) != len(rows0) or len(normals) != len(rows0):
        problems.append("counts: %d input vertices, %d in the frame, %d v and %d vn in the OBJ frame"
                        % (len(rows0), len(rows1), len(positions), len(normals)))
    for p in problems[:5]:
        print(p)
    return not problems


if __name__ == "__main__":
    if sys.argv[1] == "make":
        make(sys.argv[2])
    else:
        sys.exit(0 if check(sys.argv[2], sys.argv[3], sys.argv[4]) else 1)
