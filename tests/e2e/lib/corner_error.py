#!/usr/bin/env python3
"""Largest position, UV and normal differences between two OBJ meshes whose
faces and vertices may be reordered (gltfpack reorders both): each vertex of
OTHER is matched to the nearest vertex of REFERENCE, each face to the
reference face on the same vertices, and each corner's UV and normal to that
face's corner at the same vertex. Independent of meshtex's own comparison.
Prints a JSON object: max_position, max_uv, max_normal, unmatched_faces, and
the reference's largest bounding-box side (position_extent) and UV range
side (uv_extent), from which quantisation bounds follow."""
import json
import math
import sys


def read_obj(path):
    v, vt, vn, faces = [], [], [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                v.append(tuple(map(float, w[1:4])))
            elif w[0] == "vt":
                vt.append(tuple(map(float, w[1:3])))
            elif w[0] == "vn":
                vn.append(tuple(map(float, w[1:4])))
            elif w[0] == "f":
                corners = []
                for c in w[1:]:
                    parts = (c.split("/") + ["", ""])[:3]
                    corners.append(tuple(int(p) - 1 if p else None for p in parts))
                faces.append(corners)
    return v, vt, vn, faces


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def nearest_map(ref, other, cell):
    grid = {}
    for i, p in enumerate(ref):
        grid.setdefault(tuple(int(math.floor(x / cell)) for x in p), []).append(i)
    out = []
    for p in other:
        c = tuple(int(math.floor(x / cell)) for x in p)
        best, best_d = None, math.inf
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for i in grid.get((c[0] + dx, c[1] + dy, c[2] + dz), []):
                        d = dist(ref[i], p)
                        if d < best_d:
                            best, best_d = i, d
        out.append((best, best_d))
    return out


def main():
    ref_path, other_path, cell = sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 1e-3
    rv, rvt, rvn, rf = read_obj(ref_path)
    ov, ovt, ovn, of = read_obj(other_path)
    match = nearest_map(rv, ov, cell)
    result = {"max_position": 0.0, "max_uv": 0.0, "max_normal": 0.0, "unmatched_faces": 0,
              "position_extent": max(max(p[k] for p in rv) - min(p[k] for p in rv) for k in range(3)),
              "uv_extent": max(max(t[k] for t in rvt) - min(t[k] for t in rvt) for k in range(2)) if rvt else 0.0}
    if any(m[0] is None for m in match):
        result["unmatched_faces"] = len(of)
        print(json.dumps(result))
        return
    result["max_position"] = max(m[1] for m in match)
    by_vertices = {}
    for face in rf:
        by_vertices.setdefault(frozenset(c[0] for c in face), face)
    for face in of:
        ref_face = by_vertices.get(frozenset(match[c[0]][0] for c in face))
        if ref_face is None or len(ref_face) != len(face):
            result["unmatched_faces"] += 1
            continue
        ref_corner = {c[0]: c for c in ref_face}
        for c in face:
            r = ref_corner[match[c[0]][0]]
            if c[1] is not None and r[1] is not None:
                result["max_uv"] = max(result["max_uv"], dist(ovt[c[1]], rvt[r[1]]))
            if c[2] is not None and r[2] is not None:
                result["max_normal"] = max(result["max_normal"], dist(ovn[c[2]], rvn[r[2]]))
    print(json.dumps(result))


main()
