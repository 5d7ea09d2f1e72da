// Preview shading against analytic values: Lambert plus ambient (and the
// normalised Blinn-Phong highlight) on a plane, albedo texels reproduced
// 1:1, thread independence, the debug views.
#include "render_scenes.h"

#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace meshtex;
using namespace render_test;

namespace {

// A plane facing the camera, lit at 36.87 degrees from its normal (N.L = 0.8).
render::RenderOptions plane_options() {
    render::RenderOptions o;
    o.width = o.height = 65;
    o.camera = front_camera(2);
    o.light = {0.6, 0, 0.8};
    o.base_colour = {0.5, 0.25, 1.0};
    return o;
}

TEST(RenderShading, PlaneFacingTheLightIsLambertPlusAmbient) {
    render::RenderOptions o = plane_options();
    o.specular = 0;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    const double k = o.ambient + o.diffuse * 0.8;
    const Vec3 c = pixel(r.image, 32, 32);
    EXPECT_NEAR(c.x, 0.5 * k, 1e-6);
    EXPECT_NEAR(c.y, 0.25 * k, 1e-6);
    EXPECT_NEAR(c.z, 1.0 * k, 1e-6);
    // Flat normals and a directional light: the same value everywhere the
    // plane is, up to the view vector, which only the highlight reads.
    EXPECT_NEAR(pixel(r.image, 0, 0).x, 0.5 * k, 1e-6);
    EXPECT_EQ(r.triangles, 2u);
}

TEST(RenderShading, HighlightIsNormalisedBlinnPhong) {
    render::RenderOptions o = plane_options();
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    // At the image centre V = (0, 0, 1); H = normalize(L + V).
    const Vec3 l{0.6, 0, 0.8}, v{0, 0, 1};
    const Vec3 h = (l + v) * (1 / length(l + v));
    const double highlight = o.specular * (o.shininess + 8) / (8 * std::numbers::pi) * std::pow(h.z, o.shininess);
    const double k = o.ambient + o.diffuse * 0.8;
    EXPECT_NEAR(pixel(r.image, 32, 32).y, 0.25 * k + highlight, 1e-6);
    EXPECT_GT(highlight, 0.01);   // the test means something
}

// Whole exponents take repeated squaring in the shader, others std::pow:
// odd ones and one past a power of two exercise every bit of the former.
TEST(RenderShading, HighlightFollowsWholeAndFractionalExponents) {
    for (double shininess : {1.0, 7.0, 20.5, 33.0, 65.0}) {
        render::RenderOptions o = plane_options();
        o.shininess = shininess;
        const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
        const Vec3 l{0.6, 0, 0.8}, v{0, 0, 1};
        const Vec3 h = (l + v) * (1 / length(l + v));
        const double highlight = o.specular * (shininess + 8) / (8 * std::numbers::pi) * std::pow(h.z, shininess);
        const double k = o.ambient + o.diffuse * 0.8;
        EXPECT_NEAR(pixel(r.image, 32, 32).y, 0.25 * k + highlight, 1e-6) << "shininess " << shininess;
    }
}

TEST(RenderShading, BackFaceIsLitWithTheFlippedNormal) {
    render::RenderOptions o = plane_options();
    o.specular = 0;
    Mesh m = quad(-4, -4, 4, 4);
    m.face_vertices = {0, 3, 2, 1};   // clockwise from the camera
    m.normal.values = {0, 0, -1};
    const render::RenderResult r = render::render(m, o);
    EXPECT_NEAR(pixel(r.image, 32, 32).x, 0.5 * (o.ambient + o.diffuse * 0.8), 1e-6);
    o.cull_back_faces = true;
    const render::RenderResult culled = render::render(m, o);
    EXPECT_NEAR(pixel(culled.image, 32, 32).x, float(o.background.x), 1e-7);
}

Image random_texture(int width, int height, uint32_t seed) {
    std::mt19937 engine(seed);
    Image t(width, height, 3);
    for (float& v : t.pixels) v = float(engine() % 256) / 255.0f;
    return t;
}

TEST(RenderShading, TexturedQuadReproducesTheAlbedoTexelsOneToOne) {
    const int w = 48, h = 32;
    const Image texture = random_texture(w, h, 7);
    const texture::MipMap map = texture::build_mipmap(texture, {.srgb = true});
    render::RenderOptions o;
    o.width = w;
    o.height = h;
    o.camera = front_camera(2, double(w) / h);
    o.albedo = &map;
    o.sampler.filter = texture::MipFilter::Nearest;
    o.ambient = 1;
    o.diffuse = o.specular = 0;
    // The quad exactly covers the view: half height 2 tan(45) = 2.
    const render::RenderResult r = render::render(quad(-2.0 * w / h, -2, 2.0 * w / h, 2), o);
    int mismatches = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                mismatches += r.image.at(x, y, c) != imageops::srgb_to_linear(texture.at(x, y, c));
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(r.stats.fragments, size_t(w * h));
}

TEST(RenderShading, MinifiedTextureSamplesTheMipLevelOfItsFootprint) {
    // A 192 x 128 texture over a 48 x 32 view: 4 texels per pixel, lambda = 2,
    // so trilinear filtering reads level 2 (48 x 32) alone, from the analytic
    // UV derivatives. The UVs are shifted by half a level-2 texel, so each
    // pixel blends two level-2 texels equally; level 1 or 3 would not give
    // that (at level 1 it is one texel).
    const int w = 48, h = 32;
    const texture::MipMap map = texture::build_mipmap(random_texture(4 * w, 4 * h, 11), {.srgb = true});
    ASSERT_EQ(map.levels[2].width, w);
    render::RenderOptions o;
    o.width = w;
    o.height = h;
    o.camera = front_camera(2, double(w) / h);
    o.albedo = &map;
    o.sampler.filter = texture::MipFilter::Trilinear;
    o.ambient = 1;
    o.diffuse = o.specular = 0;
    Mesh m = quad(-2.0 * w / h, -2, 2.0 * w / h, 2);
    for (size_t i = 0; i < m.uv.values.size(); i += 2) m.uv.values[i] += 0.5 / w;
    const render::RenderResult r = render::render(m, o);
    const Image& level = map.levels[2];
    double worst = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const double want = 0.5 * (level.at(x, y, c) + level.at((x + 1) % w, y, c));
                worst = std::max(worst, std::abs(r.image.at(x, y, c) - want));
            }
    EXPECT_LT(worst, 1e-5);
}

