# meshtex-bake --from on real meshes (spot and bunny from ../shared/data,
# skipped when absent), against references the bake does not compute:
# LOW is the mesh with a meshtex-atlas layout, HIGH LOW subdivided (bilinear,
# 2 levels on spot, 1 on bunny: about 70 000 and 86 000 quads) and displaced
# along LOW's own normals by a noise field of amplitude 1% of the diagonal.
# - Round trip: the height baked from HIGH, fed to meshtex-displace at the
#   same subdivision along the same normals, rebuilds HIGH. The Hausdorff
#   distance between the two (meshtex-diff, to 1e-5 of the diagonal) is
#   bounded, and many times smaller than LOW's own (LOW subdivided alike,
#   not displaced). It is checked against an upper bound that shares no
#   code with meshtex-diff: the largest distance between matching vertices
#   (lib/vertex_distance.py says why it bounds the distance).
# - Tangent space: LOW rendered with the baked normal map against HIGH
#   rendered itself (PSNR), better than LOW rendered plain by a margin.
# Figures are printed; TRANSFER_SHEETS=DIR also keeps the contact sheets.
# Under the sanitizers (MESHTEX_SANITIZED=1) only spot at 1024 texels runs.
source "$(dirname "$0")/lib/common.bash"
DATA=${MESHTEX_SHARED_DATA:-$MESHTEX_SOURCE/../shared/data}
[ -d "$DATA/meshes" ] || { echo "skip: $DATA/meshes is absent"; exit 0; }

# The noise height map's field, in LOW's normalised box; 0 to 1.
NOISE='clamp(0.5 + 0.5 * fbm(p * 10, 4), 0, 1)'
# Bounds asserted, from the figures measured (see the report of issue 16):
# round trip within 0.1% of the diagonal (measured: spot 0.060% at 1024
# texels and 0.022% at 2048, bunny 0.033% and 0.017%) and at least 5 times
# under LOW's own distance (measured 8.3 to 29); renders with the map at
# least 30 dB and 3 dB above LOW rendered plain (measured: spot 40.0 dB
# against 34.4, bunny 37.3 against 32.3).
ROUND_TRIP_BOUND=0.001 ROUND_TRIP_GAIN=5 PSNR_FLOOR=30 PSNR_GAIN=3

box_of() {  # box_of MESH: "minx miny minz maxx maxy maxz" from meshtex-info
  meshtex-info "$1" | awk '/^bounds min/ {a = $3 " " $4 " " $5} /^bounds max/ {b = $3 " " $4 " " $5} END {print a, b}'
}
vertex_bound() { python3 "$HERE/vertex_distance.py" "$1" "$2"; }
hausdorff() {  # hausdorff A B: "distance achieved-error" from meshtex-diff (which exits 1 on the UVs)
  meshtex-diff -q "$1" "$2" --report hd.json >/dev/null; [ $? -le 1 ] &&
    json_get hd.json 'd["diff"]["hausdorff"], d["diff"]["achieved_error"]'
}
psnr() { meshtex-diff -q "$1" "$2" --fail 1 --report ps.json >/dev/null; json_get ps.json 'd["diff"]["psnr"]'; }
within() { python3 -c "import sys; sys.exit(0 if $1 else 1)"; }

