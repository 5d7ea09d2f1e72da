"""vertex_distance.py A.obj B.obj: the largest distance between A's and B's
vertices of the same index, printed. For two meshes of one connectivity
(here LOW's bilinear subdivision at one level, displaced two ways) every
point of one face lies within that distance of the matching point of the
other's face (the faces' corners move at most that far, and the points
between are the same affine combinations of them), so it bounds the
Hausdorff distance between the two surfaces from above. Exits 1 when the
meshes' vertex or face counts differ."""
import math, sys


def read(path):
    vertices, faces = [], []
    for line in open(path):
        if line.startswith("v "):
            vertices.append(tuple(map(float, line.split()[1:4])))
        elif line.startswith("f "):
            faces.append(tuple(c.split("/")[0] for c in line.split()[1:]))
    return vertices, faces


(va, fa), (vb, fb) = read(sys.argv[1]), read(sys.argv[2])
if len(va) != len(vb) or fa != fb:
    sys.exit(f"vertex_distance.py: {sys.argv[1]} and {sys.argv[2]} differ in connectivity "
             f"({len(va)} and {len(vb)} vertices)")
print(max(math.dist(a, b) for a, b in zip(va, vb)))
