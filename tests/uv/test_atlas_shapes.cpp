// meshtex-atlas on shapes built in code: closed and annular surfaces must be
// cut, degenerate and non-manifold input must still give a valid atlas.
#include "atlas_checks.h"

#include <meshtex/uv.h>

#include <gtest/gtest.h>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

uv::AtlasResult atlas(Mesh& m, uv::AtlasOptions options = {}) { return uv::make_atlas(m, options, "test"); }

TEST(Atlas, CubeGetsOneChartPerSide) {
    Mesh m = atlas_cube();
    // Unmerged: merging unfolds neighbouring sides into nets (test_atlas_merge.cpp).
    const uv::AtlasResult r = atlas(m, {.merge_stretch = 0});
    expect_valid_atlas(m, r);
    EXPECT_EQ(r.charts, 6u);   // 90 degrees between sides, beyond the 60 degree cone
    // Squares flatten isometrically.
    EXPECT_NEAR(r.l2_stretch, 1, 1e-9);
    EXPECT_NEAR(r.linf_stretch, 1, 1e-9);
    // Six equal squares in a skyline: two rows of three or three of two.
    EXPECT_GT(r.utilisation, 0.5);
}

TEST(Atlas, ClosedSphereIsCut) {
    Mesh m = atlas_sphere(16, 32);
    const uv::AtlasResult r = atlas(m);
    expect_valid_atlas(m, r);
    EXPECT_GE(r.charts, 2u);
    EXPECT_LT(r.charts, 40u);
    EXPECT_EQ(r.failed_flattenings, 0u);
    EXPECT_LT(r.l2_stretch, 1.1);
    EXPECT_GT(r.utilisation, 0.4);
}

TEST(Atlas, TubeIsCut) {
    Mesh m = atlas_tube(4, 24);
    const uv::AtlasResult r = atlas(m, {.cone_degrees = 90});
    // The 90 degree cone would take the whole half tube; the disk rule must
    // still cut the annulus.
    expect_valid_atlas(m, r);
    EXPECT_GE(r.charts, 2u);
    // The disk rule cut it, not a rejected flattening and its retry.
    EXPECT_EQ(r.failed_flattenings, 0u);
}

// A flat washer: one normal everywhere, so only the disk rule stops a chart
// from closing around the hole.
Mesh washer(int segments) {
    Mesh m;
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * std::numbers::pi * i / segments;
        m.positions.push_back({std::cos(a), std::sin(a), 0});
        m.positions.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
    }
    for (int i = 0; i < segments; ++i) {
        const uint32_t j = uint32_t((i + 1) % segments);
        m.add_face({uint32_t(2 * i), uint32_t(2 * i + 1), 2 * j + 1, 2 * j});
    }
    return m;
}

TEST(Atlas, FlatAnnulusIsCutByTheDiskRule) {
    Mesh m = washer(32);
    const uv::AtlasResult r = atlas(m);
    expect_valid_atlas(m, r);
    EXPECT_EQ(r.failed_flattenings, 0u);   // CGAL never saw the annulus
    EXPECT_LE(r.charts, 2u);
    EXPECT_LT(r.l2_stretch, 1.1);
}

TEST(Atlas, NearClosedDiskIsValid) {
    Mesh m = atlas_sphere(16, 32, true);
    const uv::AtlasResult r = atlas(m, {.max_stretch = 4, .cone_degrees = 90});
    expect_valid_atlas(m, r);
}

TEST(Atlas, FlatGridIsOneIsometricChart) {
    Mesh m = atlas_grid(8);
    const uv::AtlasResult r = atlas(m);
    expect_valid_atlas(m, r);
    EXPECT_EQ(r.charts, 1u);
    EXPECT_NEAR(r.l2_stretch, 1, 1e-6);
    // One square of 1024 - 2 * padding texels a side, at most.
    EXPECT_GT(r.utilisation, 0.95);
    EXPECT_LE(r.utilisation, 1.0);
}

TEST(Atlas, ZeroAreaFaceGetsItsOwnValidChart) {
    Mesh m = atlas_grid(4);
    const uint32_t a = 0, b = 1, c = 2;   // collinear on the bottom edge
    m.add_face({a, c, b});
    const uv::AtlasResult r = atlas(m);
    expect_valid_atlas(m, r);
    EXPECT_EQ(r.degenerate_faces, 1u);
    EXPECT_EQ(r.charts, 2u);
    // Its UV triangle has area: a sampler can still tell its corners apart.
    const uint32_t f = uint32_t(m.face_count() - 1), c0 = m.face_begin(f);
    const Vec2 p = corner_uv(m, c0), q = corner_uv(m, c0 + 1), s = corner_uv(m, c0 + 2);
    EXPECT_GT(cross2(q - p, s - p), 0);
}

