#!/usr/bin/env bash
# Blender's reading of the files meshtex writes: not a required test (Blender
# is not a build dependency and is absent from CI machines), the Blender half
# of tests/e2e/interop_assimp.sh. For the sample cube (cross unwrap, hard
# normals), a sphere-mapped subdivided cube and, with the shared data, the
# sphere-mapped bunny, it writes PLY (binary, ASCII, and --ply-face-uvs),
# OBJ and STL, imports each with `blender -b --factory-startup --python
# blender_import.py`, and compares Blender's polygons, UV layers and the UV
# of every corner with what meshtex wrote (tests/e2e/lib/obj_corners.py).
# Prints a Markdown table; exits 1 if Blender misreads a default PLY or an
# OBJ, 0 (with a message) when blender is not on PATH. The --ply-face-uvs
# row is information: Blender does not read per-face texcoord lists.
# Usage: tests/bench/interop_blender.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build=${1:-build}
data=${2:-$source_dir/../shared/data}
blender=$(command -v blender || true)
[[ -n $blender ]] || { echo "blender not on PATH: the Blender interop check is skipped."; exit 0; }
bin=$(cd "$build/bin" && pwd)
corners_py="$source_dir/tests/e2e/lib/obj_corners.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin/meshtex-convert" -q "$source_dir/samples/cube.obj" -o cube.obj
"$bin/meshtex-subdivide" -q --levels 2 cube.obj -o smooth.om
"$bin/meshtex-uv" -q --map sphere --replace smooth.om -o sphere.obj
meshes="cube sphere"
if [[ -f $data/meshes/bunny.obj ]]; then
  "$bin/meshtex-uv" -q --map sphere "$data/meshes/bunny.obj" -o bunny.obj && meshes="$meshes bunny"
else
  echo "shared data absent ($data): bunny skipped"
fi

"$blender" --version | head -1
echo
echo "| file | polygons (want) | Blender vertices | UV layers | corners with meshtex's UV |"
echo "|---|---|---|---|---|"
failed=0
for mesh in $meshes; do
  faces=$(grep -c '^f ' $mesh.obj)
  triangles=$("$bin/meshtex-info" --json $mesh.obj | python3 -c "import json,sys; c=json.load(sys.stdin)['counts']; print(c['corners'] - 2 * c['faces'])")
  "$bin/meshtex-convert" -q $mesh.obj -o $mesh.binary.ply
  "$bin/meshtex-convert" -q --ascii $mesh.obj -o $mesh.ascii.ply
  "$bin/meshtex-convert" -q --ply-face-uvs $mesh.obj -o $mesh.face-uvs.ply
  "$bin/meshtex-convert" -q $mesh.obj -o $mesh.stl 2>/dev/null
  for file in $mesh.binary.ply $mesh.ascii.ply $mesh.face-uvs.ply $mesh.obj $mesh.stl; do
    want=$faces; [[ $file == *.stl ]] && want=$triangles
    read -r _ vertices _ polygons _ layers < <("$blender" -b --factory-startup --python "$here/blender_import.py" -- \
      "$file" "$file.blender.obj" 2>/dev/null | grep '^vertices ') || { echo "| $file | import failed | | | |"; failed=1; continue; }
    agree="-"
    if [[ $file != *.stl ]]; then
      agree=$(python3 "$corners_py" $mesh.obj "$file.blender.obj" 1e-6) ||
        { [[ $file == *.face-uvs.ply ]] || failed=1; }
    fi
    [[ $polygons == "$want" ]] || { [[ $file == *.face-uvs.ply ]] || failed=1; }
    echo "| $file | $polygons ($want) | $vertices | $layers | $agree |"
  done
done
exit $failed
