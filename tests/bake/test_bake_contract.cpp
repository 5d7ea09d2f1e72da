// The bake's contract beyond accuracy: renderer agreement, thread-count
// independence, the tolerance knob, hole filling and errors (the texture's
// own specification is tested in tests/texture/test_solid_texture.cpp).
#include "bake_meshes.h"

#include <meshtex/bake.h>
#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace meshtex {
namespace {

using ::testing::HasSubstr;

// The status and message of the Error `f` throws.
std::pair<ExitStatus, std::string> error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return {e.status(), e.what()};
    }
    return {ExitStatus::Success, ""};
}

TEST(SolidBakeRender, BakedTextureRendersLikeThePerPixelSolidTexture) {
    const Mesh sphere = testing::uv_sphere();
    const texture::SolidTexture texture("marble", texture::parse_ramp("marble"), texture::Space::Object, {});
    const bake::BakeResult baked = bake::bake_solid(sphere, texture, {});
    ASSERT_EQ(baked.image.channels, 3);
    const texture::MipMap albedo = texture::build_mipmap(baked.image);
    render::RenderOptions options;
    options.width = options.height = 256;
    options.background = {0, 0, 0};
    options.albedo = &albedo;
    // 4 x 4 samples per pixel in both: at one sample the per-pixel texture's
    // frequency clamping and the mip pyramid's box blur differently (27.6 dB
    // measured), which says nothing about the bake.
    options.samples = 16;
    options.sampler.filter = texture::MipFilter::Anisotropic;
    const Image from_bake = render::render(sphere, options).image;
    options.albedo = nullptr;
    options.solid = &texture;
    const Image direct = render::render(sphere, options).image;
    double sum = 0;
    size_t pixels = 0;
    for (size_t p = 0; p < direct.pixels.size(); p += 3) {
        if (direct.pixels[p] == 0 && direct.pixels[p + 1] == 0 && direct.pixels[p + 2] == 0) continue;
        for (int k = 0; k < 3; ++k) {
            const double d = imageops::linear_to_srgb(from_bake.pixels[p + k]) - imageops::linear_to_srgb(direct.pixels[p + k]);
            sum += d * d;
        }
        ++pixels;
    }
    ASSERT_GT(pixels, 10000u);
    const double db = testing::psnr(std::sqrt(sum / double(3 * pixels)));
    std::cout << "render of the bake vs --solid, 256x256, sRGB: " << db << " dB over " << pixels << " pixels\n";
    EXPECT_GE(db, 40);   // 43.8 dB measured
}

TEST(SolidBakeContract, SameTexelsForOneAndTwoThreads) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture("wood", texture::parse_ramp("wood"), texture::Space::Normalised,
                                     bounding_box(cube.positions));
    bake::BakeOptions options{.width = 200, .height = 136, .tolerance = 0.01};
    set_thread_count(1);
    const bake::BakeResult one = bake::bake_solid(cube, texture, options);
    set_thread_count(2);
    const bake::BakeResult two = bake::bake_solid(cube, texture, options);
    set_thread_count(0);
    ASSERT_EQ(one.image.pixels.size(), two.image.pixels.size());
    EXPECT_TRUE(std::equal(one.image.pixels.begin(), one.image.pixels.end(), two.image.pixels.begin()));
    EXPECT_EQ(one.samples, two.samples);
    EXPECT_EQ(one.error_estimate, two.error_estimate);
    EXPECT_EQ(one.folded_samples, two.folded_samples);
}

TEST(SolidBakeContract, ToleranceBuysSamplesUntilTheEstimateMeetsIt) {
    const Mesh sphere = testing::uv_sphere(32, 16);
    const texture::SolidTexture texture("marble", {}, texture::Space::Object, {});
    const bake::BakeOptions coarse{.width = 128, .height = 128, .tolerance = 0.5};
    const bake::BakeResult loose = bake::bake_solid(sphere, texture, coarse);
    EXPECT_EQ(loose.samples, 1);
    bake::BakeOptions fine = coarse;
    fine.tolerance = 0.003;
    const bake::BakeResult tight = bake::bake_solid(sphere, texture, fine);
    EXPECT_GT(tight.samples, 1);
    EXPECT_LE(tight.error_estimate, 0.003);
    EXPECT_GT(loose.error_estimate, tight.error_estimate);
    EXPECT_GT(tight.probe_texels, 1000u);
}

TEST(SolidBakeContract, EveryTexelIsSetAndFinite) {
    const Mesh cube = testing::split_cube();
    const texture::SolidTexture texture("granite", {}, texture::Space::Object, {});
    const bake::BakeResult baked = bake::bake_solid(cube, texture, {.width = 128, .height = 128, .padding = 2});
    EXPECT_GT(baked.filled_texels, 0u);
    EXPECT_GT(baked.gutter_texels, 0u);
    EXPECT_EQ(baked.covered_texels + baked.gutter_texels + baked.filled_texels, 128u * 128u);
    for (float v : baked.image.pixels) ASSERT_TRUE(std::isfinite(v));
}

TEST(SolidBakeErrors, MeshWithoutUvsIsInvalidInput) {
    Mesh mesh = testing::split_cube();
    mesh.uv = {2, {}, {}};
    const texture::SolidTexture texture("marble", {}, texture::Space::Object, {});
    auto [status, message] = error_of([&] { bake::bake_solid(mesh, texture, {}, "flat.obj"); });
    EXPECT_EQ(status, ExitStatus::InvalidInput);
    EXPECT_THAT(message, HasSubstr("no UV"));
}

TEST(SolidBakeErrors, BadOptionsAreUsageErrors) {
    EXPECT_EQ(error_of([] { bake::check_bake_options({.samples = 0}); }).first, ExitStatus::Usage);
    EXPECT_EQ(error_of([] { bake::check_bake_options({.width = 0}); }).first, ExitStatus::Usage);
    EXPECT_EQ(error_of([] { bake::check_bake_options({.padding = -1}); }).first, ExitStatus::Usage);
    EXPECT_EQ(error_of([] { bake::check_bake_options({.tolerance = NAN}); }).first, ExitStatus::Usage);
}

}  // namespace
}  // namespace meshtex
