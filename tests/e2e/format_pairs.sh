# Conversions between every pair of formats keep what both can hold: the
# face and vertex counts always, UVs where both hold UVs, creases where both
# hold creases, and PLY's vertices split at seams are welded back on reading.
# (Value-by-value round trips are in the io unit tests.)
source "$(dirname "$0")/lib/common.bash"
formats=$(mesh_formats) || exit 1
uv=$(mesh_formats uv) && polygons=$(mesh_formats polygons) || exit 1
for a in $formats; do
  meshtex-convert -q --draco-position-bits 0 --draco-uv-bits 0 "$SAMPLES/cube.obj" -o x.$a || fail "write $a"
  for b in $formats; do
    meshtex-convert -q --draco-position-bits 0 --draco-uv-bits 0 x.$a -o y.$a.$b &&
      meshtex-info --json y.$a.$b > y.$a.$b.json || fail "$a -> $b: conversion failed"
  done
done
# One checker for all pairs (a Python start per pair would dominate the time).
python3 - "$uv" "$polygons" $formats <<'PY' || fail "format pair expectations"
import json, sys
uv = set(sys.argv[1].split())          # also the formats with normals
polygons = set(sys.argv[2].split())
formats = sys.argv[3:]
bad = 0
for a in formats:
    for b in formats:
        d = json.load(open(f"y.{a}.{b}.json"))
        # PLY holds one UV and normal per vertex: the cube's seams split its
        # vertices in the file, and meshtex's reader welds them back.
        want = {"vertices": 8, "faces": 6 if a in polygons and b in polygons else 12,
                "bounds": [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]}
        got = {"vertices": d["counts"]["vertices"], "faces": d["counts"]["faces"],
               "bounds": d["bounds"]["min"] + d["bounds"]["max"]}
        if a in uv and b in uv:
            want.update(uv_area=0.375, flipped=0)
            got.update(uv_area=round(d["uv"]["area"], 6), flipped=d["uv"]["flipped_faces"])
        if got != want:
            print(f"FAIL: {a} -> {b}: got {got}, want {want}", file=sys.stderr)
            bad += 1
print(f"{len(formats) ** 2 - bad} of {len(formats) ** 2} pairs as expected")
sys.exit(1 if bad else 0)
PY
# Every glTF and GLB written above passes the Khronos glTF-Validator (a mesh
# without materials leaves its UVs unused: an info, not a warning).
validate_gltf "glTF and GLB from every format" x.gltf x.glb y.*.gltf y.*.glb
meshtex-convert -q --external x.glb -o ext.gltf && [ -f ext.bin ] && ! grep -q base64 ext.gltf &&
  pass "--external writes a .bin beside the .gltf" || fail "--external: $(ls)"
validate_gltf "external glTF" ext.gltf
# Creases survive OBJ <-> OM.
meshtex-convert -q "$SAMPLES/cube.obj" -o c.om && meshtex-convert -q c.om -o c.obj
[ "$(grep -c '^t crease' c.obj)" = 4 ] && pass "creases through OM" || fail "creases through OM: $(grep -c '^t crease' c.obj)"
finish
