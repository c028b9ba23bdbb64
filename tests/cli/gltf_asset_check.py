#!/usr/bin/env python3
"""Checks that OUT (written by `morph run IN --target T --gltf OUT`) is IN
with the morph added, as morph/gltf_asset.h promises; standard library only.

  gltf_asset_check.py IN OUT

Prints one line per check and exits 1 when any fails. Compared, after
making glTF's defaults explicit (alphaMode, the PBR factors, sampler
wrapping, primitive mode) and numbers floats: scenes, nodes (node.weights grown by K zeros),
skins, materials, textures, samplers, cameras, every mesh but the morphed one;
the images' bytes; every accessor of IN (but the grown animation outputs)
decoded value for value at the same index — positions, normals, texcoords,
joints, weights, indices, inverse bind matrices, the old targets. The morphed
mesh (the first with targets): every primitive keeps its attributes, indices,
material and old targets, and gains K targets with POSITION, and NORMAL where
it has NORMAL; extras.targetNames old + "morph t=k/K". Old weights animations
of its nodes: the same keyframes, K zeros after each group of old weights.
The last animation, "morph": a channel per node showing the mesh, LINEAR,
keyframe j at duration·j/K with weight 1 on baked target j alone.
"""
import base64
import json
import struct
import sys

failures = 0


def check(what, ok, detail=""):
    global failures
    failures += not ok
    print(("ok   " if ok else "FAIL ") + what + (": " + detail if detail else ""))


def load(path):
    data = open(path, "rb").read()
    if data[:4] == b"glTF":
        n = struct.unpack("<I", data[12:16])[0]
        doc = json.loads(data[20:20 + n])
        rest = data[20 + n:]
        bins = [rest[8:8 + struct.unpack("<I", rest[:4])[0]]] if rest else []
    else:
        doc, bins = json.loads(data), []
    buffers = []
    for i, b in enumerate(doc.get("buffers", [])):
        uri = b.get("uri")
        if uri is None:
            buffers.append(bins[0])
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append(open(uri, "rb").read())
    return doc, buffers


SIZES = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def view_bytes(doc, buffers, v):
    view = doc["bufferViews"][v]
    off = view.get("byteOffset", 0)
    return buffers[view["buffer"]][off:off + view["byteLength"]], view.get("byteStride")


def accessor(doc, buffers, i):
    """The values of accessor i (dense or sparse), as a flat list."""
    a = doc["accessors"][i]
    fmt, size = SIZES[a["componentType"]]
    comps = COMPONENTS[a["type"]]
    values = [0] * (a["count"] * comps)
    if "bufferView" in a:
        data, stride = view_bytes(doc, buffers, a["bufferView"])
        stride = stride or size * comps
        base = a.get("byteOffset", 0)
        for e in range(a["count"]):
            values[e * comps:(e + 1) * comps] = struct.unpack_from("<%d%s" % (comps, fmt), data, base + e * stride)
    if "sparse" in a:
        s = a["sparse"]
        ifmt, _ = SIZES[s["indices"]["componentType"]]
        idata, _ = view_bytes(doc, buffers, s["indices"]["bufferView"])
        vdata, _ = view_bytes(doc, buffers, s["values"]["bufferView"])
        idx = struct.unpack_from("<%d%s" % (s["count"], ifmt), idata, s["indices"].get("byteOffset", 0))
        vals = struct.unpack_from("<%d%s" % (s["count"] * comps, fmt), vdata, s["values"].get("byteOffset", 0))
        for k, e in enumerate(idx):
            values[e * comps:(e + 1) * comps] = vals[k * comps:(k + 1) * comps]
    return values


def norm(x):
    """JSON with numbers as floats."""
    if isinstance(x, dict):
        return {k: norm(v) for k, v in x.items()}
    if isinstance(x, list):
        return [norm(v) for v in x]
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return float(x)
    return x


# glTF's defaults, which a writer may omit or write (tinygltf omits some and
# writes others): made explicit before comparing.
DEFAULTS = {"materials": {"alphaMode": "OPAQUE"}, "samplers": {"wrapS": 10497, "wrapT": 10497}}
PBR = {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 1, "roughnessFactor": 1}


def normalised(doc, key):
    out = []
    for x in doc.get(key, []):
        x = dict(DEFAULTS.get(key, {}), **x)
        if key == "materials" and "pbrMetallicRoughness" in x:
            x["pbrMetallicRoughness"] = dict(PBR, **x["pbrMetallicRoughness"])
        if key == "meshes":
            x["primitives"] = [dict({"mode": 4}, **p) for p in x["primitives"]]
        out.append(norm(x))
    return out


def image_bytes(doc, buffers, img):
    if "bufferView" in img:
        return view_bytes(doc, buffers, img["bufferView"])[0]
    if img.get("uri", "").startswith("data:"):
        return base64.b64decode(img["uri"].split(",", 1)[1])
    return img.get("uri")  # external: the URI itself must be kept


