// Thread independence: tiles are the unit of work and each tile draws its
// triangles in submission order, so 1 and 2 threads give bit-identical
// colour, depth and statistics, and the last triangle drawn over a pixel
// (depth test off) is the last one submitted.
#include "screen_scenes.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace meshtex;
using namespace screen_test;

namespace {

constexpr int kWidth = 300, kHeight = 200;   // 5 x 4 tiles

// Overlapping triangles of 1 to 250 px at random depths and w, a few of
// them crossing the near plane.
Triangles random_scene(uint32_t seed, size_t count) {
    Random random(seed);
    Triangles m;
    for (size_t t = 0; t < count; ++t) {
        double size = std::exp(random.uniform(0, std::log(250.0)));
        double cx = random.uniform(-20, kWidth + 20), cy = random.uniform(-20, kHeight + 20);
        for (int k = 0; k < 3; ++k) {
            double w = random.uniform(0.2, 3), z = random.uniform(0, 1);
            if (t % 97 == 0 && k == 0) w = -0.5;   // behind the camera: clipped
            ClipPosition p = at_screen(cx + random.uniform(-size, size), cy + random.uniform(-size, size), kWidth,
                                       kHeight, std::abs(w), z);
            if (w < 0) p.w = w;
            m.positions.push_back(p);
        }
        m.add(uint32_t(3 * t), uint32_t(3 * t + 1), uint32_t(3 * t + 2));
    }
    return m;
}

struct Frame {
    raster::Framebuffer fb;
    raster::DrawStats stats;
};

Frame render(const Triangles& m, int threads, raster::DepthTest test) {
    set_thread_count(threads);
    Frame f{raster::Framebuffer(kWidth, kHeight, 4), {}};
    raster::DrawOptions options;
    options.depth_test = test;
    f.stats = raster::draw(f.fb, m.positions, m.indices, options, [](const raster::Fragment& g, float* c) {
        c[0] = float(g.b1);
        c[1] = float(g.b2);
        c[2] = float(g.triangle);
        c[3] += float(g.db1_dx + g.db2_dy);   // accumulates with the depth test off
    });
    set_thread_count(0);
    return f;
}

}  // namespace

TEST(ScreenThreads, OneAndTwoThreadsGiveIdenticalBuffers) {
    for (raster::DepthTest test : {raster::DepthTest::Less, raster::DepthTest::Off}) {
        Triangles m = random_scene(5, 10000);   // three chunks of the binning
        Frame one = render(m, 1, test), two = render(m, 2, test);
        ASSERT_EQ(one.fb.colour.pixels.size(), two.fb.colour.pixels.size());
        EXPECT_EQ(0, std::memcmp(one.fb.colour.pixels.data(), two.fb.colour.pixels.data(),
                                 one.fb.colour.pixels.size() * sizeof(float)));
        EXPECT_EQ(0, std::memcmp(one.fb.depth.data(), two.fb.depth.data(), one.fb.depth.size() * sizeof(float)));
        EXPECT_EQ(one.stats.fragments, two.stats.fragments);
        EXPECT_EQ(one.stats.clipped, two.stats.clipped);
        EXPECT_GT(one.stats.clipped, 0u);
        EXPECT_GT(one.stats.fragments, size_t(kWidth * kHeight));
    }
}

// 12000 triangles (three chunks of the binning, every tile): squares with
// corners on pixel corners, so the pixels each covers are known exactly and
// painting them in order gives the reference.
TEST(ScreenThreads, TheLastSubmittedTriangleIsDrawnLast) {
    Random random(9);
    Triangles m;
    std::vector<int> last(size_t(kWidth * kHeight), -1);
    for (uint32_t square = 0; square < 6000; ++square) {
        int size = 1 + int(random.below(random.below(4) ? 12 : 150));
        int x0 = int(random.below(kWidth + 20)) - 10, y0 = int(random.below(kHeight + 20)) - 10;
        int x1 = x0 + size, y1 = y0 + size;
        double w = random.uniform(0.5, 2);
        uint32_t base = uint32_t(m.positions.size());
        for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}})
            m.positions.push_back(at_screen(x, y, kWidth, kHeight, w, random.uniform()));
        m.add(base, base + 1, base + 2);
        m.add(base, base + 3, base + 2);
        for (int y = std::max(y0, 0); y < std::min(y1, kHeight); ++y)
            for (int x = std::max(x0, 0); x < std::min(x1, kWidth); ++x) last[size_t(y * kWidth + x)] = int(square);
    }
    for (int threads : {1, 2}) {
        set_thread_count(threads);
        raster::Framebuffer fb(kWidth, kHeight, 1);
        raster::DrawOptions options;
        options.depth_test = raster::DepthTest::Off;
        raster::draw(fb, m.positions, m.indices, options,
                     [](const raster::Fragment& f, float* c) { c[0] = float(f.triangle / 2 + 1); });
        set_thread_count(0);
        for (size_t i = 0; i < last.size(); ++i)
            ASSERT_EQ(fb.colour.pixels[i], float(last[i] + 1)) << "pixel " << i << ", " << threads << " threads";
    }
}
