// Latitude-longitude maps (y up, OpenImageIO's convention) and the
// procedural sky: known directions to documented UVs and texels, the seam,
// the poles, and the sky's colours, continuity and sun disc.
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace meshtex;
using texture::MipFilter;
using texture::SampleOptions;

namespace {

void expect_uv(Vec3 r, double u, double v) {
    Vec2 uv = texture::equirect_uv(r);
    EXPECT_NEAR(uv.x, u, 1e-12) << r.x << "," << r.y << "," << r.z;
    EXPECT_NEAR(uv.y, v, 1e-12) << r.x << "," << r.y << "," << r.z;
}

SampleOptions bilinear() {
    SampleOptions o;
    o.filter = MipFilter::Bilinear;
    return o;
}

}  // namespace

TEST(TextureEquirect, KnownDirectionsMapToTheDocumentedUv) {
    expect_uv({0, 0, 1}, 0.5, 0.5);     // +z: the centre
    expect_uv({1, 0, 0}, 0.25, 0.5);    // +x: a quarter across
    expect_uv({-1, 0, 0}, 0.75, 0.5);   // -x: three quarters
    EXPECT_NEAR(texture::equirect_uv({0, 1, 0}).y, 1, 1e-12);            // +y: the top row, any u
    EXPECT_NEAR(texture::equirect_uv({0, -2, 0}).y, 0, 1e-12);           // -y: the bottom row
    expect_uv({1, std::sqrt(2.0), 1}, 0.5 - 1.0 / 8, 0.75);              // 45 degrees up, between +x and +z
    Vec2 back = texture::equirect_uv({0, 0, -1});                        // -z: the seam
    EXPECT_NEAR(std::abs(back.x - 0.5), 0.5, 1e-12);
    EXPECT_NEAR(back.y, 0.5, 1e-12);
}

TEST(TextureEquirect, LookupsReadTheDocumentedTexels) {
    // 10 x 5: +x (u = 0.25) and -x (u = 0.75) fall on the centres of texels
    // 2 and 7 of row 2 (v = 0.5); +z (u = 0.5) between texels 4 and 5; -z on
    // the seam between texels 9 and 0; the top and bottom rows are the poles.
    Image image(10, 5, 1);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 10; ++i) image.at(i, j, 0) = j == 0 ? 7.0f : j == 4 ? -7.0f : float(i + 10 * j);
    texture::EquirectEnvironment env(texture::build_mipmap(image), bilinear());
    EXPECT_NEAR(env.radiance({1, 0, 0}).x, 22, 1e-5);
    EXPECT_NEAR(env.radiance({-1, 0, 0}).x, 27, 1e-5);
    EXPECT_NEAR(env.radiance({0, 0, 1}).x, 24.5, 1e-5);
    EXPECT_NEAR(env.radiance({0, 0, -1}).x, (29 + 20) / 2.0, 1e-5);   // wraps across the seam
    EXPECT_NEAR(env.radiance({0.03, 1, 0.02}).y, 7, 1e-5);   // above row 0 centre; grey: all three channels
    EXPECT_NEAR(env.radiance({0, 1, 0}).z, 7, 1e-5);
    EXPECT_NEAR(env.radiance({0, -1, 0}).x, -7, 1e-5);
}

TEST(TextureEquirect, FootprintsNearThePolesStayFinite) {
    Image image(64, 32, 3);
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 64; ++i)
            for (int c = 0; c < 3; ++c) image.at(i, j, c) = float((i + j + c) % 3);
    SampleOptions o;
    o.filter = MipFilter::Anisotropic;
    texture::EquirectEnvironment env(texture::build_mipmap(image), o);
    for (Vec3 r : {Vec3{0, 1, 0}, Vec3{1e-9, 1, 0}, Vec3{0.01, -1, 0.02}, Vec3{1, 0, 0}}) {
        Vec3 c = env.radiance(r, {0.01, 0, 0}, {0, 0, 0.01});
        EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
        EXPECT_GE(c.x, 0);
        EXPECT_LE(c.x, 2);
    }
}

