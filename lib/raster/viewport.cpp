// Viewport transform and outcodes (one bit per clip and guard-band plane):
// NDC y up to a y-down screen, round-to-nearest snapping to 1/256 px as
// D3D11 (8 sub-pixel bits) and llvmpipe (FIXED_ORDER 8) do.
#include "viewport.h"

#include <cmath>

namespace meshtex::raster::detail {

uint16_t outcode(const ClipPosition& p, const Viewport& viewport) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w))) return kNotFinite;
    uint16_t code = 0;
    if (p.x < -p.w) code |= kOutLeft;
    if (p.x > p.w) code |= kOutRight;
    if (p.y < -p.w) code |= kOutBottom;
    if (p.y > p.w) code |= kOutTop;
    if (p.w < viewport.near_w) code |= kOutNear;
    // The same half-spaces the clipper uses (homogeneous_clip.cpp), so a
    // vertex passed unclipped is one the clipper would keep.
    if (p.x + viewport.guard_x * p.w < 0) code |= kGuardLeft;
    if (viewport.guard_x * p.w - p.x < 0) code |= kGuardRight;
    if (p.y + viewport.guard_y * p.w < 0) code |= kGuardBottom;
    if (viewport.guard_y * p.w - p.y < 0) code |= kGuardTop;
    return code;
}

ScreenVertex project(const ClipPosition& p, const Viewport& viewport) {
    double q = 1 / p.w;
    double x = (p.x * q + 1) * (0.5 * viewport.width), y = (1 - p.y * q) * (0.5 * viewport.height);
    return {int32_t(std::llround(x * kSubPixel)), int32_t(std::llround(y * kSubPixel))};
}

}  // namespace meshtex::raster::detail
