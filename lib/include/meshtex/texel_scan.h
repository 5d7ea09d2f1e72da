// meshtex texel scanning: the texel centres a triangle holds, row by row, with
// exact, edge-consistent predicates. One scanner for the bakers' texel
// rasterizer (raster::rasterize), the UV overlap metric (uv) and
// meshtex-check's UV_OVERLAP rule: they differ only in the EdgeRule and
// TexelWrap they ask for and in the sink that takes the spans.
//
// Texel space as in docs/architecture.md: texel (i, j) covers [i, i + 1) x [j, j + 1)
// and has its centre at (i + 0.5, j + 0.5). Rows may count down from the
// top (images) or up from v = 0 (the overlap tests); "top" below means the
// smaller y.
#pragma once

#include <meshtex/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace meshtex {

// Whether a texel centre exactly on an edge or a vertex is inside.
enum class EdgeRule : uint8_t {
    // For bakers, which need every centre of a layout to go to exactly one
    // triangle. Vertices are snapped to 1/256 texel and edge functions
    // evaluated exactly in 64-bit integers (Pineda's half-space test); a
    // centre on an edge is inside only when the edge is a top edge
    // (horizontal, the triangle at larger y) or a left edge (the triangle at
    // larger x), so of the triangles sharing an edge or a vertex, whichever
    // way they wind (mirrored islands), exactly one holds a centre on it.
    TopLeft,
    // For overlap counting, where a centre on the seam between two faces must
    // not count twice. Edge functions in double, each evaluated with its ends
    // in a canonical (lexicographic) order, so the two triangles beside an
    // edge compute the same value with opposite signs; a centre counts only
    // strictly inside. Not snapped: a centre within rounding of an edge
    // (about 1e-16 of the coordinates) may be inside either of its two
    // triangles or neither, never both.
    StrictInside,
};

enum class TexelWrap : uint8_t {
    Clip,     // only the texels of [0, width) x [0, height) are visited
    // The grid is one tile of a repeating texture: texel (i, j) stands for
    // every (i + k width, j + l height), so a triangle across the tile's edge
    // covers texels at both sides and one larger than a tile covers some
    // texels more than once.
    Repeat,
};

struct TexelScan {
    int width = 0, height = 0;   // texels of the grid (of one tile with Repeat), both >= 1
    EdgeRule rule = EdgeRule::TopLeft;
    TexelWrap wrap = TexelWrap::Clip;
};

enum class TexelScanResult : uint8_t {
    Scanned,       // every centre it holds went to the sink (maybe none)
    Degenerate,    // zero area (TopLeft: once snapped): it holds no centre
    Unscannable,   // a coordinate NaN, infinite or past the limits below: nothing went to the sink
};

// Limits. TopLeft: |x|, |y| < 4e6 texels, so that the snapped edge
// functions stay exact in 64 bits. StrictInside: |x - 0.5|, |y - 0.5| < 2^50,
// so that texel indices stay exact in double. Repeat: also a bounding box at
// most 256 tiles wide and high; a texture repeats so often on a larger
// triangle that scanning it is not worth it, and the caller says what such a
// triangle means (the overlap metric: every texel covered twice).
inline constexpr double kTopLeftLimit = 4e6;
inline constexpr double kStrictInsideLimit = 0x1p50;
inline constexpr double kRepeatTiles = 256;

namespace texel_scan_detail {

// Centre space: the centre of texel (i, j) at the integer point (i, j).
struct Point {
    double x, y;
};

// StrictInside: sign * cross(b - a, p - a) with a < b lexicographically, so
// the two triangles beside an edge evaluate the same products in the same
// order. Along a row the rounded value is monotone in x, so each edge's
// inside set of a row is a half-line.
struct EdgeFunction {
    Point a;
    double dx, dy, sign;
    double operator()(double x, double y) const { return sign * (dx * (y - a.y) - dy * (x - a.x)); }
};

// TopLeft: a point in 1/256 texel (texel space, not centre space).
struct Fixed {
    int64_t x, y;
};
inline constexpr int kSubTexelBits = 8;

// E_ij(p) = (xj - xi)(py - yi) - (yj - yi)(px - xi): exact in 64 bits, as
// coordinates stay below 4e6 texels (2^30 in fixed point), so products of
// differences stay below 2^62.
inline int64_t edge_value(Fixed i, Fixed j, Fixed p) { return (j.x - i.x) * (p.y - i.y) - (j.y - i.y) * (p.x - i.x); }

// A triangle set up for one rule: its corners in centre space, which bound
// the rows and guess each row's span, and the rule's exact predicate.
struct Triangle {
    TexelScanResult result = TexelScanResult::Degenerate;
    Point corner[3];
    Fixed v[3];             // TopLeft: snapped, wound so that E_01(v2) > 0
    int64_t bias[3];        // TopLeft: -1 on an edge that is not top-left
    EdgeFunction edge[3];   // StrictInside

