// Supersampling: a frame drawn at twice the resolution and box-downsampled
// gives each pixel the fraction of its 2 x 2 samples covered.
#include "screen_scenes.h"

#include <meshtex/imageops.h>

#include <gtest/gtest.h>

using namespace meshtex;
using namespace screen_test;

// A rectangle whose right edge is at x = 10.5 and bottom at y = 5.5 on a
// 32 x 16 frame: with 2 x 2 samples per pixel (at 0.25 and 0.75), column 10
// and row 5 are half covered, their corner a quarter.
TEST(ScreenSupersampling, TwoByTwoSamplesGiveCoverageFractions) {
    const int factor = 2, w = 32 * factor, h = 16 * factor;
    Triangles m;
    for (Vec2 p : {Vec2{2, 2}, Vec2{10.5, 2}, Vec2{10.5, 5.5}, Vec2{2, 5.5}})
        m.positions.push_back(at_screen(p.x * factor, p.y * factor, w, h));
    m.add(0, 1, 2);
    m.add(0, 2, 3);
    raster::Framebuffer fb(w, h, 1);
    raster::draw(fb, m.positions, m.indices, {}, [](const raster::Fragment&, float* c) { c[0] = 1; });
    Image out = imageops::downsample_box(fb.colour, factor);
    EXPECT_EQ(out.at(5, 3, 0), 1.0f);
    EXPECT_EQ(out.at(10, 3, 0), 0.5f);
    EXPECT_EQ(out.at(5, 5, 0), 0.5f);
    EXPECT_EQ(out.at(10, 5, 0), 0.25f);
    EXPECT_EQ(out.at(11, 3, 0), 0.0f);
    EXPECT_EQ(out.at(1, 3, 0), 0.0f);
}
