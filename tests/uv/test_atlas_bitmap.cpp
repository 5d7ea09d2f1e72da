// The raster packer's bitmaps (lib/uv internals) against brute force on
// random triangles: footprints cover every point of the chart grown by the
// padding, a footprint from an embedded chart's outline is the one from its
// triangles, and the placement search finds exactly the first free place
// (lowest row, then leftmost) a texel-by-texel scan finds.
#include "../../lib/uv/atlas_bitmap.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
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

// The bound the packer's turns share (atlas_pack.cpp, best_turn) falls while
// a search runs: as long as it stays at or above the answer's top, the
// answer is the same; below it, there is none.
TEST(AtlasBitmap, FirstFitWithAFallingBoundFindsTheSamePlace) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<uint32_t> sizes{3, 3, 3};
    const int size = 160;
    Occupancy atlas(size);
    int checked = 0;
    for (int c = 0; c < 60; ++c) {
        const Footprint f = chart_footprint(random_chart(rng, 1 + 30 * u(rng)), sizes, 1, size);
        const auto want = atlas.first_fit(f, size);
        if (!want) continue;
        const int top = want->second + f.height;
        for (int after : {0, 1, 5, 40}) {
            int calls = 0;
            const auto falling = [&] { return calls++ < after ? size : top; };
            EXPECT_EQ(atlas.first_fit(f, falling), want) << c << " " << after;
            calls = 0;
            const auto too_low = [&] { return calls++ < after ? size : top - 1; };
            if (after <= want->second) {
                EXPECT_FALSE(atlas.first_fit(f, too_low)) << c << " " << after;
            }
        }
        ++checked;
        atlas.add(f, want->first, want->second);
    }
    EXPECT_GT(checked, 20);
}

// A jittered n x m grid of quads (as two triangles each) turned by `angle`,
// scaled by `cell`, minimum at 0, with cells where `keep` is false left out;
// kept cells must form a disk or an annulus-free shape for its outline to be
// the boundary below. Triangles as corner triples; the outline from the grid
// itself (sides of kept cells whose neighbour is not kept), not from the
// packer's own chart_outline.
struct Grid {
    std::vector<Vec2> q;
    std::vector<uint32_t> sizes;
    std::vector<std::array<uint32_t, 2>> outline;
};
Grid jittered_grid(std::mt19937& rng, int n, int m, double cell, double angle,
                   const std::function<bool(int, int)>& keep) {
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    std::vector<Vec2> point((n + 1) * (m + 1));
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool inner = i > 0 && i < n && j > 0 && j < m;
            const Vec2 p{cell * (i + (inner ? jitter(rng) : 0)), cell * (j + (inner ? jitter(rng) : 0))};
            point[j * (n + 1) + i] = {p.x * std::cos(angle) - p.y * std::sin(angle), p.x * std::sin(angle) + p.y * std::cos(angle)};
        }
    Grid g;
    auto at = [&](int i, int j) { return point[j * (n + 1) + i]; };
    auto kept = [&](int i, int j) { return i >= 0 && i < n && j >= 0 && j < m && keep(i, j); };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            if (!kept(i, j)) continue;
            const uint32_t c = uint32_t(g.q.size());
            // Corners: (i, j), (i + 1, j), (i + 1, j + 1) and (i, j), (i + 1, j + 1), (i, j + 1).
            for (Vec2 p : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)}) g.q.push_back(p);
            g.sizes.insert(g.sizes.end(), {3, 3});
            if (!kept(i, j - 1)) g.outline.push_back({c, c + 1});
            if (!kept(i + 1, j)) g.outline.push_back({c + 1, c + 2});
            if (!kept(i, j + 1)) g.outline.push_back({c + 4, c + 5});
            if (!kept(i - 1, j)) g.outline.push_back({c + 5, c + 3});
        }
    Vec2 lo{HUGE_VAL, HUGE_VAL};
    for (Vec2 p : g.q) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    for (Vec2& p : g.q) p = p - lo;
    return g;
}

TEST(AtlasBitmap, FootprintFromTheOutlineIsTheOneFromTheTriangles) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<std::function<bool(int, int)>> shapes{
        [](int, int) { return true; },                                  // a square
        [](int i, int j) { return i < 3 || j < 3; },                    // an L
        [](int i, int j) { return !(i >= 2 && i < 6 && j >= 2); },      // a U (two runs per row)
        [](int i, int j) { return (i + j) % 4 != 1 || j == 0; },        // a comb
    };
    for (int trial = 0; trial < 40; ++trial) {
        const Grid g = jittered_grid(rng, 8, 8, 0.5 + 12 * u(rng), 2 * std::numbers::pi * u(rng), shapes[trial % 4]);
        const int padding = trial % 3 * 2;
        const Footprint a = chart_footprint(g.q, g.sizes, padding, 4096);
        const Footprint b = chart_footprint(g.q, g.sizes, padding, 4096, g.outline);
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        EXPECT_EQ(a.bits, b.bits) << "trial " << trial;
        EXPECT_EQ(a.texels, b.texels);
    }
}

}  // namespace