TEST(TextureSky, GradientHasTheDocumentedColours) {
    texture::SkyOptions o;
    o.sun_direction = {1, 0.2, 0};
    texture::SkyEnvironment sky(o);
    auto expect_colour = [](Vec3 got, Vec3 expected, const char* what) {
        EXPECT_NEAR(got.x, expected.x, 1e-12) << what;
        EXPECT_NEAR(got.y, expected.y, 1e-12) << what;
        EXPECT_NEAR(got.z, expected.z, 1e-12) << what;
    };
    expect_colour(sky.radiance({0, 5, 0}), o.zenith, "zenith");
    expect_colour(sky.radiance({-1, 0, 0}), o.horizon, "horizon");
    expect_colour(sky.radiance({0, -1, 0}), o.ground, "nadir");
    expect_colour(sky.radiance({0, -0.1, -1}), o.ground, "below the blend band");
    // 30 degrees up: weight 1 - (1 - 0.5)^2 = 0.75.
    Vec3 mid = sky.radiance({0, 0.5, -std::sqrt(0.75)});
    expect_colour(mid, o.horizon + (o.zenith - o.horizon) * 0.75, "30 degrees");
}

TEST(TextureSky, GradientIsContinuousThroughTheHorizon) {
    texture::SkyEnvironment sky;
    Vec3 previous = sky.radiance({0, -0.1, -1});
    for (double y = -0.1; y <= 0.1; y += 1e-4) {
        Vec3 c = sky.radiance({0, y, -1});
        EXPECT_LT(length(c - previous), 0.01) << y;
        previous = c;
    }
}

TEST(TextureSky, SunDiscHasItsRadiusAndASoftEdge) {
    texture::SkyOptions o;
    o.sun_direction = {0, 1, 1};
    o.sun_radius = 0.05;
    texture::SkyEnvironment sky(o), no_sun([&] {
        texture::SkyOptions dark = o;
        dark.sun = {0, 0, 0};
        return dark;
    }());
    auto at_angle = [](double a) {   // rotated from the sun towards the zenith
        double base = std::numbers::pi / 4 + a;
        return Vec3{0, std::sin(base), std::cos(base)};
    };
    Vec3 centre = sky.radiance({0, 1, 1}), background = no_sun.radiance({0, 1, 1});
    EXPECT_NEAR(centre.x - background.x, o.sun.x, 1e-9);
    EXPECT_NEAR((sky.radiance(at_angle(0.9 * o.sun_radius)) - no_sun.radiance(at_angle(0.9 * o.sun_radius))).y, o.sun.y, 1e-9);
    EXPECT_NEAR((sky.radiance(at_angle(o.sun_radius)) - no_sun.radiance(at_angle(o.sun_radius))).y, o.sun.y / 2, 1e-6);
    EXPECT_EQ((sky.radiance(at_angle(1.1 * o.sun_radius)) - no_sun.radiance(at_angle(1.1 * o.sun_radius))).y, 0);
    // A footprint wider than the edge softens it: light leaks past 1.1 r.
    Vec3 wide = sky.radiance(at_angle(1.1 * o.sun_radius), {0.2, 0, 0}, {0, 0, 0});
    EXPECT_GT((wide - no_sun.radiance(at_angle(1.1 * o.sun_radius))).y, 1);
}

TEST(TextureEquirect, WideFootprintsReturnTheMeanOfTheirRegion) {
    // Black for u < 0.5, white beyond: a point one texel into the white
    // half reads white through a narrow footprint, a blend through one 16
    // texels wide, and the map's mean through one wider than the map.
    Image image(64, 32, 1);
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 64; ++i) image.at(i, j, 0) = i < 32 ? 0.0f : 1.0f;
    texture::EquirectEnvironment env(texture::build_mipmap(image));   // trilinear
    const double phi = (33.5 / 64 - 0.5) * 2 * std::numbers::pi;      // u = 33.5 / 64: texel 33's centre
    const Vec3 r{-std::sin(phi), 0, std::cos(phi)}, along_u{-std::cos(phi), 0, -std::sin(phi)};
    EXPECT_EQ(env.radiance(r, along_u * 1e-6, {}).x, 1);
    const double quarter_turn = std::numbers::pi / 2;   // du = 0.25: 16 texels
    const double blend = env.radiance(r, along_u * quarter_turn, {}).x;
    EXPECT_GT(blend, 0.3);
    EXPECT_LT(blend, 0.8);
    EXPECT_NEAR(env.radiance(r, along_u * (4 * std::numbers::pi), {}).x, 0.5, 1e-6);
    EXPECT_NEAR(env.radiance(r, {}, along_u * (4 * std::numbers::pi)).x, 0.5, 1e-6);
}

