// Internal: the shadow-catching ground of RenderOptions::ground, drawn after
// the mesh into the same frame.
#pragma once

#include "shadow_map.h"

#include <meshtex/raster.h>

#include <array>

namespace meshtex::render::detail {

// A square under the mesh, on the plane y = box.min.y, centred below the
// box and 40 half-diagonals wide (its edge beyond any shadow the light casts
// at elevations above ~3 degrees), wound counter-clockwise from above so
// that back-face culling hides it from below.
struct GroundPlane {
    std::array<Vec3, 4> corners;
    std::array<raster::ClipPosition, 4> clip;
    static constexpr std::array<uint32_t, 6> kIndices{0, 1, 2, 0, 2, 3};

    GroundPlane(const Box3& box, const Camera& camera);
};

// The ground's fragment shader: a shadow catcher. The colour already in the
// pixel (the background) is darkened where the mesh shadows the light,
// by `strength` times the unlit fraction, and left exactly as it was
// elsewhere, so the ground has no edge and no colour of its own.
struct GroundShading {
    const GroundPlane& plane;
    const ShadowMap& shadow;
    double strength = 0.6;

    void operator()(const raster::Fragment& f, float* out) const;
};

}  // namespace meshtex::render::detail
