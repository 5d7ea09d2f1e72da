// Internal: the viewport transform with sub-pixel snapping, and the outcodes
// that decide whether a triangle is drawn directly, clipped or rejected.
#pragma once

#include <meshtex/raster.h>

namespace meshtex::raster::detail {

inline constexpr int kSubPixelBits = 8;   // D3D11_SUBPIXEL_FRACTIONAL_BIT_COUNT
inline constexpr int64_t kSubPixel = 1 << kSubPixelBits;

// Half-width of the guard band in pixels around the viewport's centre.
// Snapped coordinates then stay below 2^29, so edge-function products of
// coordinate differences (< 2^30 each) fit int64 with room to spare
// (Giesen, "Triangle rasterization in practice": 2p + 2 bits).
inline constexpr double kGuardBandPixels = 1 << 20;

enum Outcode : uint16_t {
    kOutLeft = 1 << 0,    // x < -w
    kOutRight = 1 << 1,   // x > w
    kOutBottom = 1 << 2,  // y < -w
    kOutTop = 1 << 3,     // y > w
    kOutNear = 1 << 4,    // w < near_w
    kGuardLeft = 1 << 5,  // x < -g w: beyond the guard band
    kGuardRight = 1 << 6,
    kGuardBottom = 1 << 7,
    kGuardTop = 1 << 8,
    kNotFinite = 1 << 9,
};
// All three vertices outside one of these planes: nothing to draw.
inline constexpr uint16_t kRejectPlanes = kOutLeft | kOutRight | kOutBottom | kOutTop | kOutNear | kNotFinite;
// Any vertex outside one of these planes: clip before the divide.
inline constexpr uint16_t kClipPlanes = kOutNear | kGuardLeft | kGuardRight | kGuardBottom | kGuardTop;

struct Viewport {
    int width = 0, height = 0;
    double near_w = 0;
    double guard_x = 0, guard_y = 0;   // the guard band in NDC: |x/w| <= guard_x

    Viewport(int w, int h, double near)
        : width(w), height(h), near_w(near), guard_x(kGuardBandPixels / (0.5 * w)),
          guard_y(kGuardBandPixels / (0.5 * h)) {}
};

uint16_t outcode(const ClipPosition& p, const Viewport& viewport);

// The one viewport transform and snapping every path uses, so a vertex
// shared by a clipped and an unclipped triangle lands on the same snapped
// point (crack-free clipping needs in-frustum vertices bit-exact).
// Precondition: w >= near_w and the point inside the guard band.
ScreenVertex project(const ClipPosition& p, const Viewport& viewport);

}  // namespace meshtex::raster::detail