TEST(EnvironmentFromImage, TheAspectChoosesTheLayout) {
    const auto latlong = texture::environment_from_image(Image(8, 4, 3), {}, "env.exr");
    EXPECT_NE(dynamic_cast<const texture::EquirectEnvironment*>(latlong.get()), nullptr);
    for (Image cross : {Image(8, 6, 3), Image(6, 8, 3)}) {
        const auto cube = texture::environment_from_image(cross, {}, "env.exr");
        EXPECT_NE(dynamic_cast<const texture::CubeEnvironment*>(cube.get()), nullptr) << cross.width;
    }
}

TEST(EnvironmentFromImage, AnyOtherAspectIsInvalidInputNamingTheFile) {
    try {
        texture::environment_from_image(Image(8, 8, 3), {}, "odd.png");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "odd.png");
        EXPECT_STREQ(e.what(), "8x8: an environment is a 2:1 latitude-longitude map or a 4:3 or 3:4 cube cross");
    }
}

// The studio: a floor whose checker is box-filtered over the footprint, a
// horizon that joins it to the sky without a step, and a key light box.
TEST(StudioEnvironment, FilteredFloorMatchesASupersampledFloor) {
    const texture::StudioEnvironment studio;
    const texture::StudioOptions o;
    // Reference: the mean of 64 x 64 point samples across the footprint
    // (zero derivatives: the unfiltered checker) against one filtered lookup.
    for (const Vec3 r : {Vec3{0.31, -0.8, 0.2}, Vec3{-0.5, -0.45, 0.62}, Vec3{0.05, -1, -0.07}}) {
        for (const double width : {0.01, 0.08, 0.4}) {
            const Vec3 dx{width, 0, 0}, dz{0, 0, width};
            Vec3 mean{0, 0, 0};
            constexpr int kSide = 64;
            for (int j = 0; j < kSide; ++j)
                for (int i = 0; i < kSide; ++i)
                    mean = mean + studio.radiance(r + dx * ((i + 0.5) / kSide - 0.5) + dz * ((j + 0.5) / kSide - 0.5));
            mean = mean * (1.0 / (kSide * kSide));
            const Vec3 filtered = studio.radiance(r, dx, dz);
            // Within a tenth of the checker's step: the filter is a box in
            // floor coordinates, the reference a box in directions.
            EXPECT_NEAR(filtered.y, mean.y, 0.1 * o.checker_contrast * o.ground.y) << r.x << " " << width;
        }
    }
    // A footprint of many squares: the floor's mean, exactly.
    const Vec3 far = studio.radiance({0, -1, 0}, {20, 0, 0}, {0, 0, 20});
    EXPECT_NEAR(far.y, o.ground.y * (1 - o.checker_contrast / 2), 1e-9);
}

TEST(StudioEnvironment, HorizonIsContinuousAndTheKeyLightIsBright) {
    const texture::StudioEnvironment studio;
    const texture::StudioOptions o;
    for (double x = -1; x <= 1; x += 0.25) {
        const Vec3 below = studio.radiance({x, -1e-5, 1}), above = studio.radiance({x, 1e-5, 1});
        EXPECT_NEAR(below.y, above.y, 0.01);
    }
    // The floor reads darker than the sky at the horizon, the key brighter than anything else.
    EXPECT_LT(studio.radiance({0.2, -0.7, 0.6}).y, 0.5 * studio.radiance({0.2, 0.05, 0.9}).y);
    EXPECT_GT(studio.radiance(o.key_direction).y, 2.5);
    EXPECT_LT(studio.radiance({0.45, 0.75, -0.5}).y, 1.5);   // opposite the key, above the fill
}
