#!/usr/bin/env python3
"""gltf_tangents.py METHOD IN.glb OUT.glb: rewrites the TANGENT attribute of
the first primitive of a GLB (float32, as meshtex-pack writes it) by METHOD,
and prints the faces (triangles, in index order) where the new frames differ
most from the old, as JSON: {"angle": degrees, "faces": [...]} (the faces
within 0.01 degrees of the largest angle).

METHOD:
  rotate:V:DEG  the tangent of vertex V turned by DEG about its normal
  first-face    each vertex's tangent from the first triangle that uses it
                (dP/du made orthogonal to the normal, no averaging): the
                simple method MikkTSpace replaced
"""
import json
import math
import struct
import sys


def split(data):
    length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + length])
    bin_length = struct.unpack_from("<I", data, 20 + length)[0]
    return doc, bytearray(data[28 + length:28 + length + bin_length])


def join(doc, blob):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + bytes(blob)
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


class Attribute:
    def __init__(self, doc, index):
        a = doc["accessors"][index]
        view = doc["bufferViews"][a["bufferView"]]
        self.count = a["count"]
        self.width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
        self.format = {5126: "f", 5125: "I", 5123: "H", 5121: "B"}[a["componentType"]]
        size = struct.calcsize(self.format)
        self.offset = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        self.stride = view.get("byteStride", size * self.width)

    def read(self, blob):
        return [struct.unpack_from("<%d%s" % (self.width, self.format), blob, self.offset + i * self.stride)
                for i in range(self.count)]

    def write(self, blob, values):
        for i, v in enumerate(values):
            struct.pack_into("<%d%s" % (self.width, self.format), blob, self.offset + i * self.stride, *v)


sub = lambda a, b: [x - y for x, y in zip(a, b)]
dot = lambda a, b: sum(x * y for x, y in zip(a, b))
cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(v):
    n = math.sqrt(dot(v, v))
    return [x / n for x in v] if n else v


def rotate(t, n, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    b = cross(n, t)
    return [c * x + s * y for x, y in zip(t, b)]


def first_face_tangents(positions, uvs, normals, tangents, triangles):
    out = [None] * len(positions)
    for tri in triangles:
        p0, p1, p2 = (positions[i] for i in tri)
        (u0, v0), (u1, v1), (u2, v2) = (uvs[i] for i in tri)
        v0, v1, v2 = -v0, -v1, -v2   # glTF's v points down; MikkTSpace's frames are for v up
        e1, e2 = sub(p1, p0), sub(p2, p0)
        det = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0)
        if det == 0:
            continue
        dpdu = [((v2 - v0) * a - (v1 - v0) * b) / det for a, b in zip(e1, e2)]
        for i in tri:
            if out[i] is None:
                n = normals[i]
                t = unit(sub(dpdu, [dot(dpdu, n) * x for x in n]))
                out[i] = t + [tangents[i][3]]
    return [o if o is not None else list(t) for o, t in zip(out, tangents)]


def angle(a, b):
    if (a[3] < 0) != (b[3] < 0):
        return 180.0
    c = dot(a[:3], b[:3]) / math.sqrt(dot(a[:3], a[:3]) * dot(b[:3], b[:3]))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def main():
    method, src, dst = sys.argv[1:4]
    doc, blob = split(open(src, "rb").read())
    prim = doc["meshes"][0]["primitives"][0]
    attr = {k: Attribute(doc, i) for k, i in prim["attributes"].items()}
    indices = [i[0] for i in Attribute(doc, prim["indices"]).read(blob)]
    triangles = [indices[i:i + 3] for i in range(0, len(indices), 3)]
    old = attr["TANGENT"].read(blob)
    if method.startswith("rotate:"):
        _, vertex, degrees = method.split(":")
        normals = attr["NORMAL"].read(blob)
        new = [list(t) for t in old]
        v = int(vertex)
        new[v] = rotate(list(old[v][:3]), list(normals[v]), float(degrees)) + [old[v][3]]
    else:
        new = first_face_tangents(attr["POSITION"].read(blob), attr["TEXCOORD_0"].read(blob),
                                  attr["NORMAL"].read(blob), old, triangles)
    attr["TANGENT"].write(blob, new)
    # The frames as float32 stores them, compared with the old ones.
    stored = attr["TANGENT"].read(blob)
    per_face = [max(angle(stored[i], old[i]) for i in tri) for tri in triangles]
    worst = max(per_face)
    open(dst, "wb").write(join(doc, blob))
    print(json.dumps({"angle": worst, "faces": [f for f, a in enumerate(per_face) if a >= worst - 0.01]}))


if __name__ == "__main__":
    main()
