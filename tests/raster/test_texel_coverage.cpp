// Texel coverage: a layout that tiles the grid covers every texel centre
// exactly once (shared edges, mirrored islands, vertices and edges exactly on
// texel centres), barycentrics reproduce the sample points, triangles smaller
// than a texel still own one.
#include <meshtex/raster.h>
#include <meshtex/texel_scan.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace meshtex;
using raster::Coverage;
using raster::TexelTriangle;

namespace {

// An n x n grid of cells over [0, size]^2, each split into two triangles
// along a diagonal, the interior vertices jittered: every edge is shared.
// mirror: wind every other cell the other way, as a mirrored island does.
std::vector<TexelTriangle> jittered_grid(int n, double size, double jitter, bool mirror, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-jitter, jitter);
    std::vector<Vec2> points;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            Vec2 p{size * i / n, size * j / n};
            if (i > 0 && i < n && j > 0 && j < n) p = p + Vec2{offset(rng), offset(rng)};
            points.push_back(p);
        }
    auto at = [&](int i, int j) { return points[size_t(j * (n + 1) + i)]; };
    std::vector<TexelTriangle> triangles;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Vec2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (mirror && (i + j) % 2) {
                triangles.push_back({{a, c, b}});
                triangles.push_back({{a, d, c}});
            } else {
                triangles.push_back({{a, b, c}});
                triangles.push_back({{a, c, d}});
            }
        }
    return triangles;
}

size_t count(const raster::TexelCoverage& c, Coverage kind) {
    size_t n = 0;
    for (const auto& s : c.texels) n += s.coverage == kind;
    return n;
}

Vec2 sample_point(const TexelTriangle& t, const raster::TexelSample& s) {
    return t.p[0] * (1 - s.b1 - s.b2) + t.p[1] * s.b1 + t.p[2] * s.b2;
}

}  // namespace

TEST(TexelCoverage, TilingLayoutCoversEveryCentreExactlyOnce) {
    for (bool mirror : {false, true})
        for (unsigned seed : {1u, 2u, 3u}) {
            auto triangles = jittered_grid(7, 64, 3.0, mirror, seed);
            raster::TexelCoverage c = raster::rasterize(triangles, 64, 64, false);
            EXPECT_EQ(c.overlapping_centres, 0u) << mirror << seed;   // no double writes
            EXPECT_EQ(count(c, Coverage::Centre), 64u * 64u);         // no gaps
        }
}

// Grid vertices on texel centres and edges along rows and columns of
// centres: the tie rule alone decides, and still exactly once.
TEST(TexelCoverage, CentresOnVerticesAndEdgesAreTakenOnce) {
    for (bool mirror : {false, true}) {
        auto triangles = jittered_grid(8, 64, 0, mirror, 0);
        for (auto& t : triangles)
            for (Vec2& p : t.p) p = p + Vec2{0.5, 0.5};   // vertices at centres (i + 0.5)
        raster::TexelCoverage c = raster::rasterize(triangles, 65, 65, false);
        EXPECT_EQ(c.overlapping_centres, 0u);
        // The layout spans centres 0..64 inclusive; the outer right and bottom
        // rows lie on edges that are not top-left, so they stay empty.
        EXPECT_EQ(count(c, Coverage::Centre), 64u * 64u);
    }
}

TEST(TexelCoverage, BarycentricsReproduceTheSamplePoint) {
    auto triangles = jittered_grid(5, 40, 2.5, true, 7);
    raster::TexelCoverage c = raster::rasterize(triangles, 40, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const raster::TexelSample& s = c.at(x, y);
            ASSERT_EQ(s.coverage, Coverage::Centre);
            Vec2 p = sample_point(triangles[s.triangle], s);
            EXPECT_NEAR(p.x, x + 0.5, 1e-4);
            EXPECT_NEAR(p.y, y + 0.5, 1e-4);
            // Inside up to the vertex snapping (1/256 texel).
            EXPECT_GE(s.b1, -0.01f);
            EXPECT_GE(s.b2, -0.01f);
            EXPECT_LE(s.b1 + s.b2, 1.01f);
        }
}