def main(inp, out):
    a, abuf = load(inp)
    b, bbuf = load(out)
    m = next(i for i, mesh in enumerate(a["meshes"]) if any(p.get("targets") for p in mesh["primitives"]))
    old = len(a["meshes"][m]["primitives"][0]["targets"])
    info = b["meshes"][m].get("extras", {}).get("morph", {})
    k = info.get("targets", 0)
    check("mesh %d is the morphed one: %d old targets, %d baked (extras.morph)" % (m, old, k),
          k >= 1 and info.get("first_target") == old)
    total = old + k

    for key in ("scenes", "skins", "materials", "textures", "samplers", "cameras"):
        check("%s kept (%d)" % (key, len(a.get(key, []))), normalised(a, key) == normalised(b, key))
    nodes_a = normalised(a, "nodes")
    for node in nodes_a:
        if node.get("mesh") == m and "weights" in node:
            node["weights"] += [0.0] * k
    check("nodes kept (%d)" % len(nodes_a), nodes_a == norm(b.get("nodes", [])))
    check("the images' bytes kept (%d)" % len(a.get("images", [])),
          [image_bytes(a, abuf, i) for i in a.get("images", [])] == [image_bytes(b, bbuf, i) for i in b.get("images", [])])
    meshes_a, meshes_b = normalised(a, "meshes"), normalised(b, "meshes")
    check("the other meshes kept", all(meshes_a[i] == meshes_b[i] for i in range(len(meshes_a)) if i != m))

    grown = set()
    for an in a.get("animations", []):
        for c in an["channels"]:
            node = a["nodes"][c["target"]["node"]] if "node" in c["target"] else {}
            if c["target"]["path"] == "weights" and node.get("mesh") == m:
                grown.add(an["samplers"][c["sampler"]]["output"])
    same = [i for i in range(len(a["accessors"])) if i not in grown]
    bad = [i for i in same if accessor(a, abuf, i) != accessor(b, bbuf, i)]
    check("every other accessor of IN has the same values at the same index (%d)" % len(same), not bad,
          "differ: %s" % bad[:10])

    ma, mb = a["meshes"][m], b["meshes"][m]
    ok = len(ma["primitives"]) == len(mb["primitives"])
    for pa, pb in zip(ma["primitives"], mb["primitives"]):
        ok &= pa["attributes"] == pb["attributes"] and pa.get("indices") == pb.get("indices")
        ok &= pa.get("material") == pb.get("material") and pb["targets"][:old] == pa["targets"]
        want = {"POSITION", "NORMAL"} if "NORMAL" in pa["attributes"] else {"POSITION"}
        ok &= len(pb["targets"]) == total and all(set(t) == want for t in pb["targets"][old:])
    check("every primitive keeps attributes, indices, material, old targets; gains %d targets %s" %
          (k, "with NORMAL where it has NORMAL"), ok)
    names_a = ma.get("extras", {}).get("targetNames", [str(i) for i in range(old)])
    want = names_a + ["morph t=%g" % (j / k) for j in range(1, k + 1)]
    check("targetNames: the old ones, then morph t=k/K", mb["extras"]["targetNames"] == want)
    check("mesh.weights grown by K zeros", ("weights" not in ma) or mb["weights"] == ma["weights"] + [0] * k)

    ok = len(b["animations"]) == len(a.get("animations", [])) + 1
    for an_a, an_b in zip(a.get("animations", []), b["animations"]):
        ok &= an_a["channels"] == an_b["channels"] and len(an_a["samplers"]) == len(an_b["samplers"])
        for sa, sb in zip(an_a["samplers"], an_b["samplers"]):
            ok &= sa["input"] == sb["input"] and sa.get("interpolation", "LINEAR") == sb.get("interpolation", "LINEAR")
            if sa["output"] in grown:
                va, vb = accessor(a, abuf, sa["output"]), accessor(b, bbuf, sb["output"])
                groups = len(va) // old
                ok &= len(vb) == groups * total and all(
                    vb[g * total:g * total + old] == [struct.unpack("f", struct.pack("f", x))[0]
                                                      for x in va[g * old:(g + 1) * old]] and
                    vb[g * total + old:(g + 1) * total] == [0.0] * k for g in range(groups))
    check("the old animations play as before (weights outputs grown by K zeros per group)", ok)

    last = b["animations"][-1]
    shows = sorted(i for i, n in enumerate(b["nodes"]) if n.get("mesh") == m)
    ok = last.get("name") == "morph" and sorted(c["target"]["node"] for c in last["channels"]) == shows
    ok &= all(c["target"]["path"] == "weights" and c["sampler"] == 0 for c in last["channels"])
    s = last["samplers"][0]
    times, w = accessor(b, bbuf, s["input"]), accessor(b, bbuf, s["output"])
    duration = times[-1]
    ok &= s.get("interpolation", "LINEAR") == "LINEAR" and len(times) == k + 1 and len(w) == (k + 1) * total
    ok &= all(abs(times[j] - duration * j / k) <= 1e-6 * duration for j in range(k + 1))
    ok &= all(w[j * total + t] == (1.0 if t == old + j - 1 and j > 0 else 0.0)
              for j in range(k + 1) for t in range(total))
    check("animation \"morph\": every node showing the mesh, keyframe j = baked target j (%g s)" % duration, ok)
    print("duration %.9g" % duration)
    return failures


if __name__ == "__main__":
    sys.exit(1 if main(sys.argv[1], sys.argv[2]) else 0)
