// The raster packer's bitmaps (lib/uv internals) against brute force on
// random triangles: footprints cover every point of the chart grown by the
// padding, and the skipping placement search finds exactly the first free
// place (lowest row, then leftmost) a texel-by-texel scan finds.
#include "../../lib/uv/atlas_bitmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace meshtex;
using namespace meshtex::uv;

namespace {

bool is_set(const Footprint& f, int x, int y) { return f.row(y)[x >> 6] >> (x & 63) & 1; }

// Three random triangles within [0, extent]^2, moved to minimum 0.
std::vector<Vec2> random_chart(std::mt19937& rng, double extent) {
    std::uniform_real_distribution<double> u(0, extent);
    std::vector<Vec2> q(9);
    double lx = HUGE_VAL, ly = HUGE_VAL;
    for (Vec2& p : q) p = {u(rng), u(rng)}, lx = std::min(lx, p.x), ly = std::min(ly, p.y);
    for (Vec2& p : q) p = {p.x - lx, p.y - ly};
    return q;
}

TEST(AtlasBitmap, FootprintCoversEveryPointGrownByThePadding) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<uint32_t> sizes{3, 3, 3};
    for (int padding : {0, 1, 4}) {
        for (int trial = 0; trial < 20; ++trial) {
            const std::vector<Vec2> q = random_chart(rng, 1 + 60 * u(rng));
            const Footprint f = chart_footprint(q, sizes, padding, 1024);
            for (int t = 0; t < 3; ++t)
                for (int s = 0; s < 100; ++s) {
                    double a = u(rng), b = u(rng);
                    if (a + b > 1) a = 1 - a, b = 1 - b;
                    const Vec2 p = q[3 * t] + (q[3 * t + 1] - q[3 * t]) * a + (q[3 * t + 2] - q[3 * t]) * b;
                    const int cx = int(std::floor(p.x)) + padding, cy = int(std::floor(p.y)) + padding;
                    for (int dy = -padding; dy <= padding; ++dy)
                        for (int dx = -padding; dx <= padding; ++dx)
                            ASSERT_TRUE(is_set(f, cx + dx, cy + dy)) << padding << " " << trial;
                }
        }
    }
}

TEST(AtlasBitmap, FootprintLargerThanTheSquareFitsNowhere) {
    const std::vector<Vec2> q{{0, 0}, {1e12, 0}, {0, 1e12}};
    const Footprint f = chart_footprint(q, {3}, 4, 256);
    EXPECT_GT(f.width, 256);
    EXPECT_TRUE(f.bits.empty());
    EXPECT_FALSE(Occupancy(256).first_fit(f, 256));
}

TEST(AtlasBitmap, FirstFitIsTheFirstFreePlaceOfABruteForceScan) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<uint32_t> sizes{3, 3, 3};
    for (int trial = 0; trial < 6; ++trial) {
        const int size = 64 + int(u(rng) * 130), padding = trial % 3;
        Occupancy atlas(size);
        std::vector<uint8_t> taken(size_t(size) * size, 0);
        for (int c = 0; c < 40; ++c) {
            const Footprint f = chart_footprint(random_chart(rng, 1 + 40 * u(rng)), sizes, padding, size);
            std::optional<std::pair<int, int>> want;
            for (int y = 0; y + f.height <= size && !want; ++y)
                for (int x = 0; x + f.width <= size && !want; ++x) {
                    bool free = true;
                    for (int j = 0; j < f.height && free; ++j)
                        for (int i = 0; i < f.width && free; ++i) free = !(is_set(f, i, j) && taken[size_t(y + j) * size + x + i]);
                    if (free) want = std::pair{x, y};
                }
            const auto got = atlas.first_fit(f, size);
            ASSERT_EQ(got, want) << "trial " << trial << " chart " << c;
            if (!got) continue;
            atlas.add(f, got->first, got->second);
            for (int j = 0; j < f.height; ++j)
                for (int i = 0; i < f.width; ++i)
                    if (is_set(f, i, j)) taken[size_t(got->second + j) * size + got->first + i] = 1;
        }
    }
}

}  // namespace
