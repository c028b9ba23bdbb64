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
# 3e38 is finite, but the arcs' arithmetic (paper's projection) overflows.
write("obj_overflow_frames.obj", obj([(x * 3e38, y * 3e38, z * 3e38) for x, y, z in TETRA_V], TETRA_F))
write("obj_overflow_frames_moved.obj", obj([(-x * 3e38, y * 3e38, -z * 1.5e38) for x, y, z in TETRA_V], TETRA_F))
expect("obj_overflow_frames.obj",
       "finite coordinates near 3e38 whose arcs overflow float with --method paper: named, no frame written",
       "{} obj_overflow_frames_moved.obj --method paper",
       "fail: vertex 1 is not finite: paper overflowed float with coordinates up to 3e+38")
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

# ---- OBJ structure kept in the frames (issue 14): vt, vn, statements ------
UV = "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
def obj_uv(corner, extra=""):  # the tetrahedron, each corner written by corner(i)
    s = "".join(f"v {x} {y} {z}\n" for x, y, z in TETRA_V) + UV + extra
    return s + "".join("f " + " ".join(corner(i) for i in f) + "\n" for f in TETRA_F)
write("obj_textured.obj", "mtllib missing.mtl\no tetra\n" + obj_uv(lambda i: f"{i}/{i}/1", "vn 0 0 1\ng all\n"
                                                                        "usemtl none\ns 1\n"))
expect("obj_textured.obj", "valid: vt, vn, mtllib (missing .mtl), o, g, usemtl, s and i/t/n corners",
       "{} good.obj", "ok: vertices=4 triangles=4 closed=true")
write("obj_quads_textured.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n" + UV +
      "g left\nf 1/1 2/2 3/4 4/3\ng right\ns off\nf 2/1 5/2 6/4 3/3\n")
expect("obj_quads_textured.obj", "valid: two textured quads in two groups", "{} {}",
       "ok: vertices=6 triangles=4")
write("obj_texcoord_out_of_range.obj", obj_uv(lambda i: f"{i}/{i + 4}"))
expect("obj_texcoord_out_of_range.obj", "a texture coordinate index past the last vt", "{} good.obj",
       "fail: texture coordinate index 5 is out of range (the file has 4 texture coordinates)")
write("obj_texcoord_zero.obj", obj_uv(lambda i: f"{i}/{i - 1}"))
expect("obj_texcoord_zero.obj", "a texture coordinate index 0", "{} good.obj",
       "fail: texture coordinate index 0 is invalid")
write("obj_texcoord_negative.obj", obj_uv(lambda i: f"{i}/-{i + 2}"))
expect("obj_texcoord_negative.obj", "a relative texture coordinate index before the first vt", "{} good.obj",
       "fail: texture coordinate index -5 is out of range (4 texture coordinates so far)")
write("obj_texcoord_nan.obj", obj_uv(lambda i: f"{i}/{i}").replace("vt 1 1", "vt 1 nan"))
expect("obj_texcoord_nan.obj", "a vt value NaN", "{} good.obj", "fail: texture coordinate 'nan' is not a finite number")
write("obj_texcoord_four_values.obj", obj_uv(lambda i: f"{i}/{i}").replace("vt 1 1", "vt 1 1 0 1"))
expect("obj_texcoord_four_values.obj", "a vt with four values", "{} good.obj",
       "fail: texture coordinate has more than 3 values")
write("obj_normal_out_of_range.obj", obj_uv(lambda i: f"{i}//{i}", "vn 0 0 1\n"))
expect("obj_normal_out_of_range.obj", "normal indices past the only vn", "{} good.obj",
       "fail: normal index 3 is out of range (the file has 1 normals)")
write("obj_normal_short.obj", obj_uv(lambda i: f"{i}//1", "vn 0 1\n"))
expect("obj_normal_short.obj", "a vn with two values", "{} good.obj", "fail: normal has 2 coordinates (needs 3)")
write("obj_corner_trailing_slash.obj", obj_uv(lambda i: f"{i}/{i}/"))
expect("obj_corner_trailing_slash.obj", "corners i/t/ with nothing after the second slash", "{} good.obj",
       "fail: malformed face corner '1/1/'")
write("obj_group_escape.obj", obj_uv(lambda i: f"{i}/{i}", "g \x1b[2J\x07 \x1b]0;title\x07\nusemtl \x1b[5m\n"))
expect("obj_group_escape.obj", "valid: group and material names of terminal escapes, kept in the frames, never printed",
       "{} good.obj", "ok: vertices=4 triangles=4")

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

