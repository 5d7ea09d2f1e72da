// Internal: the map from texel space to the surface that the solid bake
// samples through. Each triangle's UV-to-surface map is affine; a point past
// one of its edges continues onto the triangle across that edge: through
// that triangle's own map where the two share the edge in UV too, folded
// about the shared 3D edge into its plane where a UV seam separates them.
#pragma once

#include <meshtex/raster.h>

#include <vector>

namespace meshtex::bake {

struct SurfaceTriangle {
    Vec2 t[3];            // corners in texel space
    Vec3 p[3];            // corners on the surface
    Vec2 db1, db2;        // gradients of the barycentric weights b1, b2 in texel space
    double footprint = 0; // max(|dP/dx|, |dP/dy|): surface step per texel
    bool valid = false;   // false when the triangle has no UV area
};

class SurfaceMap {
public:
    // `mesh` must be a triangle mesh with UVs. Cost: O(corners log corners).
    // `fold`: whether points past a UV seam fold onto the neighbour (else the
    // triangle's plane extends past the seam as at a boundary).
    SurfaceMap(const Mesh& mesh, int width, int height, bool fold);

    const std::vector<raster::TexelTriangle>& texel_triangles() const { return texel_triangles_; }
    const SurfaceTriangle& triangle(uint32_t id) const { return triangles_[id]; }

    // The surface point for texel-space point q, starting from triangle
    // `id` (valid). Sets `folded` when the point was folded across a seam.
    Vec3 point(Vec2 q, uint32_t id, bool& folded) const;

    // Where the walk from triangle `id` towards q ends: a triangle, and the
    // seam edge to fold across (-1: its plane, extended if need be).
    // Applying one continuation to every sample of a gutter texel keeps the
    // texel's samples on one smooth piece, so the texel is a clean mean and
    // not an average over the jumps between different triangles' planes.
    struct Continuation {
        uint32_t triangle = 0;
        int fold_edge = -1;
    };
    Continuation continuation(Vec2 q, uint32_t id) const;
    Vec3 point(Vec2 q, const Continuation& c) const;
    // The barycentric weights of q on the plane of triangle `id` (outside
    // [0, 1] past its edges): where an extended continuation lies, for
    // interpolating the triangle's other attributes there.
    void weights(Vec2 q, uint32_t id, double b[3]) const;

private:
    static constexpr uint32_t kNone = UINT32_MAX;
    struct Across {
        uint32_t triangle = kNone;   // the neighbour across the edge opposite corner k
        uint8_t corner = 0;          // its corner opposite the shared edge
        bool uv_shared = false;      // the edge has the same UVs on both sides
    };
    Vec3 fold(Vec3 q, uint32_t id, int k) const;

    std::vector<raster::TexelTriangle> texel_triangles_;
    std::vector<SurfaceTriangle> triangles_;
    std::vector<Across> across_;   // 3 per triangle
    bool fold_ = true;
};

// For every texel, the index (y * width + x) of the nearest seed texel at
// most `rings` rings away (8-connected growth, Euclidean distance between
// centres decides, the smaller index on ties), or UINT32_MAX. Seeds are the
// texels whose centre a triangle holds; with `conservative`, also those a
// triangle only overlaps. Seeds name themselves. Ring r reads only rings
// < r, so the result does not depend on visiting order. Cost: O(texels +
// rings * frontier * 8).
std::vector<uint32_t> nearest_covered(const raster::TexelCoverage& coverage, int rings, bool conservative = true);

}  // namespace meshtex::bake