// A sliver and a speck between texel centres own texels through the
// conservative pass, sampled inside themselves.
TEST(TexelCoverage, TrianglesSmallerThanATexelStillOwnOne) {
    std::vector<TexelTriangle> tiny{{{{3.1, 3.1}, {3.3, 3.15}, {3.2, 3.3}}},
                                    {{{10.05, 1.0}, {10.1, 1.0}, {10.07, 9.0}}}};
    raster::TexelCoverage c = raster::rasterize(tiny, 16, 16);
    EXPECT_EQ(count(c, Coverage::Centre), 0u);
    const raster::TexelSample& speck = c.at(3, 3);
    EXPECT_EQ(speck.coverage, Coverage::Conservative);
    EXPECT_EQ(speck.triangle, 0u);
    Vec2 p = sample_point(tiny[0], speck);
    EXPECT_GT(p.x, 3.1);
    EXPECT_LT(p.x, 3.3);
    size_t sliver = 0;
    for (int y = 0; y < 16; ++y) sliver += c.at(10, y).triangle == 1;
    EXPECT_EQ(sliver, 8u);   // rows 1..8 that it crosses
    EXPECT_EQ(count(c, Coverage::Conservative), 1u + 8u);
}

// Texels along an island's edge that no centre covers go to the triangle
// overlapping them most; covered centres are never reassigned.
TEST(TexelCoverage, ConservativeTexelsGoToTheLargestOverlap) {
    // Two triangles sharing the edge x = 4.4 inside texel column 4, neither
    // reaching its centres at x = 4.5: the wide one overlaps each texel by
    // about 0.4, the sliver by under 0.05.
    std::vector<TexelTriangle> t{{{{1.0, 1.0}, {4.4, 1.0}, {4.4, 6.0}}}, {{{4.4, 1.0}, {4.45, 6.0}, {4.4, 6.0}}}};
    raster::TexelCoverage c = raster::rasterize(t, 8, 8);
    for (int y = 1; y < 6; ++y) {
        const raster::TexelSample& s = c.at(4, y);
        EXPECT_EQ(s.coverage, Coverage::Conservative) << y;
        EXPECT_EQ(s.triangle, 0u) << y;
    }
}

TEST(TexelCoverage, OverlapsDegenerateAndOutside) {
    TexelTriangle big{{{0, 0}, {8, 0}, {0, 8}}};
    std::vector<TexelTriangle> t{big, big, {{{2, 2}, {4, 4}, {6, 6}}}, {{{-100, -100}, {-90, -100}, {-100, -90}}},
                                 {{{NAN, 0}, {1, 1}, {0, 1}}}};
    raster::TexelCoverage c = raster::rasterize(t, 8, 8);
    EXPECT_GT(c.overlapping_centres, 0u);
    EXPECT_EQ(c.degenerate_triangles, 2u);   // the collinear one and the NaN one
    for (const auto& s : c.texels) EXPECT_NE(s.triangle, 1u);   // the duplicate never wins
    EXPECT_TRUE(raster::rasterize(t, 0, 0).texels.empty());
}

namespace {

// Random triangles over a 100 x 200 grid and beyond it: overlapping,
// thinner than a texel, large, a few collinear and one with a NaN.
std::vector<TexelTriangle> random_layout(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-20, 120), y(-20, 220), unit(-1, 1);
    std::exponential_distribution<double> size(0.1);
    std::vector<TexelTriangle> triangles;
    for (int t = 0; t < 500; ++t) {
        const Vec2 c{x(rng), y(rng)};
        const double s = size(rng) + 0.2;
        triangles.push_back({{c, c + Vec2{s * unit(rng), s * unit(rng)}, c + Vec2{s * unit(rng), s * unit(rng)}}});
        if (t % 50 == 0) {   // collinear even once snapped: whole texels
            const Vec2 q{std::floor(c.x), std::floor(c.y)};
            const double k = std::floor(s) + 1;
            triangles.push_back({{q, q + Vec2{k, k}, q + Vec2{2 * k, 2 * k}}});
        }
    }
    triangles.push_back({{{NAN, 3}, {5, 5}, {3, 5}}});
    return triangles;
}

