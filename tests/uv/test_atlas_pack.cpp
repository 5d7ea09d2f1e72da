// meshtex-atlas's packing on flat shapes whose best layout is known: many
// equal squares tile the square, and a small chart fits in a slit ring's
// hole, which a packer that never fills holes under a chart cannot use.
// Distances and utilisation are measured here on the written UVs.
#include "atlas_checks.h"

#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

// A square of `side` at (x, y) in z = 0; squares that share no vertex are
// charts of their own.
void add_square(Mesh& m, double x, double y, double side) {
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.push_back({x, y, 0});
    m.positions.push_back({x + side, y, 0});
    m.positions.push_back({x + side, y + side, 0});
    m.positions.push_back({x, y + side, 0});
    m.add_face({b, b + 1, b + 2, b + 3});
}

// A 10 x 10 square ring of 0.5-unit quads around a 6 x 6 hole, cut through
// its bottom side by a one-quad slit so it is a disk (one chart).
Mesh slit_ring() {
    Mesh m;
    const int n = 20;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.positions.push_back({0.5 * i, 0.5 * j, 0});
    auto at = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const bool hole = i >= 4 && i < 16 && j >= 4 && j < 16, slit = i == 10 && j < 4;
            if (!hole && !slit) m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    auto point_segment = [](Vec2 p, Vec2 s, Vec2 t) {
        const Vec2 e = t - s;
        const double len2 = e.x * e.x + e.y * e.y;
        const double u = len2 > 0 ? std::clamp(((p.x - s.x) * e.x + (p.y - s.y) * e.y) / len2, 0.0, 1.0) : 0;
        const Vec2 q = s + e * u - p;
        return std::hypot(q.x, q.y);
    };
    // Segments that cross are 0 apart; the layout is checked for overlap
    // separately, so the endpoint distances are the minimum here.
    return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b)});
}

// The least distance, in texels, between an edge of a face in [0, split) and
// an edge of a face in [split, faces): O(faces^2), for small fixtures.
double least_gap(const Mesh& m, size_t split, int resolution) {
    double least = HUGE_VAL;
    for (size_t f = 0; f < split; ++f)
        for (size_t g = split; g < m.face_count(); ++g) {
            const uint32_t bf = m.face_begin(f), nf = m.face_size(f), bg = m.face_begin(g), ng = m.face_size(g);
            for (uint32_t i = 0; i < nf; ++i)
                for (uint32_t k = 0; k < ng; ++k)
                    least = std::min(least, segment_distance(corner_uv(m, bf + i) * resolution,
                                                             corner_uv(m, bf + (i + 1) % nf) * resolution,
                                                             corner_uv(m, bg + k) * resolution,
                                                             corner_uv(m, bg + (k + 1) % ng) * resolution));
        }
    return least;
}

TEST(AtlasPack, ManyEqualSquaresTileTheSquare) {
    // 100 squares: a 10 x 10 grid of (side + 1 + 2 * padding)-texel cells is
    // 83 % of 1024^2 at padding 4 (side 93 texels), so 80 % leaves room for
    // the bisection's last step (measured 83.4 %). A skyline tiles equal
    // squares as well (80.6 %): this guards the simple case.
    Mesh m;
    for (int k = 0; k < 100; ++k) add_square(m, 3.0 * (k % 10), 3.0 * (k / 10), 1);
    const uv::AtlasResult r = uv::make_atlas(m, {}, "squares");
    expect_valid_atlas(m, r, 1024);
    EXPECT_EQ(r.charts, 100u);
    EXPECT_GT(r.utilisation, 0.80);
}

TEST(AtlasPack, MixedSquaresFillTheGapsBesideLargeOnes) {
    // 4 squares of side 4, 16 of side 2 and 64 of side 1: area 192; the
    // small ones fill the gaps beside and between the large ones. Measured
    // 81.6 %; a column skyline packer reached 70.8 % on the same squares.
    Mesh m;
    int k = 0;
    for (int i = 0; i < 4; ++i, ++k) add_square(m, 10.0 * k, 0, 4);
    for (int i = 0; i < 16; ++i, ++k) add_square(m, 10.0 * k, 0, 2);
    for (int i = 0; i < 64; ++i, ++k) add_square(m, 10.0 * k, 0, 1);
    const uv::AtlasResult r = uv::make_atlas(m, {}, "mixed squares");
    expect_valid_atlas(m, r, 1024);
    EXPECT_EQ(r.charts, 84u);
    EXPECT_GT(r.utilisation, 0.78);
}

TEST(AtlasPack, SmallChartNestsInARingsHole) {
    // The ring alone spans the square at the best scale (about 101 texels
    // per unit); the 3 x 3 square beside it would force the scale down to
    // about 10 / 13 of that (utilisation about 42 %), inside the 6 x 6 hole
    // it costs nothing (about 70 %). Measured 70.8 %; a column skyline
    // packer, which never fills under a chart, reached 41.2 %.
    Mesh m = slit_ring();
    const size_t ring_faces = m.face_count();
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.push_back({20, 0, 0});
    m.positions.push_back({20, 3, 0});
    m.positions.push_back({20, 3, 3});
    m.positions.push_back({20, 0, 3});
    m.add_face({b, b + 1, b + 2, b + 3});   // normal along x: a chart of its own
    const int resolution = 1024, padding = 4;
    const uv::AtlasResult r = uv::make_atlas(m, {.resolution = resolution, .padding = padding}, "ring");
    expect_valid_atlas(m, r, resolution);
    ASSERT_EQ(r.charts, 2u);
    EXPECT_GT(r.utilisation, 0.65);
    // The square's UVs inside the ring's UV box: it is in the hole.
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (size_t f = 0; f < ring_faces; ++f)
        for (uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c) {
            const Vec2 p = corner_uv(m, c);
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        }
    for (uint32_t c = m.face_begin(ring_faces); c < m.face_offsets[ring_faces + 1]; ++c) {
        const Vec2 p = corner_uv(m, c);
        EXPECT_TRUE(p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y) << p.x << " " << p.y;
    }
    // Nested, yet as far from the ring as the padding promises.
    EXPECT_GE(least_gap(m, ring_faces, resolution), 2 * padding - 1e-6);
}

}  // namespace
