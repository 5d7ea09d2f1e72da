# Files meshtex writes, read by another program: assimp (Debian's
# assimp-utils) reads each PLY (binary and ASCII), OBJ, STL and OFF with the
# vertex and face counts the file should give it, and, for PLY and OBJ, the
# UV and normal of every corner that meshtex wrote (assimp exports what it
# read as OBJ; both OBJs are compared corner by corner in Python, with no
# meshtex reader involved). Meshes: the sample cube (quads, a cross unwrap,
# hard normals) and a sphere-mapped subdivided cube (UV seam and poles),
# plus the sphere-mapped bunny where the shared data is present.
# Also: the default PLY reads back into meshtex exactly, with the vertices
# it had, and --ply-face-uvs still writes texcoord lists that meshtex reads.
source "$(dirname "$0")/lib/common.bash"
command -v assimp >/dev/null || { echo "assimp not installed (assimp-utils): skipped"; exit 77; }

corners_py="$MESHTEX_SOURCE/tests/e2e/lib/obj_corners.py"

assimp_count() {  # assimp_count FILE Vertices|Faces: what assimp read, without post-processing
  assimp info "$1" -r 2>/dev/null | awk -v key="$2:" '$1 == key {print $2}'
}
info_count() {  # info_count FILE KEY: meshtex-info's count
  meshtex-info --json "$1" | python3 -c "import json,sys; print(json.load(sys.stdin)['counts']['$2'])"
}

# The meshes.
cp "$SAMPLES/cube.obj" cube.obj
meshtex-subdivide -q --levels 2 cube.obj -o smooth.om &&
  meshtex-uv -q --map sphere --replace smooth.om -o sphere.obj || fail "making the sphere-mapped cube"
meshes="cube sphere"
bunny="${MESHTEX_SHARED_DATA:-}/meshes/bunny.obj"
if [ -f "$bunny" ]; then
  meshtex-uv -q --map sphere "$bunny" -o bunny.obj && meshes="$meshes bunny" || fail "mapping the bunny"
else
  echo "shared data absent ($bunny): bunny skipped"
fi

