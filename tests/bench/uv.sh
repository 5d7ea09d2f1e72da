#!/usr/bin/env bash
# meshtex-uv throughput for each projection on a sphere-like mesh of over a
# million triangles, and, where Blender is installed, Blender's sphere and
# cylinder projections side by side on the same mesh: time ratio and seam
# handling (UV faces spanning more than half the texture in u, UV faces
# flipped against the majority), counted by the same script over both
# outputs. The sphere is tilted off the projection axis and turned off the
# seam, so faces straddle the seam and the axis pierces faces near the poles,
# as on scanned meshes. These machines are shared and noisy: quote ratios.
# Usage: tests/bench/uv.sh [BUILD_DIR] [SEGMENTS] [RUNS]
set -euo pipefail
build=${1:-build}
segments=${2:-1024}
runs=${3:-5}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A latitude/longitude sphere about z with SEGMENTS columns and SEGMENTS/2
# bands, triangulated, tilted by 0.05 rad about x.
python3 - "$segments" "$work/sphere.obj" <<'PY'
import math, sys
n = int(sys.argv[1]); m = n // 2
c, s = math.cos(0.05), math.sin(0.05)
out = []
def vertex(x, y, z):
    out.append("v %.17g %.17g %.17g\n" % (x, c * y - s * z, s * y + c * z))
vertex(0, 0, 1)
for j in range(1, m):
    t = math.pi * j / m
    for i in range(n):
        p = 2 * math.pi * (i + 0.3) / n
        vertex(math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t))
vertex(0, 0, -1)
south = 2 + (m - 1) * n
idx = lambda i, j: 2 + (j - 1) * n + i % n
for i in range(n):
    out.append("f 1 %d %d\n" % (idx(i, 1), idx(i + 1, 1)))
for j in range(1, m - 1):
    for i in range(n):
        a, b, cc, d = idx(i, j), idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)
        out.append("f %d %d %d\nf %d %d %d\n" % (a, b, cc, a, cc, d))
for i in range(n):
    out.append("f %d %d %d\n" % (idx(i, m - 1), south, idx(i + 1, m - 1)))
open(sys.argv[2], "w").write("".join(out))
PY

# uv_faces OBJ: "faces spanning flipped" over the OBJ's UV faces.
uv_faces() {
  python3 - "$1" <<'PY'
import sys
vt, faces = [], []
for line in open(sys.argv[1]):
    if line.startswith("vt "):
        vt.append(tuple(map(float, line.split()[1:3])))
    elif line.startswith("f "):
        faces.append([int(c.split("/")[1]) - 1 for c in line.split()[1:]])
spanning = positive = negative = 0
for f in faces:
    uv = [vt[i] for i in f]
    us = [p[0] for p in uv]
    spanning += max(us) - min(us) > 0.5
    area = sum(uv[k][0] * uv[(k + 1) % len(uv)][1] - uv[(k + 1) % len(uv)][0] * uv[k][1] for k in range(len(uv)))
    positive += area > 0
    negative += area < 0
print(len(faces), spanning, min(positive, negative))
PY
}

median() { sort -g | sed -n "$(( (runs + 1) / 2 ))p"; }

# ours MAP: runs meshtex-uv RUNS times; sets project_seconds, faces, and
# the report of the last run in $work/MAP.json.
declare -A ours_seconds
ours() {
  local map=$1 times=()
  for _ in $(seq "$runs"); do
    "$bin/meshtex-uv" -q --map "$map" --axis z "$work/sphere.obj" -o "$work/ours-$map.obj" --report "$work/$map.json"
    times+=("$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["stages"]["project"]["wall_seconds"])' "$work/$map.json")")
  done
  ours_seconds[$map]=$(printf '%s\n' "${times[@]}" | median)
}

faces=$(grep -c '^f ' "$work/sphere.obj")
echo "Input: a tilted latitude/longitude sphere, $faces triangles; meshtex-uv --axis z, median of $runs runs" \
     "of the report's project stage"
echo
echo "| --map | faces out | project s | Mfaces/s | seam faces | pole corners | pierced faces | spanning | flipped |"
echo "|---|---|---|---|---|---|---|---|---|"
for map in sphere cylinder planar box; do
  ours "$map"
  read -r out_faces spanning flipped < <(uv_faces "$work/ours-$map.obj")
  python3 - "$work/$map.json" "${ours_seconds[$map]}" "$faces" "$out_faces" "$spanning" "$flipped" "$map" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["projection"]
t, faces, out, spanning, flipped, name = float(sys.argv[2]), int(sys.argv[3]), *sys.argv[4:]
print(f"| {name} | {out} | {t:.3f} | {faces / 1e6 / max(t, 1e-6):.1f} | {r['seam_faces']} | {r['pole_corners']} "
      f"| {r['pierced_faces']} | {spanning} | {flipped} |")
PY
done
echo
echo "Flipped counts UV faces wound against the majority. A planar projection of a closed surface"
echo "mirrors its back half by nature; on the sphere and cylinder the few left are slivers beside the"
echo "axis that do not contain it: their corners' u spread over a wide angle and the straight UV"
echo "triangle turns over (Blender's per-corner projections show the same, below)."
echo
if ! command -v blender >/dev/null; then
  echo "Blender is not installed: the side-by-side comparison was skipped."
  exit 0
fi
echo "Blender $(blender --version 2>/dev/null | head -1 | cut -d' ' -f2): bpy.ops.uv.{sphere,cylinder}_project," \
     "ALIGN_TO_OBJECT, POLAR_ZX, no aspect correction, clipping or scaling; operator call only, median of $runs calls"
echo
echo "| projection | meshtex s | Blender s | Blender / meshtex | spanning (meshtex / Blender) | flipped (meshtex / Blender) |"
echo "|---|---|---|---|---|---|"
for map in sphere cylinder; do
  blender_seconds=$(blender -b --factory-startup --python "$here/blender_project.py" -- \
      "$work/sphere.obj" "$work/blender-$map.obj" "$map" "$runs" 2>/dev/null | sed -n 's/^seconds //p')
  if [ -z "$blender_seconds" ]; then echo "| $map | Blender failed | | | | |"; continue; fi
  read -r _ ours_spanning ours_flipped < <(uv_faces "$work/ours-$map.obj")
  read -r _ b_spanning b_flipped < <(uv_faces "$work/blender-$map.obj")
  awk -v m="$map" -v o="${ours_seconds[$map]}" -v b="$blender_seconds" -v os="$ours_spanning" -v bs="$b_spanning" \
      -v of="$ours_flipped" -v bf="$b_flipped" 'BEGIN {
    printf "| %s | %.3f | %.3f | %.2f | %d / %d | %d / %d |\n", m, o, b, b / (o > 0 ? o : 1e-6), os, bs, of, bf }'
done
