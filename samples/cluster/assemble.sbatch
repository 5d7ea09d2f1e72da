#!/usr/bin/env bash
# Joins the tiles of samples/cluster/tiled-bake.sbatch into one map, after
# every tile task succeeded (submit-tiled-bake submits it with
# --dependency=afterok on the tile array). The tiles are named in order,
# 0 to TILE_COUNT - 1, each with its report, from which meshtex-assemble
# checks that they are the bands of one bake and sums their figures.
#SBATCH --job-name=meshtex-assemble
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${MESHTEX_BIN:?}" "${MESHTEX_SHARED:?}" "${TILE_TEXTURE:?}" "${TILE_COUNT:?}"
cd "$MESHTEX_SHARED"
tiles=() reports=()
for ((i = 0; i < TILE_COUNT; i++)); do
  tiles+=("tiles/$TILE_TEXTURE.tile-$i.png")
  reports+=(--tile-report "tiles/$TILE_TEXTURE.tile-$i.json")
done
exec "$MESHTEX_BIN/meshtex-assemble" -q "${tiles[@]}" -o "$TILE_TEXTURE.png" --report "$TILE_TEXTURE.json" \
  "${reports[@]}"
