#!/usr/bin/env python3
"""glb_json.py GLB: prints the JSON chunk of a GLB file.
glb_json.py GLB --drop-required NAME OUT: writes OUT, a copy of GLB whose
extensionsRequired no longer lists NAME (chunks re-padded as the spec says)."""
import json
import struct
import sys


def split(data):
    length, kind = struct.unpack_from("<II", data, 12)
    assert kind == 0x4E4F534A, "first chunk is not JSON"
    return json.loads(data[20:20 + length]), data[20 + length:]


def main():
    data = open(sys.argv[1], "rb").read()
    doc, rest = split(data)
    if len(sys.argv) == 2:
        print(json.dumps(doc, indent=1))
        return
    doc["extensionsRequired"] = [e for e in doc.get("extensionsRequired", []) if e != sys.argv[3]]
    if not doc["extensionsRequired"]:
        del doc["extensionsRequired"]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    out = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    open(sys.argv[4], "wb").write(struct.pack("<III", 0x46546C67, 2, 12 + len(out)) + out)


main()