Mesh unit_cube() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const uint32_t faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    m.uv.values = {0, 0, 3, 0, 3, 3, 0, 3};
    for (const auto& f : faces) {
        m.add_face({f[0], f[1], f[2], f[3]});
        m.uv.indices.insert(m.uv.indices.end(), {0, 1, 2, 3});
    }
    return m;
}

TEST(RenderShading, OutputIsIdenticalForOneAndTwoThreads) {
    const Image texture = random_texture(64, 64, 3);
    const texture::MipMap map = texture::build_mipmap(texture, {.srgb = true});
    for (auto filter : {texture::MipFilter::Trilinear, texture::MipFilter::Anisotropic}) {
        render::RenderOptions o;
        o.width = 150;
        o.height = 130;   // partial tiles
        o.albedo = &map;
        o.sampler.filter = filter;
        o.wireframe = true;
        o.samples = 4;
        set_thread_count(1);
        const render::RenderResult a = render::render(unit_cube(), o);
        set_thread_count(2);
        const render::RenderResult b = render::render(unit_cube(), o);
        set_thread_count(0);
        ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
        EXPECT_EQ(std::memcmp(a.image.pixels.data(), b.image.pixels.data(), a.image.pixels.size() * sizeof(float)), 0);
        EXPECT_EQ(a.stats.fragments, b.stats.fragments);
        EXPECT_GT(a.stats.fragments, 150u * 130u);   // the cube covers part of the frame, 4 samples each
    }
}

TEST(RenderShading, NormalsViewEncodesTheNormal) {
    render::RenderOptions o = plane_options();
    o.view = render::PreviewView::Normals;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    const Image encoded = imageops::encode_srgb(r.image);
    EXPECT_NEAR(encoded.at(10, 20, 0), 0.5, 1e-5);
    EXPECT_NEAR(encoded.at(10, 20, 1), 0.5, 1e-5);
    EXPECT_NEAR(encoded.at(10, 20, 2), 1.0, 1e-5);
}

