// The raster overlap test of a UV layout. Internal to the uv module (used by
// the distortion metrics).
#pragma once

#include <meshtex/core.h>

namespace meshtex::uv {

struct OverlapTexelCounts {
    size_t covered = 0;      // texels whose centre is strictly inside at least one triangle
    size_t overlapped = 0;   // ... inside at least two
};

// Rasterizes every fan triangle of every face over one UV tile of
// resolution x resolution texels with repeat wrapping: texel (i, j) has its
// centre at ((i + 0.5) / R, (j + 0.5) / R) and also stands for every copy of
// it shifted by whole tiles, so a triangle across u = 1 covers texels at
// both edges, and one larger than a tile covers some texels more than once
// (the texture repeats on it, which counts as overlap).
//
// A centre counts only strictly inside a triangle (EdgeRule::StrictInside
// of meshtex/texel_scan.h): each edge's function is evaluated with its ends
// in a canonical order, so the two triangles beside a shared edge compute the
// same number with opposite signs and a centre on the edge is inside
// neither. A triangle whose UV bounding box is wider than
// 256 tiles (or not finite) is taken to cover every texel twice rather than
// scanned. Cost O(triangles + covered texels), about 1 byte per texel; the
// result does not depend on the thread count. The mesh must pass
// find_mesh_defect(), have UVs, and resolution must be in [1, 16384].
OverlapTexelCounts measure_overlap(const Mesh& mesh, int resolution);

}  // namespace meshtex::uv
