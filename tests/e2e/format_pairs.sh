# Conversions between every pair of formats keep what both can hold: the
# face and vertex counts always, UVs where both hold UVs, creases where both
# hold creases, and PLY splits vertices at normal seams. (Value-by-value round trips are in the io unit tests.)
source "$(dirname "$0")/lib/common.bash"
holds_uv() { case $1 in obj|ply|om|drc|gltf|glb) return 0;; *) return 1;; esac; }
holds_normals() { holds_uv "$1"; }
holds_polygons() { case $1 in obj|ply|off|om) return 0;; *) return 1;; esac; }
formats="obj ply off stl om drc gltf glb"
meshtex-info --json "$SAMPLES/cube.obj" > ref.json
for a in $formats; do
  for b in $formats; do
    meshtex-convert -q --draco-position-bits 0 --draco-uv-bits 0 "$SAMPLES/cube.obj" -o x.$a &&
      meshtex-convert -q --draco-position-bits 0 --draco-uv-bits 0 x.$a -o y.$b &&
      meshtex-info --json y.$b > y.json || { fail "$a -> $b: conversion failed"; continue; }
    # PLY holds one normal per vertex: the cube's hard edges split its
    # vertices, which stay split unless the last reader welds positions
    # (STL, DRC and glTF do).
    want=8
    if holds_normals $a && [ $b = ply ]; then want=24; fi
    if [ $a = ply ] && holds_polygons $b; then want=24; fi
    v=$(json_get y.json 'd["counts"]["vertices"]')
    [ "$v" = $want ] || fail "$a -> $b: $v vertices, want $want"
    if holds_polygons $a && holds_polygons $b; then want=6; else want=12; fi
    f=$(json_get y.json 'd["counts"]["faces"]')
    [ "$f" = $want ] || fail "$a -> $b: $f faces, want $want"
    if holds_uv $a && holds_uv $b; then
      area=$(json_get y.json 'round(d["uv"]["area"], 6)')
      [ "$area" = 0.375 ] || fail "$a -> $b: UV area $area, want 0.375"
      flipped=$(json_get y.json 'd["uv"]["flipped_faces"]')
      [ "$flipped" = 0 ] || fail "$a -> $b: $flipped flipped UV faces"
    fi
    box=$(json_get y.json 'd["bounds"]["min"] + d["bounds"]["max"]')
    [ "$box" = "[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]" ] || fail "$a -> $b: bounds $box"
  done
  pass "$a -> every format"
done
# Creases survive OBJ <-> OM.
meshtex-convert -q "$SAMPLES/cube.obj" -o c.om && meshtex-convert -q c.om -o c.obj
[ "$(grep -c '^t crease' c.obj)" = 4 ] && pass "creases through OM" || fail "creases through OM: $(grep -c '^t crease' c.obj)"
finish