for mesh in $meshes; do
  meshtex-convert -q $mesh.obj -o ref.obj   # the corners as meshtex writes them, and the reference
  faces=$(info_count ref.obj faces) corners=$(info_count ref.obj corners) triangles=$((corners - 2 * faces))
  normals=$([ "$(grep -c '^vn ' ref.obj)" -gt 0 ] && echo normals)
  split=$(python3 "$corners_py" combos ref.obj)

  # PLY, binary and ASCII: one vertex per distinct (vertex, UV, normal), polygons kept.
  for form in binary ascii; do
    meshtex-convert -q $([ $form = ascii ] && echo --ascii) $mesh.obj -o $mesh.$form.ply || fail "$mesh: writing $form PLY"
    grep -aq "^element vertex $split\$" $mesh.$form.ply || fail "$mesh $form PLY: want $split vertices: $(grep -a '^element vertex' $mesh.$form.ply)"
    got="$(assimp_count $mesh.$form.ply Vertices) $(assimp_count $mesh.$form.ply Faces)"
    [ "$got" = "$split $faces" ] && pass "$mesh $form PLY: assimp reads $split vertices, $faces faces" ||
      fail "$mesh $form PLY: assimp reads vertices and faces '$got', want '$split $faces'"
    assimp export $mesh.$form.ply $mesh.$form.assimp.obj >/dev/null 2>&1 &&
      python3 "$corners_py" ref.obj $mesh.$form.assimp.obj 1e-6 $normals > cmp.txt &&
      pass "$mesh $form PLY: assimp's UVs${normals:+ and normals} per corner: $(cat cmp.txt)" ||
      fail "$mesh $form PLY: assimp's corners: $(cat cmp.txt)"
  done

  # OBJ: assimp gives every corner its own vertex.
  got="$(assimp_count ref.obj Vertices) $(assimp_count ref.obj Faces)"
  [ "$got" = "$corners $faces" ] && pass "$mesh OBJ: assimp reads $corners vertices, $faces faces" ||
    fail "$mesh OBJ: assimp reads '$got', want '$corners $faces'"
  assimp export ref.obj $mesh.obj.assimp.obj >/dev/null 2>&1 &&
    python3 "$corners_py" ref.obj $mesh.obj.assimp.obj 1e-6 $normals > cmp.txt &&
    pass "$mesh OBJ: assimp's UVs${normals:+ and normals} per corner: $(cat cmp.txt)" ||
    fail "$mesh OBJ: assimp's corners: $(cat cmp.txt)"

  # STL (triangles, three vertices each) and OFF (positions, polygons).
  meshtex-convert -q $mesh.obj -o $mesh.stl 2>/dev/null && meshtex-convert -q $mesh.obj -o $mesh.off 2>/dev/null ||
    fail "$mesh: writing STL and OFF"
  vertices=$(info_count ref.obj vertices)
  for pair in "stl:$((3 * triangles)) $triangles" "off:$vertices $faces"; do
    format=${pair%%:*} want=${pair#*:}
    got="$(assimp_count $mesh.$format Vertices) $(assimp_count $mesh.$format Faces)"
    [ "$got" = "$want" ] && pass "$mesh ${format^^}: assimp reads $want (vertices, faces)" ||
      fail "$mesh ${format^^}: assimp reads '$got', want '$want'"
  done

  # meshtex reads its PLY back with the vertices it had and every corner exact.
  for form in binary ascii; do
    meshtex-convert -q $mesh.$form.ply -o back.obj
    [ "$(info_count back.obj vertices)" = "$vertices" ] || fail "$mesh $form PLY read back with $(info_count back.obj vertices) vertices, want $vertices"
    python3 "$corners_py" ref.obj back.obj 0 $normals > cmp.txt && pass "$mesh $form PLY round trip: $(cat cmp.txt)" ||
      fail "$mesh $form PLY round trip: $(cat cmp.txt)"
  done
done

# --ply-face-uvs: MeshLab's per-face texcoord lists, no vertex UVs, read back exactly.
meshtex-convert -q --ply-face-uvs sphere.obj -o faceuv.ply && meshtex-convert -q sphere.obj -o ref.obj
grep -aq "^property list uchar double texcoord$" faceuv.ply && ! grep -aq "^property double s$" faceuv.ply &&
  pass "--ply-face-uvs writes texcoord lists" || fail "--ply-face-uvs header: $(grep -a property faceuv.ply)"
meshtex-convert -q faceuv.ply -o back.obj && python3 "$corners_py" ref.obj back.obj 0 > cmp.txt &&
  pass "--ply-face-uvs round trip: $(cat cmp.txt)" || fail "--ply-face-uvs round trip: $(cat cmp.txt)"
meshtex-uv -q --map sphere --replace --ply-face-uvs smooth.om -o uv.ply && grep -aq "texcoord" uv.ply &&
  pass "meshtex-uv --ply-face-uvs" || fail "meshtex-uv --ply-face-uvs"
# Both forms, cut short or followed by garbage, are rejected with exit 3.
for file in faceuv.ply sphere.binary.ply; do
  size=$(stat -c %s $file)
  head -c $((size - 7)) $file > cut.ply
  { head -c $((size / 2)) $file; head -c 1000 /dev/zero | tr '\0' '\377'; } > garbage.ply   # NaNs, long lists
  for bad in cut.ply garbage.ply; do
    meshtex-info $bad > /dev/null 2> err.txt; status=$?
    [ $status = 3 ] && [ "$(wc -l < err.txt)" = 1 ] || fail "$file as $bad: exit $status: $(head -c 300 err.txt)"
  done
done
pass "truncated and garbage PLY: exit 3"
finish
