#!/bin/bash
# Distortion of every projection on the public test meshes: for each mesh of
# ../shared/data/meshes (and a few OpenSubdiv shapes) and each --map, the
# figures meshtex-uv's --report gives: time, Sander L2 / L-infinity stretch,
# angle distortion, flipped and spanning faces, overlap, and what the seam
# and pole handling did. A Markdown table on standard output.
#
#   tests/bench/uv_metrics.sh [BUILD_DIR]      (default: build)
set -euo pipefail

build=${1:-build}
bin="$build/bin"
root=$(cd "$(dirname "$0")/../.." && pwd)
data="$root/../shared/data"
[ -x "$bin/meshtex-uv" ] || { echo "no $bin/meshtex-uv: build first" >&2; exit 2; }
[ -d "$data/meshes" ] || { echo "skipped: $data/meshes is absent (the shared test data)"; exit 0; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

meshes=("$data"/meshes/*.obj "$data"/osd-shapes/catmark_torus.obj "$data"/osd-shapes/catmark_pole360.obj)

echo "| mesh | faces | map | project ms | L2 | L-inf | angle | flipped | spanning | overlap % | seam faces | pole corners | pierced |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for mesh in "${meshes[@]}"; do
  [ -f "$mesh" ] || continue
  name=$(basename "$mesh" .obj)
  for map in sphere cylinder planar box; do
    report="$scratch/$name.$map.json"
    if ! "$bin/meshtex-uv" -q --map "$map" --replace "$mesh" -o "$scratch/out.obj" --report "$report" 2>"$scratch/err"; then
      echo "| $name | | $map | failed: $(head -c 120 "$scratch/err") |||||||||"
      continue
    fi
    python3 - "$report" "$name" "$map" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
u, p = r["uv"], r["projection"]
ms = 1000 * r["stages"]["project"]["wall_seconds"]
def g(x):
    return "inf" if x is None else f"{x:.4g}"
print(f"| {sys.argv[2]} | {r['counts']['faces']} | {sys.argv[3]} | {ms:.2f} | {g(u['l2_stretch'])} | {g(u['linf_stretch'])} | "
      f"{g(u['angle_distortion'])} | {u['flipped_faces']} | {u['spanning_faces']} | {100 * u['overlap_fraction']:.2f} | "
      f"{p['seam_faces']} | {p['pole_corners']} | {p['pierced_faces']} |")
EOF
  done
done
