// Normal maps, bump maps and environment reflection on a plane facing the
// camera, read back through the normals view or against analytic values.
#include "render_scenes.h"

#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

using namespace meshtex;
using namespace render_test;

namespace {

// The normal the Normals view shows at pixel (x, y), decoded from n * 0.5 + 0.5.
Vec3 shown_normal(const render::RenderResult& r, int x, int y) {
    const Image e = imageops::encode_srgb(r.image);
    return {e.at(x, y, 0) * 2.0 - 1, e.at(x, y, 1) * 2.0 - 1, e.at(x, y, 2) * 2.0 - 1};
}

Image constant_image(int w, int h, std::vector<float> value) {
    Image image(w, h, int(value.size()));
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = value[i % value.size()];
    return image;
}

render::RenderOptions normals_view() {
    render::RenderOptions o;
    o.width = o.height = 32;
    o.camera = front_camera(2);
    o.view = render::PreviewView::Normals;
    return o;
}

void expect_near(Vec3 a, Vec3 b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(RenderMaps, NormalMapTurnsTheNormalInTheUvFrame) {
    // t = (0.6, 0, 0.8) in a frame where u runs along +x: the normal tips to +x.
    const texture::MipMap map = texture::build_mipmap(constant_image(8, 8, {0.8f, 0.5f, 0.9f}));
    render::RenderOptions o = normals_view();
    o.normal_map = &map;
    expect_near(shown_normal(render::render(quad(-2, -2, 2, 2), o), 16, 16), {0.6, 0, 0.8}, 2e-5);
    // Green (t_y) follows +v, or -v with y down.
    const texture::MipMap green = texture::build_mipmap(constant_image(8, 8, {0.5f, 0.8f, 0.9f}));
    o.normal_map = &green;
    expect_near(shown_normal(render::render(quad(-2, -2, 2, 2), o), 16, 16), {0, 0.6, 0.8}, 2e-5);
    o.normal_map_y_down = true;
    expect_near(shown_normal(render::render(quad(-2, -2, 2, 2), o), 16, 16), {0, -0.6, 0.8}, 2e-5);
}

TEST(RenderMaps, NormalMapUsesTheMeshTangents) {
    // Tangents along +y (sign +1): B = cross(N, T) = -x, so t = (0.6, 0, 0.8)
    // tips the normal to +y, not to +x as the UVs alone would say.
    const texture::MipMap map = texture::build_mipmap(constant_image(8, 8, {0.8f, 0.5f, 0.9f}));
    Mesh m = quad(-2, -2, 2, 2);
    m.tangent.values = {0, 1, 0, 1};
    m.tangent.indices = {0, 0, 0, 0};
    render::RenderOptions o = normals_view();
    o.normal_map = &map;
    expect_near(shown_normal(render::render(m, o), 16, 16), {0, 0.6, 0.8}, 2e-5);
    m.tangent.values = {0, 1, 0, -1};   // mirrored: B = +x; t_y = 0 so the same normal
    expect_near(shown_normal(render::render(m, o), 16, 16), {0, 0.6, 0.8}, 2e-5);
    // Green follows B: -x with sign +1, +x with sign -1.
    const texture::MipMap green = texture::build_mipmap(constant_image(8, 8, {0.5f, 0.8f, 0.9f}));
    o.normal_map = &green;
    expect_near(shown_normal(render::render(m, o), 16, 16), {0.6, 0, 0.8}, 2e-5);
    m.tangent.values = {0, 1, 0, 1};
    expect_near(shown_normal(render::render(m, o), 16, 16), {-0.6, 0, 0.8}, 2e-5);
}

TEST(RenderMaps, BumpMapOfARampTiltsTheNormalByItsSlope) {
    // h = u over a 4-unit quad: the surface rises by S over 4 units of x, so
    // its normal is normalize(-S / 4, 0, 1).
    const int w = 64;
    Image ramp(w, 4, 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < w; ++x) ramp.at(x, y, 0) = (x + 0.5f) / w;
    const texture::MipMap map = texture::build_mipmap(ramp);
    render::RenderOptions o = normals_view();
    o.bump = &map;
    o.bump_scale = 2;
    o.sampler.wrap_u = o.sampler.wrap_v = texture::Wrap::Clamp;
    const Vec3 want = Vec3{-0.5, 0, 1} * (1 / std::sqrt(1.25));
    expect_near(shown_normal(render::render(quad(-2, -2, 2, 2), o), 16, 16), want, 2e-5);
    // Mirrored UVs (u runs along -x): the slope along x changes sign, and the
    // normal stays on the front.
    Mesh mirrored = quad(-2, -2, 2, 2);
    mirrored.uv.values = {1, 0, 0, 0, 0, 1, 1, 1};
    expect_near(shown_normal(render::render(mirrored, o), 16, 16), {-want.x, 0, want.z}, 2e-5);
}

TEST(RenderMaps, MirrorReflectsTheEnvironmentAboutTheNormal) {
    const DirectionEnvironment environment;
    render::RenderOptions o;
    o.width = o.height = 32;
    o.camera = front_camera(2);
    o.environment = &environment;
    o.reflectance = 1;   // F = 1 at every angle
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    // Pixel (24, 8): on the plane at x = (24.5 / 32) * 4 - 2 = 1.0625,
    // y = 2 - (8.5 / 32) * 4 = 0.9375; V = normalize(eye - p), R = (-Vx, -Vy, Vz).
    const Vec3 p{1.0625, 0.9375, 0}, v = (Vec3{0, 0, 2} - p) * (1 / length(Vec3{0, 0, 2} - p));
    expect_near({r.image.at(24, 8, 0), r.image.at(24, 8, 1), r.image.at(24, 8, 2)}, {1 - v.x, 1 - v.y, v.z + 1}, 1e-6);
}

TEST(RenderMaps, FresnelBlendsByTheViewAngle) {
    const DirectionEnvironment environment;
    render::RenderOptions o;
    o.width = o.height = 33;
    o.camera = front_camera(2);
    o.environment = &environment;
    o.reflectance = 0.25;
    o.specular = 0;
    o.light = {0, 0, 1};
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    // The centre looks straight down the normal: F = F0, R = (0, 0, 1).
    const double lit = 0.8 * (o.ambient + o.diffuse);
    EXPECT_NEAR(r.image.at(16, 16, 0), 0.75 * lit + 0.25 * 1, 1e-6);
    EXPECT_NEAR(r.image.at(16, 16, 2), 0.75 * lit + 0.25 * 2, 1e-6);
    // A corner pixel sees the plane at an angle: Schlick's F grows.
    const Vec3 p{(0.5 / 33) * 4 - 2, 2 - (0.5 / 33) * 4, 0}, v = (Vec3{0, 0, 2} - p) * (1 / length(Vec3{0, 0, 2} - p));
    const double fresnel = 0.25 + 0.75 * std::pow(1 - v.z, 5);
    EXPECT_NEAR(r.image.at(0, 0, 0), (1 - fresnel) * lit + fresnel * (1 - v.x), 1e-6);
    EXPECT_NEAR(r.image.at(0, 0, 1), (1 - fresnel) * lit + fresnel * (1 - v.y), 1e-6);
}

TEST(RenderMaps, MapsWithoutUvsAreInvalidInput) {
    const texture::MipMap map = texture::build_mipmap(constant_image(2, 2, {0.5f, 0.5f, 1}));
    Mesh m = quad(-1, -1, 1, 1);
    m.uv.indices.clear();
    render::RenderOptions o;
    o.bump = &map;
    EXPECT_THROW(render::render(m, o), Error);
    o.normal_map = &map;
    EXPECT_THROW(render::check_render_options(o), Error);   // both at once
}

}  // namespace