TEST(Atlas, NonManifoldFanSplitsAtTheSharedEdge) {
    // Three triangles on the edge (0, 1), each a different way.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0.2}, {0.5, 0, 1}};
    m.add_face({0, 1, 2}), m.add_face({1, 0, 3}), m.add_face({0, 1, 4});
    const uv::AtlasResult r = atlas(m, {.cone_degrees = 90});
    expect_valid_atlas(m, r);
    EXPECT_EQ(r.charts, 3u);   // no chart grows across a non-manifold edge
}

TEST(Atlas, ExistingUvsNeedReplace) {
    Mesh m = atlas_cube();
    atlas(m);
    EXPECT_THROW(atlas(m), Error);
    try {
        atlas(m);
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
        EXPECT_STREQ(e.what(), "the mesh already has UVs; pass uv::AtlasOptions::replace to overwrite them");
        EXPECT_EQ(e.parameters(), std::vector<std::string>{"uv::AtlasOptions::replace"});
    }
    EXPECT_NO_THROW(atlas(m, {.replace = true}));
}

TEST(Atlas, RejectsMeshesWithoutArea) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.add_face({0, 1, 2});
    try {
        atlas(m);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "test");
    }
}

TEST(Atlas, RejectsBadOptionsNamingTheField) {
    Mesh m = atlas_cube();
    const std::pair<uv::AtlasOptions, std::string> cases[] = {
        {{.resolution = 8}, "uv::AtlasOptions::resolution 8 is outside [16, 16384]"},
        {{.padding = -1}, "uv::AtlasOptions::padding -1 is outside [0, resolution / 8 = 128]"},
        {{.max_stretch = 0.5}, "uv::AtlasOptions::max_stretch must be finite and >= 1"},
        {{.cone_degrees = 0}, "uv::AtlasOptions::cone_degrees must be in (0, 90] degrees"},
        {{.texel_density = -1}, "uv::AtlasOptions::texel_density must be finite and >= 0"},
    };
    for (const auto& [o, message] : cases) {
        try {
            atlas(m, o);
            ADD_FAILURE() << "accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage);
            EXPECT_EQ(e.what(), message);
            ASSERT_EQ(e.parameters().size(), 1u);
            EXPECT_EQ(message.substr(0, e.parameters()[0].size()), e.parameters()[0]);
        }
    }
}

TEST(Atlas, TexelDensityIsHonouredOrRefused) {
    Mesh m = atlas_cube();
    uv::AtlasResult r = atlas(m, {.texel_density = 100});
    expect_valid_atlas(m, r);
    EXPECT_DOUBLE_EQ(r.texel_density, 100);
    // A unit square at 100 texels per unit covers about 100^2 texel centres.
    EXPECT_NEAR(double(r.covered_texels), 6 * 100.0 * 100.0, 6 * 4 * 100.0);
    Mesh big = atlas_cube();
    try {
        atlas(big, {.texel_density = 2000});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
        EXPECT_EQ(e.parameters(), std::vector<std::string>{"uv::AtlasOptions::texel_density"});
    }
}

TEST(Atlas, PaddingSeparatesCharts) {
    // Every pair of cube sides, dilated by padding - 0.5 texels, stays apart:
    // the independent overlap check at the atlas resolution after dilation
    // is approximated by checking the UV boxes' gaps.
    Mesh m = atlas_cube();
    const int resolution = 256, padding = 6;
    atlas(m, {.resolution = resolution, .padding = padding, .merge_stretch = 0});   // one chart per side
    std::vector<std::array<double, 4>> boxes;
    for (size_t f = 0; f < m.face_count(); ++f) {
        std::array<double, 4> b{1e9, 1e9, -1e9, -1e9};
        for (uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c) {
            const Vec2 p = corner_uv(m, c) * resolution;
            b = {std::min(b[0], p.x), std::min(b[1], p.y), std::max(b[2], p.x), std::max(b[3], p.y)};
        }
        EXPECT_GE(b[0], padding - 1e-9);
        EXPECT_GE(b[1], padding - 1e-9);
        EXPECT_LE(b[2], resolution - padding + 1e-9);
        EXPECT_LE(b[3], resolution - padding + 1e-9);
        boxes.push_back(b);
    }
    for (size_t i = 0; i < boxes.size(); ++i)
        for (size_t j = i + 1; j < boxes.size(); ++j) {
            const double gap = std::max({boxes[j][0] - boxes[i][2], boxes[i][0] - boxes[j][2], boxes[j][1] - boxes[i][3],
                                         boxes[i][1] - boxes[j][3]});
            EXPECT_GE(gap, 2 * padding - 1e-9) << i << " " << j;
        }
}

}  // namespace
