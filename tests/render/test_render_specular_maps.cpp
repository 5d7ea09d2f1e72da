// Specular colour and shininess maps against the scalar terms they stand
// for, and against the normalised Blinn-Phong formula.
#include "render_scenes.h"

#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

using namespace meshtex;
using namespace render_test;

namespace {

Image constant_image(int w, int h, std::vector<float> value) {
    Image image(w, h, int(value.size()));
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = value[i % value.size()];
    return image;
}

// A plane facing the camera, lit at 36.87 degrees from its normal (N.L = 0.8).
render::RenderOptions plane_options() {
    render::RenderOptions o;
    o.width = o.height = 65;
    o.camera = front_camera(2);
    o.light = {0.6, 0, 0.8};
    o.base_colour = {0.5, 0.25, 1.0};
    return o;
}

bool same_pixels(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

double max_difference(const Image& a, const Image& b) {
    double worst = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
    return worst;
}

// The highlight at the image centre, where V = (0, 0, 1), for exponent s.
double centre_highlight(const render::RenderOptions& o, double s) {
    const Vec3 l{0.6, 0, 0.8}, v{0, 0, 1};
    const Vec3 h = (l + v) * (1 / length(l + v));
    return o.specular * (s + 8) / (8 * std::numbers::pi) * std::pow(h.z, s);
}

TEST(RenderSpecularMaps, BlackSpecularMapRemovesTheHighlight) {
    const texture::MipMap black = texture::build_mipmap(constant_image(4, 4, {0, 0, 0}), {.srgb = true});
    render::RenderOptions o = plane_options();
    const render::RenderResult plain = render::render(quad(-4, -4, 4, 4), o);
    o.specular_map = &black;
    const render::RenderResult mapped = render::render(quad(-4, -4, 4, 4), o);
    o.specular_map = nullptr;
    o.specular = 0;
    const render::RenderResult none = render::render(quad(-4, -4, 4, 4), o);
    EXPECT_TRUE(same_pixels(mapped.image, none.image));
    EXPECT_GT(max_difference(plain.image, none.image), 0.01) << "no highlight to remove";
}

TEST(RenderSpecularMaps, SpecularMapColoursTheHighlight) {
    // sRGB (255, 128, 0): linear (1, 0.21586, 0) times the white highlight.
    const texture::MipMap orange =
        texture::build_mipmap(constant_image(4, 4, {1, 128 / 255.0f, 0}), {.srgb = true});
    render::RenderOptions o = plane_options();
    o.specular_map = &orange;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    const double k = o.ambient + o.diffuse * 0.8, h = centre_highlight(o, o.shininess);
    EXPECT_GT(h, 0.01);
    const Vec3 c = pixel(r.image, 32, 32);
    EXPECT_NEAR(c.x, 0.5 * k + h, 1e-6);
    EXPECT_NEAR(c.y, 0.25 * k + h * 0.21586, 1e-5);
    EXPECT_NEAR(c.z, 1.0 * k, 1e-6);
}

TEST(RenderSpecularMaps, ConstantShininessMapEqualsTheExponentItMapsTo) {
    for (float t : {0.0f, 0.5f, 0.75f, 1.0f}) {
        const texture::MipMap map = texture::build_mipmap(constant_image(4, 4, {t}));
        render::RenderOptions o = plane_options();
        o.shininess_map = &map;
        const render::RenderResult mapped = render::render(quad(-4, -4, 4, 4), o);
        o.shininess_map = nullptr;
        o.shininess = 2 * std::pow(512.0, double(t));   // the documented 2 (1024 / 2)^t
        const render::RenderResult scalar = render::render(quad(-4, -4, 4, 4), o);
        // Within float filtering of the map: bilinear weights of a constant
        // texel sum to 1 within an ulp, and at s = 1024 the highlight of 8
        // moves by s ln(512) ulp.
        EXPECT_LT(max_difference(mapped.image, scalar.image), 1e-5) << "t = " << t;
        const double k = o.ambient + o.diffuse * 0.8;
        EXPECT_NEAR(mapped.image.at(32, 32, 1), 0.25 * k + centre_highlight(o, o.shininess), 1e-5) << "t = " << t;
        o.shininess = 32;
        EXPECT_GT(max_difference(mapped.image, render::render(quad(-4, -4, 4, 4), o).image), 1e-4)
            << "t = " << t << " looks like exponent 32";
    }
}

TEST(RenderSpecularMaps, MapsWithoutUvsAreInvalidInput) {
    const texture::MipMap map = texture::build_mipmap(constant_image(2, 2, {0.5f}));
    Mesh m = quad(-1, -1, 1, 1);
    m.uv.indices.clear();
    render::RenderOptions o;
    o.shininess_map = &map;
    EXPECT_THROW(render::render(m, o, "flat.obj"), Error);
    o.shininess_map = nullptr;
    o.specular_map = &map;
    try {
        render::render(m, o, "flat.obj");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "flat.obj");
    }
}

}  // namespace
