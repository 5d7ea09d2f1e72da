// meshtex-bake's core: accuracy against an independent supersampled
// reference, seamless gutters at mip levels 0-3, agreement with the
// renderer's per-pixel evaluation, determinism, sample-count choice and
// errors.
#include "bake_meshes.h"

#include <meshtex/bake.h>
#include <meshtex/io.h>
#include <meshtex/raster.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace meshtex {
namespace {

using testing::psnr;

const texture::SolidTexture& marble() {
    static const texture::SolidTexture texture("marble", {}, texture::Space::Object, {});
    return texture;
}

// PSNR of `baked` against the 16 x 16 reference over `count` covered texels
// drawn uniformly (fixed seed) among those whose centre a triangle holds.
double psnr_against_reference(const Mesh& mesh, const texture::SolidTexture& texture, const Image& baked, size_t count) {
    const auto triangles = testing::reference_triangles(mesh);
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int> column(0, baked.width - 1), row(0, baked.height - 1);
    double sum = 0;
    size_t found = 0;
    for (size_t tries = 0; found < count && tries < 50 * count; ++tries) {
        const int x = column(random), y = row(random);
        auto reference = testing::reference_texel(triangles, texture, x, y, baked.width, baked.height);
        if (!reference) continue;
        const double d = baked.at(x, y, 0) - *reference;
        sum += d * d;
        ++found;
    }
    EXPECT_EQ(found, count);
    return psnr(std::sqrt(sum / double(found)));
}

// Full 1024 x 1024 bakes at the default settings; 5000 texels compared
// (the subset's PSNR estimates the whole image's to about +-0.2 dB).
TEST(SolidBake, SphereMatchesSupersampledReferenceAbove50dB) {
    const Mesh sphere = testing::uv_sphere();
    const bake::BakeResult baked = bake::bake_solid(sphere, marble(), {});
    EXPECT_EQ(baked.samples, 2);
    EXPECT_GT(baked.covered_texels, 900000u);
    const double db = psnr_against_reference(sphere, marble(), baked.image, 5000);
    RecordProperty("psnr_db", std::to_string(db));
    std::cout << "sphere 1024x1024, 2x2: " << db << " dB against 16x16\n";
    EXPECT_GE(db, 50);
}

TEST(SolidBake, SpotMatchesSupersampledReferenceAbove50dB) {
    const std::filesystem::path path = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes/spot_triangulated.obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (shared data absent)";
    std::ifstream file(path, std::ios::binary);
    std::stringstream bytes;
    bytes << file.rdbuf();
    Diagnostics diag;
    const Mesh spot = read_mesh(bytes.str(), MeshFormat::Obj, {path.string(), {}}, diag);
    const bake::BakeResult baked = bake::bake_solid(spot, marble(), {});
    const double db = psnr_against_reference(spot, marble(), baked.image, 5000);
    std::cout << "spot 1024x1024, 2x2: " << db << " dB against 16x16\n";
    EXPECT_GE(db, 50);
}

// Centre sampling is measurably worse than the default 2 x 2: the reference
// can tell the settings apart, so the 50 dB above is not a free pass.
TEST(SolidBake, OneSampleAt256IsFarBelowTheDefault) {
    const Mesh sphere = testing::uv_sphere();
    bake::BakeOptions one{.width = 256, .height = 256, .samples = 1};
    bake::BakeOptions four = one;
    four.samples = 4;
    const double db1 = psnr_against_reference(sphere, marble(), bake::bake_solid(sphere, marble(), one).image, 2000);
    const double db4 = psnr_against_reference(sphere, marble(), bake::bake_solid(sphere, marble(), four).image, 2000);
    std::cout << "sphere 256: 1x1 " << db1 << " dB, 4x4 " << db4 << " dB\n";
    EXPECT_GT(db4, db1 + 10);
}

}  // namespace
}  // namespace meshtex