TEST(RenderShading, UvCheckerAlternatesSquares) {
    // 64 x 64 pixels over the unit UV square, 8 squares per unit: 8 px squares.
    render::RenderOptions o;
    o.width = o.height = 64;
    o.camera = front_camera(2);
    o.view = render::PreviewView::UvChecker;
    o.checker_squares = 8;
    o.ambient = 1;
    o.diffuse = o.specular = 0;
    const render::RenderResult r = render::render(quad(-2, -2, 2, 2), o);
    // Centres of squares: (u, v) square (0, 0) at the bottom left is light.
    const float light = r.image.at(4, 60, 0), dark = r.image.at(12, 60, 0);
    EXPECT_NEAR(light, 0.8, 1e-6);
    EXPECT_NEAR(dark, 0.08, 1e-6);
    EXPECT_NEAR(r.image.at(12, 52, 0), light, 1e-6);   // square (1, 1)
    EXPECT_NEAR(r.image.at(36, 20, 0), dark, 1e-6);    // square (4, 5)
    EXPECT_NEAR(r.image.at(44, 20, 0), light, 1e-6);   // square (5, 5)
}

TEST(RenderShading, WireframeDrawsPolygonEdgesNotDiagonals) {
    render::RenderOptions o = plane_options();
    o.specular = 0;
    o.wireframe = true;
    o.width = o.height = 64;   // 16 px per unit: the quad covers pixels [8, 56)
    const render::RenderResult r = render::render(quad(-1.5, -1.5, 1.5, 1.5), o);
    const double lit = 0.5 * (o.ambient + o.diffuse * 0.8);
    EXPECT_LT(r.image.at(8, 32, 0), 0.6 * lit) << "no line on the polygon edge";
    EXPECT_NEAR(r.image.at(10, 32, 0), lit, 1e-6) << "line wider than a pixel";
    // The fan diagonal runs from (8, 56) to (56, 8); these centres lie 0.7 px from it.
    EXPECT_NEAR(r.image.at(32, 32, 0), lit, 1e-6);
    EXPECT_NEAR(r.image.at(40, 24, 0), lit, 1e-6);
}

TEST(RenderShading, SupersamplingAveragesInLinearLight) {
    render::RenderOptions o = plane_options();
    o.specular = 0;
    o.width = o.height = 64;
    o.samples = 4;
    // 16 px per unit: a quad edge through the middle of pixel column 31
    // (x = 31.5 px), so one of its two sample columns is covered.
    const render::RenderResult r = render::render(quad(31.5 / 16 - 2, -4, 4, 4), o);
    const double lit = 0.5 * (o.ambient + o.diffuse * 0.8);
    EXPECT_NEAR(r.image.at(31, 10, 0), 0.5 * (lit + o.background.x), 1e-6);
    EXPECT_NEAR(r.image.at(33, 10, 0), lit, 1e-6);
}

TEST(RenderShading, MissingUvsAreInvalidInputForTheAlbedo) {
    Mesh m = quad(-1, -1, 1, 1);
    m.uv.indices.clear();
    const texture::MipMap map = texture::build_mipmap(random_texture(4, 4, 1));
    render::RenderOptions o;
    o.albedo = &map;
    try {
        render::render(m, o, "flat.obj");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "flat.obj");
    }
}

TEST(RenderShading, OptionsOutOfRangeAreUsageErrors) {
    auto status = [](auto change) {
        render::RenderOptions o;
        change(o);
        try {
            render::check_render_options(o);
        } catch (const Error& e) {
            return e.status();
        }
        return ExitStatus::Success;
    };
    EXPECT_EQ(status([](render::RenderOptions&) {}), ExitStatus::Success);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.width = 0; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.framing.elevation = 91; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.framing.fov_y = 180; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.framing.distance = 0; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.samples = 2; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.width = 16384, o.samples = 4; }), ExitStatus::Success);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.width = 16384, o.samples = 16; }), ExitStatus::Usage);
    EXPECT_EQ(status([](render::RenderOptions& o) { o.checker_squares = 0; }), ExitStatus::Usage);
}

}  // namespace
