#!/usr/bin/env bash
# Blender's reading of the files meshtex writes: not a required test (Blender
# is not a build dependency and is absent from CI machines), the Blender half
# of tests/e2e/interop_assimp.sh. For the sample cube (cross unwrap, hard
# normals), a sphere-mapped subdivided cube and, with the shared data, the
# sphere-mapped bunny, it writes PLY (binary, ASCII, and --ply-face-uvs),
# OBJ and STL, imports each with `blender -b --factory-startup --python
# blender_import.py`, and compares Blender's polygons, UV layers and the UV
# of every corner with what meshtex wrote (tests/e2e/lib/obj_corners.py).
# Then it packs finished assets (GLB, external glTF, OBJ + MTL, and a GLB
# with a lightmap UV set carrying the occlusion map) and imports each with
# blender_asset.py: the images must reach the Principled BSDF, decoded, and
# the lightmap asset must have two UV layers with the occlusion on the
# second. Prints Markdown tables; exits 1 if Blender misreads a default PLY,
# an OBJ or an asset, 0 (with a message) when blender is not on PATH. The --ply-face-uvs
# row is information: Blender does not read per-face texcoord lists.
# Blender's glTF importer needs Debian's python3-numpy (blender_asset.py works around
# its use of numpy.bool, which NumPy 1.24 removed).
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

# Finished assets: a packed GLB, an external glTF, OBJ + MTL, and a GLB with
# a lightmap set whose occlusion map is bound to it. Blender must connect
# the base colour and normal images (decoded, at their size) and, for the
# lightmap asset, read two UV layers with the occlusion on the second.
"$bin/meshtex-atlas" -q --replace cube.obj -o atlas.obj
"$bin/meshtex-bake" -q atlas.obj --texture marble --ramp marble --size 128 -o marble.png
"$bin/meshtex-normalmap" -q "$source_dir/samples/bumps.png" --mesh atlas.obj --height-range 0.05 -o normal.png
mkdir -p external objasset
"$bin/meshtex-pack" -q atlas.obj --base-color marble.png --normal normal.png -o asset.glb
"$bin/meshtex-pack" -q atlas.obj --base-color marble.png --normal normal.png --external -o external/asset.gltf
"$bin/meshtex-pack" -q atlas.obj --base-color marble.png --normal normal.png -o objasset/asset.obj
"$bin/meshtex-atlas" -q asset.glb --uv-set 1 --resolution 256 -o lightmapped.glb
"$bin/meshtex-pack" -q lightmapped.glb --base-color marble.png --occlusion normal.png --occlusion-uv-set 1 -o ao.glb
echo
echo "| asset | polygons | UV layers | base colour image | normal image | occlusion image (UV layer) |"
echo "|---|---|---|---|---|---|"
for file in asset.glb external/asset.gltf objasset/asset.obj ao.glb; do
  line=$("$blender" -b --factory-startup --python "$here/blender_asset.py" -- "$file" 2>/dev/null | grep '^ASSET ') ||
    { echo "| $file | import failed | | | | |"; failed=1; continue; }
  python3 - "$file" "${line#ASSET }" <<'PY' || failed=1
import json, sys
file, report = sys.argv[1], json.loads(sys.argv[2])
slots = {}
for material in report["materials"].values():
    slots.update(material)
def cell(name, layer=False):
    s = slots.get(name)
    if not s:
        return "-"
    text = f'{s["image"]} {s["size"][0]}x{s["size"][1]} {s["colorspace"]}'
    return text + (f' ({s["uv"] or "default"})' if layer else "")
print(f'| {file} | {report["polygons"]} | {", ".join(report["uv_layers"])} | {cell("Base Color")} | '
      f'{cell("Normal")} | {cell("Occlusion", True)} |')
ok = report["polygons"] > 0 and slots.get("Base Color", {}).get("size") == [128, 128]
if file != "ao.glb":
    ok = ok and "Normal" in slots and len(report["uv_layers"]) == 1
else:
    occlusion = slots.get("Occlusion", {})
    ok = ok and len(report["uv_layers"]) == 2 and occlusion.get("uv") == report["uv_layers"][1]
sys.exit(0 if ok else 1)
PY
done
exit $failed
