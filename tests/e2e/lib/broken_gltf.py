#!/usr/bin/env python3
"""broken_gltf.py DIR: writes small glTF assets into DIR, one valid and several
with one spec violation each that meshtex's glTF reader tolerates or refuses,
for comparing meshtex-check's glTF rules with the Khronos glTF-Validator.

Each asset is a textured unit quad (two triangles, POSITION, NORMAL,
TEXCOORD_0, indices) in a .gltf with an embedded base64 buffer and image;
names say what is broken. Built here, not by meshtex, so the files do not
depend on the writer under test."""
import base64
import copy
import json
import os
import struct
import sys
import zlib


def png(width, height, rgb):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    rows = b"".join(b"\0" + bytes(rgb) * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


POSITIONS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
NORMALS = [(0, 0, 1)] * 4
UVS = [(0, 1), (1, 1), (1, 0), (0, 0)]
INDICES = [0, 1, 2, 0, 2, 3]


def data_uri(mime, data):
    return f"data:{mime};base64," + base64.b64encode(data).decode()


def base_document(image_bytes=None):
    floats = lambda rows: b"".join(struct.pack("<%df" % len(r), *r) for r in rows)
    parts = [floats(POSITIONS), floats(NORMALS), floats(UVS), struct.pack("<6H", *INDICES) + b"\0\0"]
    offsets, blob = [], b""
    for p in parts:
        offsets.append(len(blob))
        blob += p
    views = [{"buffer": 0, "byteOffset": o, "byteLength": len(p), "target": 34963 if i == 3 else 34962}
             for i, (o, p) in enumerate(zip(offsets, parts))]
    views[3]["byteLength"] = 12
    return {
        "asset": {"version": "2.0", "generator": "broken_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{}],
        "images": [{"uri": data_uri("image/png", image_bytes or png(2, 2, (200, 100, 50)))}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob), "uri": data_uri("application/octet-stream", blob)}],
    }


def variants():
    good = base_document()
    yield "valid", good

    def edit(fn):
        doc = copy.deepcopy(good)
        fn(doc)
        return doc

    prim = lambda d: d["meshes"][0]["primitives"][0]
    # The case: a max below the data, and a material that does not exist.
    yield "max-low-missing-material", edit(lambda d: (d["accessors"][0].update(max=[1, 0.5, 0]),
                                                      prim(d).update(material=3)))
    yield "max-high", edit(lambda d: d["accessors"][0].update(max=[2, 1, 0]))
    yield "min-high-min-low", edit(lambda d: d["accessors"][0].update(min=[0.25, -1, 0]))
    yield "uv-min-max", edit(lambda d: d["accessors"][2].update(min=[0, 0], max=[1, 0.75]))
    yield "index-max", edit(lambda d: d["accessors"][3].update(min=[0], max=[2]))
    yield "texcoord-1", edit(lambda d: d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(texCoord=1))
    yield "normal-texcoord-2", edit(lambda d: d["materials"][0].update(normalTexture={"index": 0, "texCoord": 2}))
    yield "missing-accessors", edit(lambda d: prim(d).update(indices=7) or prim(d)["attributes"].update(TEXCOORD_0=9))
    yield "missing-view-and-buffer", edit(lambda d: (d["accessors"][1].update(bufferView=8),
                                                     d["bufferViews"][2].update(buffer=1)))
    yield "missing-mesh-and-node", edit(lambda d: (d["nodes"].append({"mesh": 4, "children": [6]}),
                                                   d["scenes"][0]["nodes"].append(1), d.update(scene=0)))
    yield "missing-texture", edit(lambda d: d["materials"][0].update(emissiveTexture={"index": 4}))
    yield "missing-image-and-sampler", edit(lambda d: d["textures"][0].update(source=2, sampler=1))
    yield "garbage-image", edit(lambda d: d["images"][0].update(uri=data_uri("image/png", b"not an image at all!")))
    yield "truncated-image", edit(lambda d: d["images"][0].update(uri=data_uri("image/png", png(2, 2, (1, 2, 3))[:20])))
    yield "jpeg-declared-png", edit(lambda d: d["images"][0].update(
        uri=data_uri("image/jpeg", png(2, 2, (9, 9, 9)))))
    # Images in files beside the .gltf (written by main from FILES).
    yield "garbage-image-file", edit(lambda d: d["images"][0].update(uri="garbage.png"))
    yield "truncated-image-file", edit(lambda d: d["images"][0].update(uri="truncated.png"))
    yield "corrupt-image-data", edit(lambda d: d["images"][0].update(uri="corrupt.png"))
    yield "missing-image-file", edit(lambda d: d["images"][0].update(uri="no-such.png"))
    yield "missing-buffer-file", edit(lambda d: d["buffers"][0].update(uri="no-such.bin"))


def corrupt_png():
    data = bytearray(png(8, 8, (10, 20, 30)))
    idat = data.index(b"IDAT") + 4
    data[idat:idat + 6] = b"\xff" * 6   # a broken zlib stream; the CRC no longer matches
    return bytes(data)


FILES = {"garbage.png": b"not an image at all, just text\n", "truncated.png": png(4, 4, (5, 6, 7))[:30],
         "corrupt.png": corrupt_png()}


def to_glb(doc):
    """The same asset as a GLB: the buffer in the BIN chunk, images in buffer views."""
    doc = copy.deepcopy(doc)
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    for image in doc["images"]:
        if not image.get("uri", "").startswith("data:"):
            continue
        head, data = image.pop("uri").split(",", 1)
        blob += b"\0" * (-len(blob) % 4)
        data = base64.b64decode(data)
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        image.update(bufferView=len(doc["bufferViews"]) - 1, mimeType=head[5:].split(";")[0])
        blob += data
    blob += b"\0" * (-len(blob) % 4)
    doc["buffers"] = [{"byteLength": len(blob)}]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, doc in variants():
        with open(os.path.join(out, name + ".gltf"), "w") as f:
            json.dump(doc, f, indent=1)
        if name in GLB_VARIANTS:
            with open(os.path.join(out, name + ".glb"), "wb") as f:
                f.write(to_glb(doc))
    for name, data in FILES.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


# The variants also written as GLB: the image ones test bufferView images.
GLB_VARIANTS = {"valid", "max-low-missing-material", "texcoord-1", "garbage-image", "truncated-image",
                "jpeg-declared-png"}


if __name__ == "__main__":
    main()
