// meshtex raster: triangles onto a texel grid, the core the bakers share
// (reference: shared/reference/raster.md, "UV-space baking with the same
// core"). Texel space has x to the right and y down, texel (i, j) covering
// [i, i+1) x [j, j+1) with its centre at (i + 0.5, j + 0.5), the DESIGN.md
// convention (u = (i + 0.5) / W, v = 1 - (j + 0.5) / H).
#pragma once

#include <meshtex/core.h>

#include <cstdint>
#include <vector>

namespace meshtex::raster {

inline constexpr uint32_t kNoTriangle = UINT32_MAX;

struct TexelTriangle {
    Vec2 p[3];
};

// UV (origin bottom left, v up) to the texel space of a W x H image.
inline Vec2 uv_to_texel(Vec2 uv, int width, int height) { return {uv.x * width, (1 - uv.y) * height}; }

enum class Coverage : uint8_t {
    None,
    Centre,         // the texel centre lies in the triangle
    Conservative,   // the triangle overlaps the texel, but no triangle holds its centre
};

struct TexelSample {
    uint32_t triangle = kNoTriangle;
    float b1 = 0, b2 = 0;   // barycentric weights of corners 1 and 2 at the sample point
    Coverage coverage = Coverage::None;
};

struct TexelCoverage {
    int width = 0, height = 0;
    std::vector<TexelSample> texels;   // row-major, y down
    // Texel centres inside more than one triangle (overlapping UV islands);
    // the smallest triangle id keeps them.
    size_t overlapping_centres = 0;
    size_t degenerate_triangles = 0;   // zero area once snapped: they cover no centre

    const TexelSample& at(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
};

// Assigns texels to triangles in two passes.
//   Centre pass: a texel whose centre lies inside a triangle belongs to it.
//   Vertices are snapped to 1/256 texel and edge functions evaluated exactly
//   in 64-bit integers with the top-left rule, so a centre on an edge two
//   triangles share goes to exactly one of them, whichever way they wind
//   (mirrored islands included): no gaps and no double writes.
//   Conservative pass (if asked): a texel some triangle overlaps but whose
//   centre none holds goes to the triangle overlapping its square most (the
//   smallest id on ties), sampled at the centroid of that overlap, so thin
//   triangles smaller than a texel still own texels and barycentrics never
//   extrapolate.
// Triangles outside the grid are clipped to it. Cost: O(texels in the
// triangles' bounding boxes).
TexelCoverage rasterize(const std::vector<TexelTriangle>& triangles, int width, int height,
                        bool conservative = true);

// Fills up to `texels` rings of empty texels around the filled ones: each
// pass gives every empty texel with a filled 8-neighbour the mean of those
// neighbours (from the previous pass), so bilinear and mipmapped sampling
// near an island's edge read island values, not the background.
// `filled` (row-major, one per texel) is updated. Deterministic.
void dilate(Image& image, std::vector<uint8_t>& filled, int texels);

}  // namespace meshtex::raster
