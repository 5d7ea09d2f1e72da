// Internal: Sutherland-Hodgman clipping of one triangle in homogeneous clip
// space, before the perspective divide.
#pragma once

#include "viewport.h"

namespace meshtex::raster::detail {

// Near plane + 4 guard-band planes. A convex polygon gains at most one vertex
// per plane, but rounding can classify nearly collinear vertices in any
// pattern: n vertices with k inside give k + transitions <= 1.5 n, so the
// bound over five planes is 3 -> 4 -> 6 -> 9 -> 13 -> 19.
inline constexpr int kMaxClipVertices = 19;

// Clips the triangle against w >= near_w and then the guard band (left,
// right, bottom, top), always in that order; writes the convex polygon left
// (0 or 3 or more vertices, same winding) to `out` and returns its size.
int clip_triangle(const ClipPosition (&triangle)[3], const Viewport& viewport, ClipPosition (&out)[kMaxClipVertices]);

}  // namespace meshtex::raster::detail
