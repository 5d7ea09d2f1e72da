// The atlas's chart splitting (lib/uv internals): every split makes
// progress, so the flatten-and-retry loop ends.
#include "../../lib/uv/atlas_internal.h"

#include <gtest/gtest.h>

using namespace meshtex;

namespace {

// A small and a large triangle sharing an edge: the half grown from the
// small one (farthest from the area-weighted centroid) takes the large one
// too and with it the whole chart.
TEST(AtlasSplit, SplitsEvenWhenTheHalfTakesEverything) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, -0.1, 0}, {0.5, 3, 0}};
    m.add_face({0, 2, 1}), m.add_face({0, 1, 3});
    const uv::AtlasSurface s = uv::make_atlas_surface(m, "test");
    const std::vector<uv::AtlasChart> parts = uv::split_chart(s, uv::AtlasChart{{0, 1}, {}});
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].faces.size(), 1u);
    EXPECT_EQ(parts[1].faces.size(), 1u);
}

TEST(AtlasSplit, HalvesByArea) {
    // A strip of 8 unit squares: the half from one end stops at half the area.
    Mesh m;
    for (int i = 0; i <= 8; ++i) m.positions.push_back({double(i), 0, 0}), m.positions.push_back({double(i), 1, 0});
    for (uint32_t i = 0; i < 8; ++i) m.add_face({2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1});
    const uv::AtlasSurface s = uv::make_atlas_surface(m, "test");
    uv::AtlasChart all;
    for (uint32_t f = 0; f < 8; ++f) all.faces.push_back(f);
    const std::vector<uv::AtlasChart> parts = uv::split_chart(s, all);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].faces.size(), 4u);
    EXPECT_EQ(parts[1].faces.size(), 4u);
}

}  // namespace
