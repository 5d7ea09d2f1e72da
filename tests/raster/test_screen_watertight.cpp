// Watertightness of the screen-space rasterizer, by exact counts:
// meshes that tile the screen cover every pixel centre exactly once, whatever
// the jitter, sub-pixel offset, winding, diagonal or per-vertex w, and the
// top-left rule decides centres that lie exactly on edges.
#include "screen_scenes.h"

#include <gtest/gtest.h>

using namespace meshtex;
using namespace screen_test;

namespace {

// 200 x 150 spans 4 x 3 tiles, partial ones at the right and bottom.
constexpr int kWidth = 200, kHeight = 150;

bool folds(const Triangles& m) {
    for (size_t t = 0; t < m.count(); ++t) {
        double a = screen_area(m, t, kWidth, kHeight);
        // Windings are random; a fold shows as an area near zero or a grid
        // cell whose two triangles disagree, which random windings hide, so
        // demand a clear margin instead.
        if (std::abs(a) < 1e-3) return true;
    }
    return false;
}

}  // namespace

TEST(ScreenWatertight, JitteredGridsCoverEveryPixelOnce) {
    for (uint32_t seed = 1; seed <= 24; ++seed) {
        Random random(seed);
        GridOptions o;
        o.cells_x = 5 + int(random.below(20));
        o.cells_y = 5 + int(random.below(20));
        // The grid overhangs the screen by a random sub-pixel amount, so its
        // outer edges never decide coverage.
        o.x0 = -random.uniform(0, 3);
        o.y0 = -random.uniform(0, 3);
        o.x1 = kWidth + random.uniform(0, 3);
        o.y1 = kHeight + random.uniform(0, 3);
        o.jitter = 0.14;
        o.random_diagonals = seed % 2 == 0;
        o.random_windings = seed % 3 != 0;
        o.random_w = seed % 4 == 1;
        Triangles m = grid(kWidth, kHeight, o, random);
        ASSERT_FALSE(folds(m)) << seed;
        CoverageSummary s = summarise(coverage_counts(m, kWidth, kHeight));
        EXPECT_EQ(s.once, size_t(kWidth * kHeight)) << "seed " << seed;
        EXPECT_EQ(s.empty, 0u) << "seed " << seed;
        EXPECT_EQ(s.more, 0u) << "seed " << seed;
    }
}

// Vertices on 1/256 px positions and shifted by single sub-pixel steps:
// the cases where snapping is exact and ties are most frequent.
TEST(ScreenWatertight, SubPixelShiftedGridsCoverEveryPixelOnce) {
    for (int shift = 0; shift < 12; ++shift) {
        Random random(100 + uint32_t(shift));
        GridOptions o;
        o.cells_x = 16;
        o.cells_y = 12;
        double d = shift / 256.0;
        o.x0 = -8 + d, o.y0 = -8 + d, o.x1 = kWidth + 8 + d, o.y1 = kHeight + 8 + d;
        o.random_windings = true;
        o.random_diagonals = true;
        Triangles m = grid(kWidth, kHeight, o, random);
        for (ClipPosition& p : m.positions) {   // snap every vertex to the 1/256 grid
            double x = std::round((p.x + 1) * kWidth / 2 * 256) / 256, y = std::round((1 - p.y) * kHeight / 2 * 256) / 256;
            p = at_screen(x, y, kWidth, kHeight);
        }
        CoverageSummary s = summarise(coverage_counts(m, kWidth, kHeight));
        EXPECT_EQ(s.once, size_t(kWidth * kHeight)) << "shift " << shift;
    }
}

// A 256 x 128 viewport keeps pixel centres exact through the NDC round trip.
TEST(ScreenWatertight, VerticesAndEdgesOnPixelCentresCoverEveryPixelOnce) {
    constexpr int w = 256, h = 128;
    for (uint32_t seed = 1; seed <= 4; ++seed) {
        Random random(seed);
        GridOptions o;
        // Cells of 8 px with vertices at centres 8 i - 7.5: horizontal,
        // vertical and 45-degree edges run through rows of centres.
        o.cells_x = 34, o.cells_y = 18;
        o.x0 = -7.5, o.y0 = -7.5, o.x1 = -7.5 + 8 * 34, o.y1 = -7.5 + 8 * 18;
        o.random_windings = true;
        o.random_diagonals = seed > 1;
        Triangles m = grid(w, h, o, random);
        CoverageSummary s = summarise(coverage_counts(m, w, h));
        EXPECT_EQ(s.once, size_t(w * h)) << seed;
        EXPECT_EQ(s.more, 0u) << seed;
    }
}

