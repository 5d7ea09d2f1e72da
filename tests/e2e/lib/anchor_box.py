"""anchor_box.py IN.obj OUT.obj X0 Y0 Z0 X1 Y1 Z1: IN with two triangles a
millionth of a unit wide at the box's two corners (no screen area: the
renderer culls them), so meshtex-render, which frames a mesh's bounding box,
frames two meshes anchored to one box with the same camera."""
import sys

src, out = sys.argv[1], sys.argv[2]
corners = [list(map(float, sys.argv[3:6])), list(map(float, sys.argv[6:9]))]
counts = {'v': 0, 'vt': 0, 'vn': 0}
with open(out, 'w') as o:
    for line in open(src):
        key = line.split(' ', 1)[0]
        if key in counts:
            counts[key] += 1
        o.write(line)
    for c in corners:
        for d in ((0, 0, 0), (1e-6, 0, 0), (0, 1e-6, 0)):
            o.write('v %.17g %.17g %.17g\n' % tuple(c[i] + d[i] for i in range(3)))
    o.write('vt 0 0\nvt 0.001 0\nvt 0 0.001\nvn 0 0 1\n')
    v, t, n = counts['v'], counts['vt'], counts['vn'] + 1
    for k in (0, 3):
        o.write('f ' + ' '.join('%d/%d/%d' % (v + k + i + 1, t + i + 1, n) for i in range(3)) + '\n')
