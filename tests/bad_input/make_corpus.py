#!/usr/bin/env python3
"""Writes the bad-input corpus of tests/bad_input/ (run from anywhere).

Each case is an input file and, beside it, NAME.expect: the `morph run`
arguments ({} is the case's own file; other names are files of this folder)
and the expected outcome, either

    fail: TEXT   exit status != 0, exactly one line on stderr that names the
                 case's file and contains TEXT, nothing on stdout, no output
or
    ok: KEY=VALUE ...   exit status 0 and report.json has these top-level values

tests/cli/bad_corpus.sh runs them. The files are kept as data (the way amber
keeps its expect_fail cases); this script only documents how they were made
and remakes them after a deliberate change.
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(1, 3, 2), (1, 2, 4), (1, 4, 3), (2, 3, 4)]  # 1-based, outward


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode) as f:
        f.write(data)


def expect(name, what, args, outcome):
    write(name + ".expect", f"# {what}\nrun: {args}\n{outcome}\n")


def obj(vertices, faces, extra=""):
    s = "".join(f"v {x} {y} {z}\n" for x, y, z in vertices)
    s += "".join("f " + " ".join(str(i) for i in f) + "\n" for f in faces)
    return s + extra


# The good pair every case is combined with: a tetrahedron and the same one
# with its apex raised.
write("good.obj", obj(TETRA_V, TETRA_F))
write("good_moved.obj", obj(TETRA_V[:3] + [(0, 0, 2)], TETRA_F))

# ---- OBJ ------------------------------------------------------------------
write("obj_truncated.obj", obj(TETRA_V, TETRA_F[:3]) + "f 2 3")
expect("obj_truncated.obj", "the file ends inside the last face line, after two of its corners",
       "{} good.obj", "fail: needs at least 3")
write("obj_truncated_number.obj", obj(TETRA_V[:3], []) + "v 0 0 1.5e")
expect("obj_truncated_number.obj", "the file ends inside a number", "{} good.obj", "fail: not a number")
write("obj_binary_garbage.obj", bytes((i * 97 + 13) % 256 for i in range(600)))
expect("obj_binary_garbage.obj", "600 bytes of binary garbage", "{} good.obj", "fail: not an OBJ text file")
write("obj_empty.obj", "")
expect("obj_empty.obj", "an empty file", "good.obj {}", "fail: no vertices")
write("obj_no_faces.obj", obj(TETRA_V, []))
expect("obj_no_faces.obj", "vertices but no faces", "{} {}", "fail: no faces")
write("obj_index_zero.obj", obj(TETRA_V, TETRA_F[:3] + [(0, 3, 4)]))
expect("obj_index_zero.obj", "a face index 0 (OBJ counts from 1)", "{} good.obj", "fail: index 0")
write("obj_index_out_of_range.obj", obj(TETRA_V, TETRA_F[:3] + [(2, 3, 9)]))
expect("obj_index_out_of_range.obj", "a face index past the last vertex", "{} good.obj", "fail: out of range")
write("obj_index_negative_out_of_range.obj", obj(TETRA_V, TETRA_F[:3] + [(-9, 3, 4)]))
expect("obj_index_negative_out_of_range.obj", "a relative index reaching before the first vertex",
       "{} good.obj", "fail: out of range")
write("obj_index_negative_relative.obj", obj(TETRA_V, TETRA_F[:3] + [(-3, -2, -1)]))
expect("obj_index_negative_relative.obj",
       "valid: relative indices (-1 is the last vertex so far), the same tetrahedron as good.obj",
       "{} good_moved.obj", "ok: vertices=4 triangles=4 closed=true")
write("obj_nan.obj", obj(TETRA_V[:3] + [("nan", 0, 1)], TETRA_F))
expect("obj_nan.obj", "a NaN coordinate", "good.obj {}", "fail: nan")
write("obj_inf.obj", obj(TETRA_V[:3] + [(0, "-inf", 1)], TETRA_F))
expect("obj_inf.obj", "an infinite coordinate", "{} good.obj", "fail: inf")
write("obj_huge_out_of_float.obj", obj(TETRA_V[:3] + [(0, 0, "1e39")], TETRA_F))
expect("obj_huge_out_of_float.obj", "a coordinate beyond the float range (positions are float)",
       "{} good.obj", "fail: out of float range")
write("obj_huge_finite.obj", obj([(x * 1e30, y * 1e30, z * 1e30) for x, y, z in TETRA_V], TETRA_F))
write("obj_huge_finite_moved.obj", obj([(x * 1e30, y * 1e30, z * 2e30) for x, y, z in TETRA_V], TETRA_F))
expect("obj_huge_finite.obj",
       "valid: coordinates near 1e30 (finite floats; volumes are computed in double, about 1e89)",
       "{} obj_huge_finite_moved.obj", "ok: vertices=4 closed=true")
write("obj_zero_area.obj", obj(TETRA_V + [(2, 0, 0)], TETRA_F + [(1, 1, 2), (1, 2, 5)]))
expect("obj_zero_area.obj", "valid: a triangle with a repeated index and one of zero area, kept and counted",
       "{} {}", "ok: degenerate_triangles=2 triangles=6")
write("obj_duplicate_triangles.obj", obj(TETRA_V, TETRA_F + [TETRA_F[0], (3, 1, 2)]))
expect("obj_duplicate_triangles.obj", "valid: a face given twice more (once as is, once flipped), counted",
       "{} {}", "ok: duplicate_triangles=2 triangles=6")
write("obj_non_manifold.obj", obj(TETRA_V + [(1, 1, 0)], TETRA_F + [(2, 3, 5)]))
expect("obj_non_manifold.obj", "valid: a fin on edge 2-3, so that edge has three triangles, counted",
       "{} {}", "ok: non_manifold_edges=1 triangles=5")
write("obj_isolated.obj", obj(TETRA_V + [(5, 5, 5)], TETRA_F))
write("obj_isolated_moved.obj", obj(TETRA_V[:3] + [(0, 0, 2), (6, 5, 5)], TETRA_F))
expect("obj_isolated.obj", "valid: a vertex no face uses (it moves linearly), counted",
       "{} obj_isolated_moved.obj", "ok: isolated_vertices=1 vertices=5")
write("obj_single_triangle.obj", obj(TETRA_V[:3], [(1, 2, 3)]))
write("obj_single_triangle_moved.obj", obj([(0, 0, 0), (1, 0, 0), (0, 0, 1)], [(1, 2, 3)]))
expect("obj_single_triangle.obj", "valid: one triangle turning 90 degrees about the x axis; open, one boundary",
       "{} obj_single_triangle_moved.obj", "ok: triangles=1 closed=false boundary_components=1")
write("obj_more_vertices.obj", obj(TETRA_V + [(5, 5, 5)], TETRA_F))
expect("obj_more_vertices.obj", "one vertex more than good.obj", "good.obj {}", "fail: different vertex counts")
write("obj_other_triangles.obj", obj(TETRA_V, TETRA_F[:3] + [(2, 4, 3)]))
expect("obj_other_triangles.obj", "the last face wound the other way", "good.obj {}", "fail: different triangles")
# A sliver: the angle at the first corner has a sine of 1.04e-8, just above
# the 1e-8 below which ARAP drops a triangle as degenerate. With vertex 1
# pinned its stiffness matrix is [[x² + y², −x], [−x, 1]] / 2y (x = 1.01,
# y = 1.05e-8, the third corner): entries near 5e7, where doubles are 7.5e-9
# apart, and a last pivot of about y/2 = 5e-9 in exact arithmetic — lost to
# rounding, exactly 0 here, so the LDLT factorisation fails, whatever the
# target (found by a search over such triangles; many others fail the same way).
SLIVER_V = [(0, 0, 0), (1, 0, 0), (1.01, "1.05e-8", 0)]
write("obj_arap_sliver.obj", obj(SLIVER_V, [(1, 2, 3)]))
expect("obj_arap_sliver.obj", "--method arap on a sliver whose ARAP system is singular in floating point",
       "{} {} --method arap", "fail: is not positive definite in floating point")
write("obj_midpoint_sliver.obj", obj(SLIVER_V, [(1, 2, 3)]))
expect("obj_midpoint_sliver.obj", "--method midpoint starts from ARAP: the same sliver fails the same way",
       "{} {} --method midpoint", "fail: is not positive definite in floating point")

# ---- PLY ------------------------------------------------------------------
def ply_header(fmt, nv, nf):
    return (f"ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n")


def ply_binary(vertices, faces, nv=None, nf=None):
    data = ply_header("binary_little_endian", nv or len(vertices), nf or len(faces)).encode()
    for v in vertices:
        data += struct.pack("<3f", *v)
    for f in faces:
        data += struct.pack("<B3i", 3, *f)
    return data


def ply_ascii(vertices, faces, nv=None, nf=None):
    s = ply_header("ascii", nv or len(vertices), nf or len(faces))
    s += "".join(f"{x} {y} {z}\n" for x, y, z in vertices)
    return s + "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)


F0 = [tuple(i - 1 for i in f) for f in TETRA_F]
write("ply_truncated_binary.ply", ply_binary(TETRA_V, F0)[:-30])
expect("ply_truncated_binary.ply", "binary PLY cut 30 bytes short, inside the faces", "{} good.obj", "fail: truncated")
write("ply_wrong_count.ply", ply_ascii(TETRA_V, F0, nv=5))
expect("ply_wrong_count.ply", "the header says 5 vertices, the file has 4 (and then runs out of faces)",
       "{} good.obj", "fail: more values on its line")
write("ply_negative_index.ply", ply_ascii(TETRA_V, F0[:3] + [(1, -2, 3)]))
expect("ply_negative_index.ply", "a negative face index", "{} good.obj", "fail: negative index")
write("ply_index_out_of_range.ply", ply_binary(TETRA_V, F0[:3] + [(1, 2, 7)]))
expect("ply_index_out_of_range.ply", "a face index past the last vertex", "{} good.obj", "fail: index 7")
write("ply_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n")
expect("ply_no_end_header.ply", "a header that never ends", "{} good.obj", "fail: truncated header")
write("ply_garbage.ply", b"ply\n" + bytes((i * 31 + 7) % 256 for i in range(300)))
expect("ply_garbage.ply", "the magic word, then binary garbage (shown escaped in the message)", "{} good.obj",
       "fail: unknown header line '\\x")
write("ply_nan.ply", ply_ascii(TETRA_V[:3] + [(0, "nan", 1)], F0))
expect("ply_nan.ply", "a NaN coordinate", "good.obj {}", "fail: ply_nan.ply")

# ---- glTF -----------------------------------------------------------------
def gltf(positions=TETRA_V, deltas=((0, 0, 0),) * 3 + ((0, 0, 1),), indices=None,
         position_type="VEC3", uri=None, sparse=None, index_count=None, extra_mesh=None):
    indices = indices if indices is not None else [i for f in F0 for i in f]
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    dlt = b"".join(struct.pack("<3f", *d) for d in deltas)
    idx = b"".join(struct.pack("<H", i) for i in indices)
    idx += b"\0" * (-len(idx) % 4)
    blob = pos + dlt + idx
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    dlo = [min(d[k] for d in deltas) for k in range(3)]
    dhi = [max(d[k] for d in deltas) for k in range(3)]
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": position_type,
         "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5126, "count": len(deltas), "type": "VEC3", "min": dlo, "max": dhi},
        {"bufferView": 2, "componentType": 5123, "count": index_count or len(indices), "type": "SCALAR"},
    ]
    if sparse is not None:
        accessors[1] = {"componentType": 5126, "count": len(positions), "type": "VEC3", "sparse": sparse}
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(blob),
                     "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(dlt)},
                        {"buffer": 0, "byteOffset": len(pos) + len(dlt), "byteLength": len(indices) * 2}],
        "accessors": accessors,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 2, "targets": [{"POSITION": 1}]}],
                    "extras": {"targetNames": ["raise"]}}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0,
    }
    if extra_mesh:
        extra_mesh(doc)
    return json.dumps(doc, indent=1) + "\n", blob


text, blob = gltf()
write("gltf_good.gltf", text)
expect("gltf_good.gltf", "valid: the tetrahedron with one morph target raising its apex (the reference glTF)",
       "{} --target raise", "ok: vertices=4 triangles=4 closed=true")
write("gltf_missing_buffer.gltf", gltf(uri="gltf_missing_buffer.bin")[0])
expect("gltf_missing_buffer.gltf", "the buffer's .bin file does not exist", "{} --target 0",
       "fail: gltf_missing_buffer.bin")
write("gltf_wrong_accessor_type.gltf", gltf(position_type="VEC2")[0])
expect("gltf_wrong_accessor_type.gltf", "POSITION is VEC2 (must be VEC3 float)", "{} --target 0", "fail: POSITION")
sparse_blob = struct.pack("<H", 9) + b"\0\0" + struct.pack("<3f", 0, 0, 1)
sparse = {"count": 1,
          "indices": {"bufferView": 3, "componentType": 5123},
          "values": {"bufferView": 4}}


def add_sparse_views(doc):
    # The sparse index (9 ≥ count 4) and value in a second, data-URI buffer.
    doc["buffers"].append({"byteLength": len(sparse_blob),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(sparse_blob).decode()})
    doc["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": 2})
    doc["bufferViews"].append({"buffer": 1, "byteOffset": 4, "byteLength": 12})


write("gltf_bad_sparse_indices.gltf", gltf(sparse=sparse, extra_mesh=add_sparse_views)[0])
expect("gltf_bad_sparse_indices.gltf", "a sparse morph target whose index 9 is past the 4 vertices",
       "{} --target 0", "fail: sparse")
write("gltf_indices_out_of_range.gltf", gltf(indices=[i for f in F0[:3] for i in f] + [1, 2, 8])[0])
expect("gltf_indices_out_of_range.gltf", "a triangle index past the last vertex", "{} --target 0", "fail: index 8")
write("gltf_index_count.gltf", gltf(index_count=10)[0])
expect("gltf_index_count.gltf", "10 indices: not a multiple of 3", "{} --target 0", "fail: not a multiple of 3")


def drop_targets(doc):
    del doc["meshes"][0]["primitives"][0]["targets"]
    del doc["meshes"][0]["extras"]


write("gltf_no_targets.gltf", gltf(extra_mesh=drop_targets)[0])
expect("gltf_no_targets.gltf", "a mesh without morph targets", "{} --target 0", "fail: no mesh has morph targets")
write("gltf_target_name.gltf", text)
expect("gltf_target_name.gltf", "a target name the file does not have", "{} --target smile",
       "fail: no morph target 'smile'")
write("gltf_not_json.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ \n")
expect("gltf_not_json.gltf", "JSON cut off", "{} --target 0", "fail: is not valid glTF")

# A GLB whose header claims more bytes than the file has.
json_chunk = text.encode() + b" " * (-len(text.encode()) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(json_chunk)) + struct.pack("<I4s", len(json_chunk), b"JSON") + json_chunk
write("glb_truncated.glb", glb[: len(glb) // 2])
expect("glb_truncated.glb", "a GLB cut in half", "{} --target 0", "fail: is not valid glTF")
write("glb_garbage.glb", bytes((i * 53 + 1) % 256 for i in range(256)))
expect("glb_garbage.glb", "binary garbage with a .glb name", "{} --target 0", "fail: is not valid glTF")
