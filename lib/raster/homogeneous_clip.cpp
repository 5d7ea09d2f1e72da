// Homogeneous clipping (Blinn and Newell 1978; Giesen, "A trip through the
// graphics pipeline", part 5): only the near plane is needed for a correct
// divide, the guard-band planes only keep snapped coordinates inside the
// int64 budget, so nearly every triangle that leaves the viewport sideways is
// drawn unclipped. Crack-free by construction:
//  - vertices inside a plane are copied, never recomputed, so in-frustum
//    vertices stay bit-exact;
//  - the crossing point of an edge is always interpolated from its inside
//    vertex towards its outside vertex, so edge AB of one triangle and edge
//    BA of its neighbour produce the same bits;
//  - the planes come in one fixed order.
#include "homogeneous_clip.h"

namespace meshtex::raster::detail {

namespace {

// A plane a x + b y + c w + d >= 0 (inside).
struct ClipPlane {
    double a, b, c, d;
    double distance(const ClipPosition& p) const { return a * p.x + b * p.y + c * p.w + d; }
};

ClipPosition lerp(const ClipPosition& from, const ClipPosition& to, double t) {
    auto mix = [t](double u, double v) { return u + (v - u) * t; };
    return {mix(from.x, to.x), mix(from.y, to.y), mix(from.z, to.z), mix(from.w, to.w)};
}

int clip_polygon(const ClipPosition* in, int n, const ClipPlane& plane, ClipPosition* out) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
        const ClipPosition &a = in[i], &b = in[(i + 1) % n];
        double da = plane.distance(a), db = plane.distance(b);
        bool a_in = da >= 0, b_in = db >= 0;
        if (a_in) out[m++] = a;
        if (a_in == b_in) continue;
        // From the inside vertex towards the outside one, whichever way the
        // polygon walks the edge.
        out[m++] = a_in ? lerp(a, b, da / (da - db)) : lerp(b, a, db / (db - da));
    }
    return m;
}

}  // namespace

int clip_triangle(const ClipPosition (&triangle)[3], const Viewport& viewport, ClipPosition (&out)[kMaxClipVertices]) {
    const ClipPlane planes[] = {
        {0, 0, 1, -viewport.near_w},            // w >= near_w
        {1, 0, viewport.guard_x, 0},            // x >= -g w
        {-1, 0, viewport.guard_x, 0},           // x <= g w
        {0, 1, viewport.guard_y, 0},            // y >= -g w
        {0, -1, viewport.guard_y, 0},           // y <= g w
    };
    ClipPosition buffer[kMaxClipVertices];
    ClipPosition* src = out;
    ClipPosition* dst = buffer;
    int n = 3;
    for (int i = 0; i < 3; ++i) out[i] = triangle[i];
    for (const ClipPlane& plane : planes) {
        n = clip_polygon(src, n, plane, dst);
        std::swap(src, dst);
        if (n < 3) return 0;
    }
    if (src != out)
        for (int i = 0; i < n; ++i) out[i] = src[i];
    return n;
}

}  // namespace meshtex::raster::detail