# PLY texture coordinates, kept in the frames as vt (issue 14): checked like x, y, z.
def ply_uv_binary(vertices, uvs, faces):
    data = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nproperty float u\nproperty float v\nproperty uchar red\nelement face %d\n"
            "property list uchar int vertex_indices\nend_header\n" % (len(vertices), len(faces))).encode()
    for v, t in zip(vertices, uvs):
        data += struct.pack("<5fB", *v, *t, 200)
    for f in faces:
        data += struct.pack("<B%di" % len(f), len(f), *f)
    return data


TETRA_UV = [(0, 0), (1, 0), (0, 1), (1, 1)]
write("ply_uv_textured.ply", ply_uv_binary(TETRA_V, TETRA_UV, F0))
expect("ply_uv_textured.ply", "valid: binary PLY with u, v and a colour per vertex", "{} good.obj",
       "ok: vertices=4 triangles=4 closed=true")
write("ply_uv_inf.ply", ply_uv_binary(TETRA_V, TETRA_UV[:2] + [(0, float("inf"))] + TETRA_UV[3:], F0))
expect("ply_uv_inf.ply", "a texture coordinate v of +Inf (binary)", "{} good.obj",
       "fail: vertex 2 has a non-finite coordinate")
write("ply_quads_uv.ply", ply_uv_binary([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0, 0), (2, 1, 0)],
                                        [(0, 0), (0.5, 0), (0.5, 1), (0, 1), (1, 0), (1, 1)],
                                        [(0, 1, 2, 3), (1, 4, 5, 2)]))
expect("ply_quads_uv.ply", "valid: two quads with u, v", "{} {}", "ok: vertices=6 triangles=4")
def ply_float_colours(vertices, colours, faces):
    data = ("ply\nformat binary_big_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nproperty float red\nproperty float green\nproperty float blue\nelement face %d\n"
            "property list uchar int vertex_indices\nend_header\n" % (len(vertices), len(faces))).encode()
    for v, c in zip(vertices, colours):
        data += struct.pack(">6f", *v, *c)
    for f in faces:
        data += struct.pack(">B3i", 3, *f)
    return data


write("ply_colour_nan.ply", ply_float_colours(TETRA_V, [(1, 0, 0), (0, 1, 0), (0, float("nan"), 1), (1, 1, 1)], F0))
expect("ply_colour_nan.ply", "a float colour channel NaN (binary big endian)", "{} good.obj",
       "fail: vertex 2 has a non-finite coordinate")
write("obj_vertex_colours.obj", "".join(f"v {x} {y} {z} 1 0.5 0\n" for x, y, z in TETRA_V) +
      "".join("f " + " ".join(str(i) for i in f) + "\n" for f in TETRA_F))
expect("obj_vertex_colours.obj", "valid: every vertex with a colour (v x y z r g b), kept in the frames",
       "{} good.obj", "ok: vertices=4 triangles=4 closed=true")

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

# ---- Hostile input (issue 13) -----------------------------------------------
# glTF resources stay inside the asset's folder: each of these URIs names a
# readable file outside it (tinygltf read /etc/passwd into the frames).
def glb_of(text):
    chunk = text.encode() + b" " * (-len(text.encode()) % 4)
    return struct.pack("<4sII", b"glTF", 2, 20 + len(chunk)) + struct.pack("<I4s", len(chunk), b"JSON") + chunk


PASSWD_UP = "../" * 12 + "etc/passwd"
for name, uri, fault in [
        ("gltf_uri_absolute.gltf", "/etc/passwd", "is an absolute path"),
        ("gltf_uri_climbs.gltf", PASSWD_UP, "climbs out of the asset's folder"),
        ("gltf_uri_climbs_encoded.gltf", "%2e%2e/" * 12 + "etc/passwd", "climbs out of the asset's folder"),
        ("gltf_uri_scheme.gltf", "file:///etc/passwd", "has a URI scheme")]:
    write(name, gltf(uri=uri)[0])
    expect(name, f"a buffer URI '{uri}' outside the asset's folder", "{} --target 0", "fail: " + fault)
write("glb_uri_climbs.glb", glb_of(gltf(uri=PASSWD_UP)[0]))
expect("glb_uri_climbs.glb", "a GLB whose buffer URI climbs to /etc/passwd", "{} --target 0",
       "fail: climbs out of the asset's folder")


def add_image(doc):
    doc["images"] = [{"uri": "/etc/passwd"}]


write("gltf_image_uri_absolute.gltf", gltf(extra_mesh=add_image)[0])
expect("gltf_image_uri_absolute.gltf", "a valid asset whose image URI is /etc/passwd (images are never read)",
       "{} --target 0", "fail: image 0 ('/etc/passwd') is an absolute path")
link = os.path.join(HERE, "gltf_uri_symlink_out.bin")
if os.path.lexists(link):
    os.remove(link)
