// Culling: triangles of zero area once snapped cover nothing (collinear,
// repeated corners, slivers thinner than the snapping, giants that clipping
// must not resurrect); back-face culling drops exactly the triangles that are
// clockwise in NDC and nothing else; front_facing tells them apart.
#include "screen_scenes.h"

#include <gtest/gtest.h>

using namespace meshtex;
using namespace screen_test;

namespace {

constexpr int kWidth = 128, kHeight = 128;

ClipPosition px(double x, double y) { return at_screen(x, y, kWidth, kHeight); }

}  // namespace

TEST(ScreenCulling, ZeroAreaTrianglesCoverNothing) {
    Triangles m;
    m.positions = {
        px(10.5, 10.5), px(40.5, 40.5), px(70.5, 70.5),               // collinear through pixel centres
        px(5, 60.5), px(100, 60.5), px(50, 60.5),                     // horizontal, along a row of centres
        px(20, 20), px(20, 20), px(60, 90),                           // a repeated corner
        px(30, 30), px(90, 90.001), px(60, 60.0004),                  // off the line by less than 1/512 px
        {-1e9, -1e9 + 3, 0.5, 1}, {1e9, 1e9 + 3, 0.5, 1}, {0, 3, 0.5, 1},   // collinear giant: clipped, still empty
    };
    for (uint32_t t = 0; t < 5; ++t) m.add(3 * t, 3 * t + 1, 3 * t + 2);
    raster::DrawStats stats;
    std::vector<int> counts = coverage_counts(m, kWidth, kHeight, {}, &stats);
    for (int c : counts) ASSERT_EQ(c, 0);
    EXPECT_EQ(stats.fragments, 0u);
    EXPECT_EQ(stats.clipped, 1u);
    EXPECT_GE(stats.culled_degenerate, 5u);   // the clipped giant may leave several empty pieces
}

// Not degenerate, just small: between pixel centres it covers none, and it
// is not counted as zero area.
TEST(ScreenCulling, TinyTrianglesBetweenCentresAreNotDegenerate) {
    Triangles m;
    m.positions = {px(10.6, 10.6), px(11.4, 10.6), px(11.0, 11.4)};
    m.add(0, 1, 2);
    raster::DrawStats stats;
    std::vector<int> counts = coverage_counts(m, kWidth, kHeight, {}, &stats);
    EXPECT_EQ(stats.fragments, 0u);
    EXPECT_EQ(stats.culled_degenerate, 0u);
    // Nudged over the centre (11.5, 11.5) it covers exactly that pixel.
    m.positions = {px(10.9, 10.9), px(12.1, 10.9), px(11.5, 12.1)};
    counts = coverage_counts(m, kWidth, kHeight, {}, &stats);
    EXPECT_EQ(stats.fragments, 1u);
    EXPECT_EQ(counts[11 * kWidth + 11], 1);
}

TEST(ScreenCulling, BackFaceCullingRemovesExactlyTheBackFaces) {
    for (uint32_t seed = 1; seed <= 4; ++seed) {
        Random random(seed);
        GridOptions o;
        o.cells_x = 9, o.cells_y = 7, o.x0 = -2, o.y0 = -3, o.x1 = kWidth + 2, o.y1 = kHeight + 1;
        o.jitter = 0.14, o.random_windings = true, o.random_w = true;
        Triangles m = grid(kWidth, kHeight, o, random);
        // Front = counter-clockwise in NDC (y up), computed here from NDC.
        std::vector<bool> front(m.count());
        size_t back_count = 0;
        for (size_t t = 0; t < m.count(); ++t) {
            const ClipPosition &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
                               &c = m.positions[m.indices[3 * t + 2]];
            double ax = a.x / a.w, ay = a.y / a.w, bx = b.x / b.w, by = b.y / b.w, cx = c.x / c.w, cy = c.y / c.w;
            front[t] = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) > 0;
            back_count += !front[t];
        }
        ASSERT_GT(back_count, 0u);
        ASSERT_LT(back_count, m.count());
        auto ids = [&](bool cull, raster::DrawStats& stats) {
            raster::Framebuffer fb(kWidth, kHeight, 2);
            raster::DrawOptions options;
            options.cull_back_faces = cull;
            stats = raster::draw(fb, m.positions, m.indices, options, [&](const raster::Fragment& f, float* c) {
                c[0] = float(f.triangle + 1);
                c[1] = f.front_facing ? 1.0f : -1.0f;
            });
            return fb.colour.pixels;
        };
        raster::DrawStats all_stats, culled_stats;
        auto all = ids(false, all_stats), culled = ids(true, culled_stats);
        EXPECT_EQ(all_stats.culled_back, 0u);
        EXPECT_EQ(culled_stats.culled_back, back_count);
        for (size_t i = 0; i < size_t(kWidth * kHeight); ++i) {
            ASSERT_GT(all[2 * i], 0.0f);   // both windings drawn without culling: no holes
            uint32_t t = uint32_t(all[2 * i]) - 1;
            EXPECT_EQ(all[2 * i + 1], front[t] ? 1.0f : -1.0f) << i;
            EXPECT_EQ(culled[2 * i], front[t] ? all[2 * i] : 0.0f) << i;
        }
    }
}