accuracy() {
  local name=$1 mesh=$2 levels=$3
  [ -f "$mesh" ] || { echo "skip: $mesh is absent"; return; }
  mkdir -p "$name" && cd "$name" || return
  local start=$SECONDS
  # LOW: a fresh atlas; its smooth normals written out (a displacement by
  # 0), so that the round trip can move along exactly the normals the bake
  # measured along (LOW's corner normals, interpolated).
  meshtex-atlas -q --replace "$mesh" -o atlas.obj &&
    meshtex-displace -q --height "$SAMPLES/bumps.png" --scale 0 atlas.obj -o low.obj || { fail "$name: LOW"; cd ..; return; }
  local diagonal; diagonal=$(box_of low.obj | awk '{print sqrt(($4-$1)^2 + ($5-$2)^2 + ($6-$3)^2)}')
  local scale; scale=$(python3 -c "print($diagonal * 0.01)")
  meshtex-bake -q low.obj --texture "$NOISE" --space normalised --bits 16 --size 1024 -o noise.png &&
    meshtex-displace -q --levels "$levels" --scheme bilinear --height noise.png --scale "$scale" --midlevel 0.5 low.obj \
      --normals mesh -o high.obj &&
    meshtex-subdivide -q --levels "$levels" --scheme bilinear low.obj -o flat.obj || { fail "$name: HIGH"; cd ..; return; }
  local trivial; trivial=$(hausdorff high.obj flat.obj) || { fail "$name: LOW subdivided"; cd ..; return; }
  trivial=${trivial% *}
  echo "$name: diagonal $diagonal, displacement scale $scale, LOW subdivided to HIGH: $trivial"

  local size sizes=(1024 2048)
  [ "${MESHTEX_SANITIZED:-0}" = 1 ] && sizes=(1024)
  for size in "${sizes[@]}"; do
    meshtex-bake -q low.obj --from high.obj --map height --size $size -o height-$size.exr --report bake-$size.json &&
      meshtex-displace -q --levels "$levels" --scheme bilinear --scale 1 --midlevel 0 --normals mesh --height height-$size.exr \
        low.obj -o round-trip-$size.obj || { fail "$name: round trip at $size"; continue; }
    local measured; measured=$(hausdorff high.obj round-trip-$size.obj) || { fail "$name: round trip at $size"; continue; }
    local d=${measured% *} error=${measured#* } vertices; vertices=$(vertex_bound high.obj round-trip-$size.obj)
    local figures; figures=$(python3 -c "print(f'{$d:.3g} within {$error:.2g} ({$d / $diagonal:.3%} of the diagonal, {$d / $scale:.3g} of the scale, {$trivial / $d:.3g} times under LOW; matching vertices {$vertices:.3g})')")
    within "$d <= $ROUND_TRIP_BOUND * $diagonal and $d * $ROUND_TRIP_GAIN <= $trivial" &&
      pass "$name: round trip at $size: Hausdorff $figures" ||
      fail "$name: round trip at $size: Hausdorff $figures"
    within "$d <= $vertices + $error" && pass "$name: round trip at $size: within the matching vertices' bound" ||
      fail "$name: round trip at $size: Hausdorff $d over the matching vertices' bound $vertices"
  done

  # Renders framed alike: with --frame sphere meshtex-render frames the
  # bounding box, so both meshes get two specks at the corners of the box
  # holding both; --view fixes the direction (the detected front follows
  # the detail, which differs between the two).
  meshtex-bake -q low.obj --from high.obj --map normal --size 1024 --bits 16 -o normal.png || fail "$name: normal bake"
  local box; box=$(python3 -c "import sys; a, b = sys.argv[1].split(), sys.argv[2].split(); print(*[min(float(a[i]), float(b[i])) for i in range(3)], *[max(float(a[i]), float(b[i])) for i in range(3, 6)])" "$(box_of low.obj)" "$(box_of high.obj)")
  python3 "$HERE/anchor_box.py" low.obj low-anchored.obj $box &&
    python3 "$HERE/anchor_box.py" high.obj high-anchored.obj $box || fail "$name: anchors"
  # The renderer reads the map in the mesh's own tangents: LOW with the
  # MikkTSpace frames (those the bake used) as glTF TANGENT.
  meshtex-normalmap -q height-1024.exr --mesh low-anchored.obj --write-tangents low-tangents.glb -o unused.png ||
    fail "$name: tangents"
  local view=(--size 384 --samples 2 --frame sphere --view 30,20)
  meshtex-render -q high-anchored.obj "${view[@]}" -o render-high.png &&
    meshtex-render -q low-tangents.glb --normal-map normal.png "${view[@]}" -o render-mapped.png &&
    meshtex-render -q low-tangents.glb "${view[@]}" -o render-plain.png || fail "$name: renders"
  local mapped plain; mapped=$(psnr render-high.png render-mapped.png) plain=$(psnr render-high.png render-plain.png)
  within "$mapped >= $PSNR_FLOOR and $mapped >= $plain + $PSNR_GAIN" &&
    pass "$name: render with the baked normal map vs HIGH: $mapped dB, without it $plain dB" ||
    fail "$name: render with the baked normal map vs HIGH: $mapped dB (floor $PSNR_FLOOR), without it $plain dB"
  if [ -n "${TRANSFER_SHEETS:-}" ]; then
    oiiotool render-high.png render-mapped.png render-plain.png --mosaic 3x1 -o "$TRANSFER_SHEETS/transfer-sheet-$name.png" ||
      fail "$name: contact sheet"
  fi
  echo "$name: $((SECONDS - start)) s"
  cd ..
}

HERE="$MESHTEX_SOURCE/tests/e2e/lib"
accuracy spot "$DATA/meshes/spot_triangulated.obj" 2
[ "${MESHTEX_SANITIZED:-0}" = 1 ] && echo "bunny: skipped under the sanitizers (MESHTEX_SANITIZED)" ||
  accuracy bunny "$DATA/meshes/bunny.obj" 1
finish