os.symlink("../CMakeLists.txt", link)
write("gltf_uri_symlink_out.gltf", gltf(uri="gltf_uri_symlink_out.bin")[0])
expect("gltf_uri_symlink_out.gltf", "the buffer's file is a symbolic link to tests/CMakeLists.txt, outside the folder",
       "{} --target 0", "fail: lies outside the asset's folder (through a symbolic link)")
# The buffer's file shorter than byteLength (the message must not tell its
# size, 60: tests/io checks that), and longer (only byteLength is read).
write("gltf_buffer_short.bin", blob[:60])
write("gltf_buffer_short.gltf", gltf(uri="gltf_buffer_short.bin")[0])
expect("gltf_buffer_short.gltf", "the buffer's file has 60 of its 108 bytes", "{} --target 0",
       f"fail: is shorter than its byteLength {len(blob)}")
write("gltf_buffer_longer.bin", blob + b"\1" * 1000)
write("gltf_buffer_longer.gltf", gltf(uri="gltf_buffer_longer.bin")[0])
expect("gltf_buffer_longer.gltf", "valid: the buffer's file is 1000 bytes longer than byteLength", "{} --target 0",
       "ok: vertices=4 triangles=4")


# 20,000 nested arrays in extras: 40 KB that overflowed tinygltf's recursion (SIGSEGV).
def deep_extras(doc):
    doc["extras"] = "DEEP"


deep = gltf(extra_mesh=deep_extras)[0].replace('"DEEP"', "[" * 20000 + "]" * 20000)
write("gltf_deep_nesting.gltf", deep)
expect("gltf_deep_nesting.gltf", "20,000 nested arrays in extras", "{} --target 0",
       "fail: JSON nested deeper than 64 levels")
write("glb_deep_nesting.glb", glb_of(deep))
expect("glb_deep_nesting.glb", "20,000 nested arrays in the GLB's JSON chunk", "{} --target 0",
       "fail: JSON nested deeper than 64 levels")
write("gltf_not_json_start.gltf", bytes((i * 29 + 3) % 256 for i in range(300)))
expect("gltf_not_json_start.gltf", "binary garbage with a .gltf name", "{} --target 0",
       "fail: JSON that does not start with '{'")


def terminal_names(doc):
    doc["meshes"][0]["extras"]["targetNames"] = ["\x1b]0;pwned\x07"]


write("gltf_target_names_escaped.gltf", gltf(extra_mesh=terminal_names)[0])
expect("gltf_target_names_escaped.gltf", "a target name that sets the terminal's title: shown escaped",
       "{} --target smile", "fail: (targets: \\x1b]0;pwned\\x07)")
write("gltf_overflow.gltf", gltf(positions=TETRA_V[:3] + [(0, 0, 3e38)], deltas=((0, 0, 0),) * 3 + ((0, 0, 3e38),))[0])
expect("gltf_overflow.gltf", "base 3e38 plus delta 3e38: finite numbers whose sum is not a float",
       "{} --target 0", "fail: target position (base + delta) overflows the float range")

# A UTF-8 byte order mark: the first vertex was lost to it, and with a fifth,
# unused vertex the shifted faces still made a valid mesh (exit 0).
write("obj_bom.obj", "\ufeff" + obj(TETRA_V + [(5, 5, 5)], TETRA_F))
expect("obj_bom.obj", "valid: a byte order mark, then the tetrahedron and an unused fifth vertex", "{} {}",
       "ok: vertices=5 isolated_vertices=1")
write("ply_bom.ply", "\ufeff" + ply_ascii(TETRA_V, F0))
expect("ply_bom.ply", "valid: a byte order mark, then an ascii PLY tetrahedron", "{} good.obj",
       "ok: vertices=4 triangles=4")
write("obj_escape_token.obj", obj(TETRA_V, TETRA_F[:3]) + "f 2 3 \x1b[2J\x07\n")
expect("obj_escape_token.obj", "a face corner that clears the terminal and rings: shown escaped", "{} good.obj",
       "fail: malformed face corner '\\x1b[2J\\x07'")
write("obj_long_token.obj", obj(TETRA_V, TETRA_F[:3]) + "f 2 3 " + "x" * 100000 + "\n")
expect("obj_long_token.obj", "a 100,000-character face corner: the message shows its start", "{} good.obj",
       "fail: malformed face corner '" + "x" * 40 + "…'")
write("ply_escape_element.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nelement \x1b[5m 2\nproperty int a\nend_header\n0 0 0\n")
expect("ply_escape_element.ply", "an element named by a terminal escape (blink), then no body for it", "{} good.obj",
       "fail: expected 2 '\\x1b[5m' elements")
write("obj_input_limit.obj", obj(TETRA_V, TETRA_F))
expect("obj_input_limit.obj", "a valid 64-byte OBJ read with --max-input-bytes 50", "{} good.obj --max-input-bytes 50",
       "fail: larger than the input limit of 50 bytes")
