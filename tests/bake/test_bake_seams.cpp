// Gutters without seams: 3D points on the cube's edges, each an edge
// between two UV islands, fetched through both islands with bilinear
// filtering at mip levels 0-3, agree to within one 8-bit step with the
// default padding; without padding they do not.
#include "bake_meshes.h"

#include <meshtex/bake.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <iostream>
#include <random>

namespace meshtex {
namespace {

// UV of 3D point x on quad face f of the split cube (its sides are orthogonal).
Vec2 face_uv(const Mesh& m, size_t f, Vec3 x) {
    const uint32_t c = m.face_begin(f);
    const Vec3 p0 = m.positions[m.face_vertices[c]], p1 = m.positions[m.face_vertices[c + 1]],
               p3 = m.positions[m.face_vertices[c + 3]];
    const double s = dot(x - p0, p1 - p0) / dot(p1 - p0, p1 - p0), t = dot(x - p0, p3 - p0) / dot(p3 - p0, p3 - p0);
    auto uv = [&](uint32_t k) {
        const double* v = m.uv.value(m.uv.indices[c + k]);
        return Vec2{v[0], v[1]};
    };
    return uv(0) + (uv(1) - uv(0)) * s + (uv(3) - uv(0)) * t;
}

struct SeamPoint {
    size_t face_a, face_b;
    Vec3 x;
};

// `per_edge` random points on each of the 12 edges, away from the corners.
std::vector<SeamPoint> seam_points(const Mesh& m, int per_edge) {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> along(0.03, 0.97);
    std::vector<SeamPoint> out;
    for (size_t f = 0; f < 6; ++f)
        for (size_t g = f + 1; g < 6; ++g) {
            std::vector<uint32_t> shared;
            for (uint32_t i = 0; i < 4; ++i)
                for (uint32_t j = 0; j < 4; ++j)
                    if (m.face_vertices[m.face_begin(f) + i] == m.face_vertices[m.face_begin(g) + j])
                        shared.push_back(m.face_vertices[m.face_begin(f) + i]);
            if (shared.size() != 2) continue;
            const Vec3 a = m.positions[shared[0]], b = m.positions[shared[1]];
            for (int k = 0; k < per_edge; ++k) out.push_back({f, g, a + (b - a) * along(random)});
        }
    return out;
}

struct Jump {
    double rms = 0, max = 0;
};

Jump seam_jump(const Mesh& cube, const texture::MipMap& map, int level, const std::vector<SeamPoint>& points) {
    Jump j;
    for (const SeamPoint& p : points) {
        float a[4], b[4];
        texture::sample_level(map, level, face_uv(cube, p.face_a, p.x), texture::Wrap::Clamp, texture::Wrap::Clamp, a);
        texture::sample_level(map, level, face_uv(cube, p.face_b, p.x), texture::Wrap::Clamp, texture::Wrap::Clamp, b);
        const double d = std::abs(double(a[0]) - b[0]);
        j.rms += d * d;
        j.max = std::max(j.max, d);
    }
    j.rms = std::sqrt(j.rms / double(points.size()));
    return j;
}

// A field smooth at the scale of a level-3 texel (8 texels of the atlas,
// 0.03 units of the cube): then what the fetches measure is the gutter.
// For a texture detailed at the texel scale the two islands' texel grids
// (different phases along the seam) filter it differently with or without
// a gutter: the default marble jumps by an RMS 0.007 / 0.016 / 0.032 /
// 0.056 at levels 0-3 extended, 0.005 / 0.011 / 0.019 / 0.036 folded
// (measured with this test's points; see SeamJumpOfADetailedTexture).
constexpr const char* kSmoothField = "0.5 + 0.5*sin(3*x + 2*y + z)";

TEST(SolidBakeSeams, DefaultPaddingKeepsMipLevels0To3WithinOneStep) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture(kSmoothField, {}, texture::Space::Object, {});
    const auto points = seam_points(cube, 250);
    ASSERT_EQ(points.size(), 12u * 250u);
    const bake::BakeResult baked = bake::bake_solid(cube, texture, {});
    EXPECT_GT(baked.gutter_texels, 6u * 4u * 256u * 15u);
    const texture::MipMap map = texture::build_mipmap(baked.image);
    for (int level = 0; level <= 3; ++level) {
        const Jump j = seam_jump(cube, map, level, points);
        std::cout << "level " << level << ": jump rms " << j.rms << ", max " << j.max << "\n";
        EXPECT_LT(j.max, 1.0 / 255) << "level " << level;
    }
}

// Folding onto the adjacent face keeps level 0 within a step too, but its
// kink at the edge (the field bends round the cube) biases each island's
// bilinear fetch differently, more at coarser levels.
TEST(SolidBakeSeams, FoldedGuttersKeepLevel0WithinOneStep) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture(kSmoothField, {}, texture::Space::Object, {});
    const auto points = seam_points(cube, 100);
    bake::BakeOptions options;
    options.gutter = bake::Gutter::Fold;
    const bake::BakeResult baked = bake::bake_solid(cube, texture, options);
    EXPECT_GT(baked.folded_samples, 0u);
    const texture::MipMap map = texture::build_mipmap(baked.image);
    EXPECT_LT(seam_jump(cube, map, 0, points).max, 1.0 / 255);
    const bake::BakeResult extended = bake::bake_solid(cube, texture, {});
    EXPECT_EQ(extended.folded_samples, 0u);
    EXPECT_GT(seam_jump(cube, map, 3, points).rms,
              4 * seam_jump(cube, texture::build_mipmap(extended.image), 3, points).rms);
}

// Without gutters (pull-push only) the same fetches jump by far more than a
// step: the tests above can fail.
TEST(SolidBakeSeams, WithoutPaddingTheSeamsShow) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture(kSmoothField, {}, texture::Space::Object, {});
    const auto points = seam_points(cube, 100);
    bake::BakeOptions options;
    options.padding = 0;
    const texture::MipMap map = texture::build_mipmap(bake::bake_solid(cube, texture, options).image);
    EXPECT_GT(seam_jump(cube, map, 0, points).max, 1.0 / 255);
    EXPECT_GT(seam_jump(cube, map, 3, points).max, 4.0 / 255);
}

// The figures quoted above, for the default 6-octave marble (printed, and
// bounded loosely so a regression in either mode shows).
TEST(SolidBakeSeams, SeamJumpOfADetailedTexture) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture("marble", {}, texture::Space::Object, {});
    const auto points = seam_points(cube, 250);
    for (bake::Gutter mode : {bake::Gutter::Extend, bake::Gutter::Fold}) {
        bake::BakeOptions options;
        options.gutter = mode;
        const texture::MipMap map = texture::build_mipmap(bake::bake_solid(cube, texture, options).image);
        for (int level = 0; level <= 3; ++level) {
            const Jump j = seam_jump(cube, map, level, points);
            std::cout << (mode == bake::Gutter::Fold ? "fold" : "extend") << " level " << level << ": jump rms "
                      << j.rms << ", max " << j.max << "\n";
            EXPECT_LT(j.rms, 0.02 * (1 << level)) << "level " << level;
        }
    }
}

}  // namespace
}  // namespace meshtex