// Closed fans whose rim lies off screen: the centre vertex on a pixel
// centre, on a sub-pixel point, off grid; many spokes meet there.
TEST(ScreenWatertight, FansCoverEveryPixelOnce) {
    const double centres[][2] = {{100.5, 75.5}, {100.0, 75.0}, {64.0 + 3 / 256.0, 64.5}, {37.123, 91.877}, {63.5, 63.5}};
    for (int spokes : {3, 7, 16, 37})
        for (const auto& c : centres)
            for (double phase : {0.0, 0.001, 0.3, std::numbers::pi / 4}) {
                Triangles m = fan(kWidth, kHeight, c[0], c[1], spokes, 2000, phase);
                CoverageSummary s = summarise(coverage_counts(m, kWidth, kHeight));
                EXPECT_EQ(s.once, size_t(kWidth * kHeight)) << spokes << " spokes at " << c[0] << "," << c[1];
            }
}

namespace {

// Pixels a single triangle covers on a 16 x 16 viewport (exact centres).
std::vector<int> cover(std::initializer_list<Vec2> corners) {
    Triangles m;
    for (Vec2 p : corners) m.positions.push_back(at_screen(p.x, p.y, 16, 16));
    m.add(0, 1, 2);
    return coverage_counts(m, 16, 16);
}

int at(const std::vector<int>& counts, int x, int y) { return counts[size_t(y * 16 + x)]; }

}  // namespace

// D3D11 rules: a centre on a top edge (horizontal, above the rest) or a
// left edge is inside; on a bottom or right edge it is not; in either
// winding.
TEST(ScreenFillRule, TopAndLeftEdgesAreInsideBottomAndRightAreNot) {
    for (bool reverse : {false, true}) {
        auto tri = [&](Vec2 a, Vec2 b, Vec2 c) { return reverse ? cover({a, c, b}) : cover({a, b, c}); };
        // Horizontal edge y = 4.5 through the centres of row 4.
        auto below = tri({2.5, 4.5}, {12.5, 4.5}, {7.5, 12.5});   // the edge is its top
        auto above = tri({2.5, 4.5}, {12.5, 4.5}, {7.5, 0.5});    // the edge is its bottom
        EXPECT_EQ(at(below, 6, 4), 1) << reverse;
        EXPECT_EQ(at(above, 6, 4), 0) << reverse;
        EXPECT_EQ(at(above, 6, 3), 1) << reverse;
        // Vertical edge x = 4.5 through the centres of column 4.
        auto right_of = tri({4.5, 2.5}, {4.5, 12.5}, {12.5, 7.5});   // the edge is its left
        auto left_of = tri({4.5, 2.5}, {4.5, 12.5}, {0.5, 7.5});     // the edge is its right
        EXPECT_EQ(at(right_of, 4, 6), 1) << reverse;
        EXPECT_EQ(at(left_of, 4, 6), 0) << reverse;
        EXPECT_EQ(at(left_of, 3, 6), 1) << reverse;
        // A 45-degree diagonal through centres (k + 0.5, k + 0.5), shared by
        // the two halves of a square: it is the left edge of the upper-right
        // half only.
        auto upper = tri({0.5, 0.5}, {12.5, 0.5}, {12.5, 12.5});
        auto lower = tri({0.5, 0.5}, {12.5, 12.5}, {0.5, 12.5});
        for (int k = 1; k < 12; ++k) {
            EXPECT_EQ(at(upper, k, k), 1) << k;
            EXPECT_EQ(at(lower, k, k), 0) << k;
        }
    }
}

// An axis-aligned rectangle with corners on centres covers the centres of
// its top and left sides, not of its bottom and right: [2, 6) x [2, 5).
TEST(ScreenFillRule, RectangleOnCentresCoversHalfOpenRange) {
    Triangles m;
    for (Vec2 p : {Vec2{2.5, 2.5}, Vec2{6.5, 2.5}, Vec2{6.5, 5.5}, Vec2{2.5, 5.5}})
        m.positions.push_back(at_screen(p.x, p.y, 16, 16));
    m.add(0, 1, 2);
    m.add(0, 3, 2);   // the other winding
    auto counts = coverage_counts(m, 16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            EXPECT_EQ(at(counts, x, y), x >= 2 && x < 6 && y >= 2 && y < 5 ? 1 : 0) << x << "," << y;
}

// 8 sub-pixel bits: an edge 1/256 px to either side of a row or column of
// centres decides them by position, not by the tie rule.
TEST(ScreenFillRule, EdgesResolveOneTwoHundredFiftySixthOfAPixel) {
    for (int k = -3; k <= 3; ++k) {
        double d = k / 256.0;
        // Right edge x = 4.5 + d: column 4 is inside only when the edge passes it.
        auto right = cover({{0.5, 1.5}, {4.5 + d, 1.5}, {4.5 + d, 14.5}});
        auto bottom = cover({{1.5, 0.5}, {14.5, 4.5 + d}, {1.5, 4.5 + d}});
        EXPECT_EQ(at(right, 4, 12), k > 0 ? 1 : 0) << k;
        EXPECT_EQ(at(bottom, 2, 4), k > 0 ? 1 : 0) << k;
        // Left edge x = 4.5 + d: column 4 inside unless the edge is past it.
        auto left = cover({{4.5 + d, 1.5}, {12.5, 1.5}, {4.5 + d, 14.5}});
        EXPECT_EQ(at(left, 4, 12), k <= 0 ? 1 : 0) << k;
    }
}
