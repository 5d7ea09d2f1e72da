# Corner-by-corner comparison of OBJ files, for the interop tests (assimp's
# and Blender's readings exported as OBJ against the OBJ meshtex wrote), with
# no meshtex reader involved.
#   obj_corners.py REF.obj GOT.obj TOLERANCE [normals]: the same faces and
#     corners, and each corner's position, UV (and normal) within TOLERANCE,
#     relative to the value's size above 1. A face may start at another
#     corner of the same cycle (Blender's PLY importer rotates faces whose
#     last vertex is vertex 0, a legacy of its old mesh format): the
#     rotation that matches the positions best is compared. Prints how many
#     corners agree, and how many faces were rotated; exit 1 if any corner
#     does not agree.
#   obj_corners.py combos REF.obj: the number of distinct (vertex, UV,
#     normal) triples among the corners: the vertices a file that stores one
#     UV and normal per vertex needs.
import sys
def parse(path):
    v, vt, vn, faces = [], [], [], []
    pick = lambda arr, s: arr[int(s) - 1] if s else None
    for line in open(path):
        w = line.split()
        if not w: continue
        if w[0] == "v": v.append(tuple(map(float, w[1:4])))
        elif w[0] == "vt": vt.append(tuple(map(float, w[1:3])))
        elif w[0] == "vn": vn.append(tuple(map(float, w[1:4])))
        elif w[0] == "f":
            corners = []
            for c in w[1:]:
                p = (c.split("/") + ["", ""])[:3]
                corners.append((int(p[0]), pick(v, p[0]), pick(vt, p[1]), pick(vn, p[2])))
            faces.append(corners)
    return faces
if sys.argv[1] == "combos":
    print(len({(c[0], c[2], c[3]) for f in parse(sys.argv[2]) for c in f}))
    sys.exit(0)
ref, got, tol = parse(sys.argv[1]), parse(sys.argv[2]), float(sys.argv[3])
normals = len(sys.argv) > 4
if len(ref) != len(got) or any(len(a) != len(b) for a, b in zip(ref, got)):
    print(f"faces differ: {len(ref)} vs {len(got)}"); sys.exit(1)
def difference(x, y):
    return max(abs(p - q) / max(1.0, abs(p)) for p, q in zip(x, y))
def aligned(fa, fb):
    # fb rotated to start where fa does: the rotation with the closest positions.
    best = min(range(len(fb)), key=lambda r: max(difference(a[1], b[1]) for a, b in zip(fa, fb[r:] + fb[:r])))
    return fb[best:] + fb[:best], best != 0
bad, worst, rotated = 0, 0.0, 0
for fa, fb in zip(ref, got):
    fb, turned = aligned(fa, fb)
    rotated += turned
    for a, b in zip(fa, fb):
        pairs = [(a[1], b[1]), (a[2], b[2])] + ([(a[3], b[3])] if normals else [])
        for x, y in pairs:
            if x is None or y is None:
                bad += 1; continue
            d = difference(x, y)
            worst = max(worst, d)
            bad += d > tol
corners = sum(len(f) for f in ref)
print(f"{corners - bad} of {corners} corners agree (largest difference {worst:.3g})" +
      (f", {rotated} faces start at another corner" if rotated else ""))
sys.exit(1 if bad else 0)
