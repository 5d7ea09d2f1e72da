// Scanning a triangle's texel centres with exact, edge-consistent
// predicates, into any grid. Internal to the uv module, shared by the overlap
// metric and meshtex-check's overlap rule.
//
// Grid needs: uint32_t resolution() (texels per tile side); bool
// row_full(uint32_t row) (nothing left to learn in that row);
// cover_span(uint32_t row, int64_t first, int64_t length) (unwrapped columns,
// the grid wraps them); saturate() (the triangle repeats so often that it
// covers every texel more than once).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace meshtex::uv {

// Texel coordinates: texel i's centre is at x = i (x = u * R - 0.5).
struct Point {
    double x, y;
};


// sign * cross(b - a, p - a) with a < b lexicographically: the two triangles
// beside an edge evaluate the same products in the same order, so a point
// can be strictly inside at most one of them. Along a row the rounded value
// is monotone in x, so each edge's inside set of a row is a half-line.
struct EdgeFunction {
    Point a;
    double dx, dy, sign;
    double operator()(double x, double y) const { return sign * (dx * (y - a.y) - dy * (x - a.x)); }
};

inline EdgeFunction edge_function(Point from, Point to, double orientation) {
    bool swap = to.x < from.x || (to.x == from.x && to.y < from.y);
    if (swap) std::swap(from, to), orientation = -orientation;
    return {from, to.x - from.x, to.y - from.y, orientation};
}

// Beyond this a texture repeats so often on one triangle that scanning it is
// not worth it; far beyond double's integers, texel indices lose meaning.
constexpr double kMaxTiles = 256;
constexpr double kMaxTexel = 0x1p50;

template <class Grid>
void scan_triangle(const Point p[3], Grid& grid) {
    const double det = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
    if (det == 0) return;   // no centre is strictly inside
    const double r = grid.resolution();
    const double xmin = std::min({p[0].x, p[1].x, p[2].x}), xmax = std::max({p[0].x, p[1].x, p[2].x});
    const double ymin = std::min({p[0].y, p[1].y, p[2].y}), ymax = std::max({p[0].y, p[1].y, p[2].y});
    if (!(xmax - xmin <= kMaxTiles * r && ymax - ymin <= kMaxTiles * r && std::abs(xmin) < kMaxTexel &&
          std::abs(xmax) < kMaxTexel && std::abs(ymin) < kMaxTexel && std::abs(ymax) < kMaxTexel)) {
        grid.saturate();   // also catches a NaN det
        return;
    }
    const double orientation = det > 0 ? 1 : -1;
    const EdgeFunction edges[3] = {edge_function(p[0], p[1], orientation), edge_function(p[1], p[2], orientation),
                                   edge_function(p[2], p[0], orientation)};
    auto inside = [&](int64_t i, double y) {
        double x = double(i);
        return edges[0](x, y) > 0 && edges[1](x, y) > 0 && edges[2](x, y) > 0;
    };
    const int64_t i_first = int64_t(std::ceil(xmin)), i_last = int64_t(std::floor(xmax));
    const int64_t j_first = int64_t(std::ceil(ymin)), j_last = int64_t(std::floor(ymax));
    if (i_first > i_last || j_first > j_last) return;   // no centre in the box: most triangles of a dense mesh
    const int64_t rows = int64_t(r);
    for (int64_t j = j_first; j <= j_last; ++j) {
        uint32_t row = uint32_t(((j % rows) + rows) % rows);
        if (grid.row_full(row)) continue;
        const double y = double(j);
        // The row's section from the edges it crosses; only a guess for the
        // exact predicates, which then move each end by a step or two.
        double left = HUGE_VAL, right = -HUGE_VAL;
        for (int k = 0; k < 3; ++k) {
            Point a = p[k], b = p[(k + 1) % 3];
            if (a.y == b.y || y < std::min(a.y, b.y) || y > std::max(a.y, b.y)) continue;
            double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            left = std::min(left, x), right = std::max(right, x);
        }
        if (left > right) continue;
        int64_t i0 = std::max(i_first, int64_t(std::floor(left)) - 1);
        int64_t i1 = std::min(i_last, int64_t(std::ceil(right)) + 1);
        while (i0 <= i1 && !inside(i0, y)) ++i0;
        while (i1 >= i0 && !inside(i1, y)) --i1;
        if (i0 <= i1) grid.cover_span(row, i0, i1 - i0 + 1);
    }
}

}  // namespace meshtex::uv