    bool inside(EdgeRule rule, int64_t i, int64_t j) const {
        if (rule == EdgeRule::TopLeft) {
            const Fixed c{i * (1 << kSubTexelBits) + (1 << (kSubTexelBits - 1)),
                          j * (1 << kSubTexelBits) + (1 << (kSubTexelBits - 1))};
            return ((edge_value(v[1], v[2], c) + bias[0]) | (edge_value(v[2], v[0], c) + bias[1]) |
                    (edge_value(v[0], v[1], c) + bias[2])) >= 0;
        }
        const double x = double(i), y = double(j);
        return edge[0](x, y) > 0 && edge[1](x, y) > 0 && edge[2](x, y) > 0;
    }
};

// Snapping or edge functions, the limits and the area (texel_scan.cpp).
Triangle set_up(const Vec2 p[3], const TexelScan& scan);

inline int wrap_index(int64_t i, int n) { return int(((i % n) + n) % n); }

}  // namespace texel_scan_detail

// Sends the texel centres that triangle `p` (texel space, either winding)
// holds under scan.rule to `sink`, row by row (in the order of unwrapped
// rows), each row as at most one span:
//   sink.cover_span(int row, int column, int64_t length)
// for texels (column, row) to (column + length - 1, row). With Clip the span
// lies inside the grid. With Repeat, row and column are wrapped into the
// tile and the span may run past its right edge (length may even exceed
// width): the sink wraps it. If the sink has `bool row_done(int row)`, a row
// for which it returns true is skipped, so the many copies of a repeating
// triangle cost nothing once the sink has learnt all it needs.
//
// TopLeft checks the limits, then the snapped area; StrictInside checks
// the area in double (exactly 0: Degenerate), then the limits. Cost per
// triangle: O(rows of its bounding box, clipped to the grid with Clip), a
// few predicate evaluations per row, and the sink's work; no allocation. As
// thread-safe as the sink. scan.width and scan.height must be >= 1.
template <class Sink>
TexelScanResult scan_texel_centres(const Vec2 p[3], const TexelScan& scan, Sink& sink) {
    using texel_scan_detail::Point;
    const texel_scan_detail::Triangle t = texel_scan_detail::set_up(p, scan);
    if (t.result != TexelScanResult::Scanned) return t.result;
    const Point* c = t.corner;
    const bool repeat = scan.wrap == TexelWrap::Repeat;
    int64_t i_first = int64_t(std::ceil(std::min({c[0].x, c[1].x, c[2].x})));
    int64_t i_last = int64_t(std::floor(std::max({c[0].x, c[1].x, c[2].x})));
    int64_t j_first = int64_t(std::ceil(std::min({c[0].y, c[1].y, c[2].y})));
    int64_t j_last = int64_t(std::floor(std::max({c[0].y, c[1].y, c[2].y})));
    if (!repeat) {
        i_first = std::max<int64_t>(i_first, 0), i_last = std::min<int64_t>(i_last, scan.width - 1);
        j_first = std::max<int64_t>(j_first, 0), j_last = std::min<int64_t>(j_last, scan.height - 1);
    }
    if (i_first > i_last || j_first > j_last) return TexelScanResult::Scanned;   // most triangles of a dense mesh
    for (int64_t j = j_first; j <= j_last; ++j) {
        const int row = repeat ? texel_scan_detail::wrap_index(j, scan.height) : int(j);
        if constexpr (requires { sink.row_done(row); })
            if (sink.row_done(row)) continue;
        const double y = double(j);
        // The row's section from the edges it crosses; only a guess for the
        // exact predicate, which then moves each end by a step or two.
        double left = HUGE_VAL, right = -HUGE_VAL;
        for (int k = 0; k < 3; ++k) {
            const Point a = c[k], b = c[(k + 1) % 3];
            if (a.y == b.y || y < std::min(a.y, b.y) || y > std::max(a.y, b.y)) continue;
            const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            left = std::min(left, x), right = std::max(right, x);
        }
        if (left > right) continue;
        int64_t i0 = std::max(i_first, int64_t(std::floor(left)) - 1);
        int64_t i1 = std::min(i_last, int64_t(std::ceil(right)) + 1);
        while (i0 <= i1 && !t.inside(scan.rule, i0, j)) ++i0;
        while (i1 >= i0 && !t.inside(scan.rule, i1, j)) --i1;
        if (i0 > i1) continue;
        sink.cover_span(row, repeat ? texel_scan_detail::wrap_index(i0, scan.width) : int(i0), i1 - i0 + 1);
    }
    return TexelScanResult::Scanned;
}

}  // namespace meshtex
