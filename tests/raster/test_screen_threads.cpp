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
        Triangles m = random_scene(5, 4000);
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

TEST(ScreenThreads, TheLastSubmittedTriangleIsDrawnLast) {
    Triangles m = random_scene(9, 300);
    // Reference: each triangle alone, the largest index covering a pixel wins.
    std::vector<int> last(size_t(kWidth * kHeight), -1);
    for (size_t t = 0; t < m.count(); ++t) {
        Triangles one;
        one.positions = m.positions;
        one.indices.assign(m.indices.begin() + long(3 * t), m.indices.begin() + long(3 * t + 3));
        std::vector<int> counts = coverage_counts(one, kWidth, kHeight);
        for (size_t i = 0; i < counts.size(); ++i)
            if (counts[i]) last[i] = int(t);
    }
    Frame f = render(m, 2, raster::DepthTest::Off);
    size_t covered = 0;
    for (size_t i = 0; i < last.size(); ++i) {
        if (last[i] < 0) continue;
        ++covered;
        ASSERT_EQ(f.fb.colour.pixels[4 * i + 2], float(last[i])) << "pixel " << i;
    }
    EXPECT_GT(covered, size_t(kWidth * kHeight / 2));
}