// The first triangle in id order holding each texel centre, as one serial
// pass over the whole grid finds it, the specification the bands keep; and
// the triangles the scanner finds degenerate or unscannable.
struct SerialCentres {
    std::vector<uint32_t> owner;
    size_t degenerate = 0;
};

SerialCentres serial_centre_owners(const std::vector<TexelTriangle>& triangles, int w, int h) {
    struct Owner {
        std::vector<uint32_t>& owner;
        int w;
        uint32_t id;
        void cover_span(int row, int column, int64_t length) {
            for (int64_t x = column; x < column + length; ++x) {
                uint32_t& o = owner[size_t(row) * size_t(w) + size_t(x)];
                if (o == raster::kNoTriangle) o = id;
            }
        }
    };
    SerialCentres out{std::vector<uint32_t>(size_t(w) * size_t(h), raster::kNoTriangle)};
    const TexelScan scan{w, h, EdgeRule::TopLeft, TexelWrap::Clip};
    for (uint32_t id = 0; id < triangles.size(); ++id) {
        Owner sink{out.owner, w, id};
        out.degenerate += scan_texel_centres(triangles[id].p, scan, sink) != TexelScanResult::Scanned;
    }
    return out;
}

raster::TexelCoverage rasterize_with(int threads, const std::vector<TexelTriangle>& triangles, bool conservative) {
    set_thread_count(threads);
    raster::TexelCoverage c = raster::rasterize(triangles, 100, 200, conservative);
    set_thread_count(0);
    return c;
}

}  // namespace

// Rows are rasterized in bands of 16, in parallel: every centre still goes
// to the first triangle holding it, as in one pass over the grid.
TEST(TexelCoverage, BandsGiveTheCentresOfOneSerialPass) {
    const auto triangles = random_layout(11);
    const raster::TexelCoverage c = rasterize_with(2, triangles, false);
    const SerialCentres serial = serial_centre_owners(triangles, 100, 200);
    size_t centres = 0;
    for (size_t t = 0; t < serial.owner.size(); ++t) {
        EXPECT_EQ(c.texels[t].triangle, serial.owner[t]) << t;
        centres += serial.owner[t] != raster::kNoTriangle;
    }
    EXPECT_EQ(count(c, Coverage::Centre), centres);
    EXPECT_GT(c.overlapping_centres, 0u);
    EXPECT_GE(serial.degenerate, 11u);   // ten collinear, one NaN, maybe tiny ones
    EXPECT_EQ(c.degenerate_triangles, serial.degenerate);
}

TEST(TexelCoverage, SameForAnyThreadCount) {
    const auto triangles = random_layout(12);
    const raster::TexelCoverage one = rasterize_with(1, triangles, true);
    EXPECT_GT(count(one, Coverage::Conservative), 0u);
    for (int threads : {2, 3}) {
        const raster::TexelCoverage c = rasterize_with(threads, triangles, true);
        EXPECT_EQ(c.overlapping_centres, one.overlapping_centres);
        EXPECT_EQ(c.degenerate_triangles, one.degenerate_triangles);
        ASSERT_EQ(c.texels.size(), one.texels.size());
        for (size_t t = 0; t < c.texels.size(); ++t) {
            const raster::TexelSample &a = c.texels[t], &b = one.texels[t];
            ASSERT_TRUE(a.triangle == b.triangle && a.coverage == b.coverage && a.b1 == b.b1 && a.b2 == b.b2)
                << threads << " threads, texel " << t;
        }
    }
}
