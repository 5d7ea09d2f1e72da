// Texel scanning (texel_scan.h): each rule's set-up of a triangle. TopLeft
// is Pineda's half-space test in integer fixed point with the top-left rule
// of the D3D11 functional spec; StrictInside the canonical-order double edge
// functions of the overlap tests.
#include <meshtex/texel_scan.h>

#include <cassert>
#include <utility>

namespace meshtex::texel_scan_detail {

namespace {

constexpr double kSubTexel = 1 << kSubTexelBits;

Fixed snap(Vec2 p) { return {std::llround(p.x * kSubTexel), std::llround(p.y * kSubTexel)}; }

// With y down and the triangle wound so that E_01(p2) > 0, a centre on a
// top or left edge is inside, one on any other edge is not.
bool top_left(Fixed i, Fixed j) { return j.y - i.y < 0 || (j.y == i.y && j.x - i.x > 0); }

// A Repeat scan's bounding box in tiles, compared in double so that a NaN fails it.
bool few_tiles(double xmin, double xmax, double ymin, double ymax, const TexelScan& scan) {
    return scan.wrap != TexelWrap::Repeat ||
           (xmax - xmin <= kRepeatTiles * scan.width && ymax - ymin <= kRepeatTiles * scan.height);
}

Triangle top_left_triangle(const Vec2 p[3], const TexelScan& scan) {
    Triangle t;
    for (int k = 0; k < 3; ++k)
        if (!(std::abs(p[k].x) < kTopLeftLimit && std::abs(p[k].y) < kTopLeftLimit)) {
            t.result = TexelScanResult::Unscannable;
            return t;
        }
    if (!few_tiles(std::min({p[0].x, p[1].x, p[2].x}), std::max({p[0].x, p[1].x, p[2].x}),
                   std::min({p[0].y, p[1].y, p[2].y}), std::max({p[0].y, p[1].y, p[2].y}), scan)) {
        t.result = TexelScanResult::Unscannable;
        return t;
    }
    Fixed* v = t.v;
    for (int k = 0; k < 3; ++k) v[k] = snap(p[k]);
    // Corners before any swap; exact: the snapped values are small integers over a power of two.
    for (int k = 0; k < 3; ++k)
        t.corner[k] = {double(v[k].x - (1 << (kSubTexelBits - 1))) / kSubTexel,
                       double(v[k].y - (1 << (kSubTexelBits - 1))) / kSubTexel};
    int64_t area = edge_value(v[0], v[1], v[2]);
    if (area < 0) std::swap(v[1], v[2]), area = -area;
    if (area == 0) return t;
    // Non-top-left edges need E > 0, i.e. E - 1 >= 0 in integers.
    t.bias[0] = top_left(v[1], v[2]) ? 0 : -1;
    t.bias[1] = top_left(v[2], v[0]) ? 0 : -1;
    t.bias[2] = top_left(v[0], v[1]) ? 0 : -1;
    t.result = TexelScanResult::Scanned;
    return t;
}

EdgeFunction edge_function(Point from, Point to, double orientation) {
    bool swap = to.x < from.x || (to.x == from.x && to.y < from.y);
    if (swap) std::swap(from, to), orientation = -orientation;
    return {from, to.x - from.x, to.y - from.y, orientation};
}

Triangle strict_inside_triangle(const Vec2 p[3], const TexelScan& scan) {
    Triangle t;
    Point* q = t.corner;
    for (int k = 0; k < 3; ++k) q[k] = {p[k].x - 0.5, p[k].y - 0.5};
    const double det = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[1].y - q[0].y) * (q[2].x - q[0].x);
    if (det == 0) return t;   // no centre is strictly inside
    const double xmin = std::min({q[0].x, q[1].x, q[2].x}), xmax = std::max({q[0].x, q[1].x, q[2].x});
    const double ymin = std::min({q[0].y, q[1].y, q[2].y}), ymax = std::max({q[0].y, q[1].y, q[2].y});
    // Per corner, as std::min and std::max may drop a NaN; a NaN det comes
    // from a corner that is not finite, so this catches it too.
    bool within = few_tiles(xmin, xmax, ymin, ymax, scan);
    for (int k = 0; k < 3; ++k)
        within = within && std::abs(q[k].x) < kStrictInsideLimit && std::abs(q[k].y) < kStrictInsideLimit;
    if (!within) {
        t.result = TexelScanResult::Unscannable;
        return t;
    }
    const double orientation = det > 0 ? 1 : -1;
    t.edge[0] = edge_function(q[0], q[1], orientation);
    t.edge[1] = edge_function(q[1], q[2], orientation);
    t.edge[2] = edge_function(q[2], q[0], orientation);
    t.result = TexelScanResult::Scanned;
    return t;
}

}  // namespace

Triangle set_up(const Vec2 p[3], const TexelScan& scan) {
    assert(scan.width >= 1 && scan.height >= 1);
    return scan.rule == EdgeRule::TopLeft ? top_left_triangle(p, scan) : strict_inside_triangle(p, scan);
}

}  // namespace meshtex::texel_scan_detail
