#!/usr/bin/env bash
# One tile of a solid-texture bake split into horizontal bands: task I of
# TILE_COUNT bakes rows [floor(I*H/COUNT), floor((I+1)*H/COUNT)) of the
# TILE_SIZE x TILE_SIZE map into $MESHTEX_SHARED/tiles/, with its --report
# and --depfile; assemble.sbatch then joins the tiles. Submitted by
# samples/cluster/submit-tiled-bake, which exports:
#
#   MESHTEX_BIN     the programs
#   MESHTEX_SHARED  the shared directory (tiles/, the assembled map)
#   TILE_MESH       the mesh with its atlas (on the shared filesystem)
#   TILE_TEXTURE    the solid texture (meshtex-bake --texture)
#   TILE_SIZE       the map's width and height in texels
#   TILE_COUNT      the number of tiles; with 1 the task bakes the whole map
#                   straight to its final name and there is nothing to join
#   TILE_FLAGS      more meshtex-bake flags, the same for every tile (for
#                   example --samples 1); word-split, may be empty
#
# Every output is written to a temporary file and renamed into place, so a
# cancelled tile leaves nothing behind and its rerun starts clean.
#SBATCH --job-name=meshtex-tile
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${MESHTEX_BIN:?}" "${MESHTEX_SHARED:?}" "${TILE_MESH:?}" "${TILE_TEXTURE:?}" "${TILE_SIZE:?}" "${TILE_COUNT:?}"
tile=${SLURM_ARRAY_TASK_ID:-0}
cd "$MESHTEX_SHARED"
if [ "$TILE_COUNT" -eq 1 ]; then
  exec "$MESHTEX_BIN/meshtex-bake" -q "$TILE_MESH" --texture "$TILE_TEXTURE" --size "$TILE_SIZE" ${TILE_FLAGS:-} \
    -o "$TILE_TEXTURE.png" --report "$TILE_TEXTURE.json" --depfile "$TILE_TEXTURE.png.d"
fi
name=tiles/$TILE_TEXTURE.tile-$tile
exec "$MESHTEX_BIN/meshtex-bake" -q "$TILE_MESH" --texture "$TILE_TEXTURE" --size "$TILE_SIZE" ${TILE_FLAGS:-} \
  --tile "$tile/$TILE_COUNT" -o "$name.png" --report "$name.json" --depfile "$name.png.d"
