// The atlas does not depend on the mesh's scale, position or the thread count.
#include "atlas_checks.h"

#include <meshtex/uv.h>

#include <gtest/gtest.h>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

// A bumpy sphere: enough curvature variation for a few charts and splits.
Mesh bumpy_sphere() {
    Mesh m = atlas_sphere(20, 40);
    for (Vec3& p : m.positions) p = p * (1 + 0.15 * std::sin(5 * p.x) * std::cos(4 * p.y + p.z));
    return m;
}

Mesh transformed(Mesh m, double scale, Vec3 offset) {
    for (Vec3& p : m.positions) p = p * scale + offset;
    return m;
}

void expect_same_atlas(const Mesh& a, const Mesh& b, double tolerance) {
    ASSERT_EQ(a.uv.indices, b.uv.indices);   // the same charts, vertices numbered alike
    ASSERT_EQ(a.uv.values.size(), b.uv.values.size());
    double worst = 0;
    for (size_t i = 0; i < a.uv.values.size(); ++i) worst = std::max(worst, std::abs(a.uv.values[i] - b.uv.values[i]));
    EXPECT_LE(worst, tolerance);
}

class AtlasTransform : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(AtlasTransform, GivesTheSameCharts) {
    const auto [scale, shift] = GetParam();
    Mesh reference = bumpy_sphere();
    const uv::AtlasResult r0 = uv::make_atlas(reference, {}, "reference");
    Mesh moved = transformed(bumpy_sphere(), scale, {shift, -shift, 0.5 * shift});
    const uv::AtlasResult r1 = uv::make_atlas(moved, {}, "moved");
    expect_valid_atlas(moved, r1);
    EXPECT_EQ(r0.charts, r1.charts);
    expect_same_atlas(reference, moved, 1e-6);
    EXPECT_NEAR(r1.texel_density * scale, r0.texel_density, 1e-6 * r0.texel_density);
}

INSTANTIATE_TEST_SUITE_P(ScaleAndOffset, AtlasTransform,
                         ::testing::Values(std::tuple{1e-3, 0.0}, std::tuple{1e3, 0.0}, std::tuple{1.0, 1e5},
                                           std::tuple{1e-3, 1e5}));

TEST(Atlas, SameBytesForAnyThreadCount) {
    std::vector<Mesh> results;
    for (int threads : {1, 2, 4}) {
        set_thread_count(threads);
        Mesh m = bumpy_sphere();
        uv::make_atlas(m, {}, "test");
        results.push_back(std::move(m));
    }
    set_thread_count(0);
    for (size_t i = 1; i < results.size(); ++i) {
        EXPECT_EQ(results[0].uv.indices, results[i].uv.indices);
        EXPECT_EQ(results[0].uv.values, results[i].uv.values);   // bit for bit
    }
}

// Charts split and flattened again as tasks of their own, packing with the
// four turns of a chart searched at once (atlas.cpp, atlas_pack.cpp): a
// tight stretch bound makes several splits, and the layout, its charts
// and every counter are the same for 1, 2 and 3 threads.
TEST(Atlas, SplitsAndPackingAreTheSameForAnyThreadCount) {
    std::vector<Mesh> meshes;
    std::vector<uv::AtlasResult> results;
    for (int threads : {1, 2, 3}) {
        set_thread_count(threads);
        Mesh m = atlas_sphere(40, 80);
        for (Vec3& p : m.positions) p = p * (1 + 0.2 * std::sin(7 * p.x) * std::cos(5 * p.y + 2 * p.z));
        // Unmerged and LSCM only, so that splits happen (merging has its own
        // thread test in test_atlas_merge.cpp).
        results.push_back(uv::make_atlas(
            m, {.max_stretch = 1.02, .cone_degrees = 60, .merge_stretch = 0, .arap_iterations = 0}, "test"));
        meshes.push_back(std::move(m));
    }
    set_thread_count(0);
    EXPECT_GT(results[0].stretch_splits + results[0].failed_flattenings, 4u);
    EXPECT_GT(results[0].charts, 30u);
    for (size_t i = 1; i < meshes.size(); ++i) {
        EXPECT_EQ(meshes[0].uv.indices, meshes[i].uv.indices);
        EXPECT_EQ(meshes[0].uv.values, meshes[i].uv.values);
        EXPECT_EQ(results[0].charts, results[i].charts);
        EXPECT_EQ(results[0].stretch_splits, results[i].stretch_splits);
        EXPECT_EQ(results[0].failed_flattenings, results[i].failed_flattenings);
        EXPECT_EQ(results[0].covered_texels, results[i].covered_texels);
        EXPECT_EQ(results[0].texel_density, results[i].texel_density);
    }
}

TEST(Atlas, MaxStretchBoundsEveryChart) {
    Mesh loose = bumpy_sphere(), tight = bumpy_sphere();
    // Unmerged and LSCM only: the bound on splits alone.
    const uv::AtlasOptions plain{.merge_stretch = 0, .arap_iterations = 0};
    uv::AtlasOptions loose_options = plain, tight_options = plain;
    loose_options.max_stretch = 2, loose_options.cone_degrees = 89;
    tight_options.max_stretch = 1.02, tight_options.cone_degrees = 89;
    const uv::AtlasResult a = uv::make_atlas(loose, loose_options, "loose");
    const uv::AtlasResult b = uv::make_atlas(tight, tight_options, "tight");
    expect_valid_atlas(loose, a);
    expect_valid_atlas(tight, b);
    EXPECT_GT(b.charts, a.charts);
    EXPECT_GT(b.stretch_splits, 0u);
    // Every chart within the bound: the whole layout's L2 is a mean of the
    // charts' (weighted by area, with one global scale), so it is too, up to
    // the charts' differing densities.
    EXPECT_LE(b.l2_stretch, 1.02 + 0.02);
    EXPECT_LE(b.l2_stretch, a.l2_stretch);
}

}  // namespace
