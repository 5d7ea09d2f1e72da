// The packer's scale search and its threads (lib/uv internals), on charts
// built here: flat patches of quads of random sizes and shapes, each its own
// chart with its positions as UVs. The search that starts at 3/4 of the area
// bound packs at the same or a larger scale (so the same or higher
// utilisation) than plain bisection from 1/2, with fewer trial scales; the
// layout is the same bit for bit for any thread count.
#include "../../lib/uv/atlas_internal.h"

#include <meshtex/core.h>

#include <gtest/gtest.h>

#include <random>

using namespace meshtex;
using namespace meshtex::uv;

namespace {

struct Fixture {
    Mesh mesh;
    std::vector<AtlasChart> charts;
};

// `count` patches, each a w x h grid of quads of a random cell size (some
// with a notch, so not every chart is a rectangle), 1 apart in x.
Fixture patches(uint32_t seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> cells(1, 7);
    std::uniform_real_distribution<double> size(0.05, 1.0);
    Fixture fx;
    double x0 = 0;
    for (int k = 0; k < count; ++k) {
        const int w = cells(rng), h = cells(rng);
        const double s = size(rng);
        const bool notch = w > 2 && h > 2 && k % 3 == 0;
        const uint32_t base = uint32_t(fx.mesh.positions.size());
        for (int j = 0; j <= h; ++j)
            for (int i = 0; i <= w; ++i) fx.mesh.positions.push_back({x0 + s * i, s * j, 0});
        AtlasChart chart;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                if (notch && i == w - 1 && j == h - 1) continue;
                const uint32_t c = base + uint32_t(j * (w + 1) + i);
                chart.faces.push_back(uint32_t(fx.mesh.face_count()));
                fx.mesh.add_face({c, c + 1, c + uint32_t(w) + 2, c + uint32_t(w) + 1});
                for (uint32_t v : {c, c + 1, c + uint32_t(w) + 2, c + uint32_t(w) + 1})
                    chart.uv.push_back({fx.mesh.positions[v].x - x0, fx.mesh.positions[v].y});
            }
        fx.charts.push_back(std::move(chart));
        x0 += s * w + 1;
    }
    return fx;
}

struct Packed {
    double scale = 0;
    PackTrials trials;
    std::vector<std::vector<Vec2>> uv;
};

Packed pack(const Fixture& fx, PackSearch search, int resolution = 512, int padding = 2) {
    Packed out;
    std::vector<AtlasChart> charts = fx.charts;
    out.scale = pack_charts(charts, fx.mesh, resolution, padding, 0, search, &out.trials);
    for (const AtlasChart& c : charts) out.uv.push_back(c.uv);
    return out;
}

TEST(AtlasSearch, FirstGuessPacksAtLeastAsTightlyWithFewerTrials) {
    for (uint32_t seed = 1; seed <= 6; ++seed) {
        const Fixture fx = patches(seed, 10 + 8 * int(seed));
        const Packed plain = pack(fx, PackSearch::Plain), guess = pack(fx, PackSearch::FromGuess);
        // Utilisation goes with the square of the scale: the same charts.
        EXPECT_GE(guess.scale, plain.scale) << "seed " << seed;
        EXPECT_LT(guess.trials.scales, plain.trials.scales) << "seed " << seed;
        EXPECT_EQ(plain.trials.scales, 12u);   // 12 halvings from 1/2
        EXPECT_LE(guess.trials.scales, 12u);   // 3/4, then 1/2 only when 3/4 does not fit
    }
}

TEST(AtlasSearch, SameLayoutForAnyThreadCount) {
    const Fixture fx = patches(42, 60);
    std::vector<Packed> results;
    for (int threads : {1, 2, 3}) {
        set_thread_count(threads);
        results.push_back(pack(fx, PackSearch::FromGuess));
    }
    set_thread_count(0);
    for (size_t i = 1; i < results.size(); ++i) {
        EXPECT_EQ(results[0].scale, results[i].scale);
        EXPECT_EQ(results[0].uv, results[i].uv);   // bit for bit
    }
}

TEST(AtlasSearch, GivenDensityIsOneTrial) {
    const Fixture fx = patches(5, 20);
    std::vector<AtlasChart> charts = fx.charts;
    PackTrials trials;
    const double fitted = pack(fx, PackSearch::FromGuess).scale;
    EXPECT_EQ(pack_charts(charts, fx.mesh, 512, 2, 0.5 * fitted, PackSearch::FromGuess, &trials), 0.5 * fitted);
    EXPECT_EQ(trials.scales, 1u);
}

}  // namespace
