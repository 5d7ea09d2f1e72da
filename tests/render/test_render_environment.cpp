// The environment as background, refraction with the dielectric Fresnel
// (normal incidence, index 1, total internal reflection), and lookups
// filtered over the pixel's footprint.
#include "render_scenes.h"

#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace meshtex;
using namespace render_test;

namespace {

void expect_near(Vec3 a, Vec3 b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

Vec3 unit(Vec3 v) { return v * (1 / length(v)); }

// A UV sphere of radius 1 at the origin, counter-clockwise from outside.
Mesh sphere(int rings, int segments) {
    Mesh m;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
            m.positions.push_back({std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)});
        }
    auto at = [&](int i, int j) { return uint32_t(i * segments + (j % segments)); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

TEST(RenderEnvironment, BackgroundIsTheEnvironmentAlongEachPixelsRay) {
    const DirectionEnvironment environment;
    render::RenderOptions o;
    o.width = 40;
    o.height = 20;
    o.camera = front_camera(2, 2.0);
    o.environment = &environment;
    o.environment_surface = render::EnvironmentSurface::None;
    o.environment_background = true;
    const render::RenderResult r = render::render(quad(-0.5, -0.5, 0.5, 0.5), o);
    // Front camera at (0, 0, 2): pixel (x, y)'s ray goes to its point of z = 0.
    int checked = 0;
    for (auto [x, y] : std::initializer_list<std::pair<int, int>>{{0, 0}, {39, 0}, {0, 19}, {39, 19}, {3, 11}, {25, 2}}) {
        const Vec3 d = unit(plane_point(x, y, o.width, o.height, 2) - Vec3{0, 0, 2});
        expect_near(pixel(r.image, x, y), {d.x + 1, d.y + 1, d.z + 1}, 1e-6);
        ++checked;
    }
    EXPECT_EQ(checked, 6);
    // The quad still covers the middle, shaded, not background.
    o.environment_background = false;
    EXPECT_NEAR(r.image.at(20, 10, 0), render::render(quad(-0.5, -0.5, 0.5, 0.5), o).image.at(20, 10, 0), 1e-7);
}

TEST(RenderEnvironment, RefractionOfIndexOneShowsTheBackgroundUndistorted) {
    const texture::SkyEnvironment sky;
    const Mesh ball = sphere(24, 48);
    render::RenderOptions o;
    o.width = o.height = 64;
    o.framing.azimuth = 200;   // away from the sun
    o.framing.elevation = 10;
    o.camera = render::frame_camera(bounding_box(ball.positions), o.framing, o.width, o.height);
    o.environment = &sky;
    o.environment_background = true;
    // The background alone: a triangle behind the eye draws nothing.
    Mesh behind;
    const Vec3 e = o.camera->eye + o.camera->back;
    behind.positions = {e, e + o.camera->right, e + o.camera->up};
    behind.add_face({0, 1, 2});
    o.environment_surface = render::EnvironmentSurface::None;
    const render::RenderResult background = render::render(behind, o);
    ASSERT_EQ(background.stats.fragments, 0u);

    o.environment_surface = render::EnvironmentSurface::Refract;
    o.ior = 1;
    const render::RenderResult clear = render::render(ball, o);
    o.ior = 1.5;
    const render::RenderResult glass = render::render(ball, o);
    ASSERT_GT(clear.stats.fragments, 500u);
    double clear_worst = 0, glass_worst = 0;
    for (size_t i = 0; i < background.image.pixels.size(); ++i) {
        clear_worst = std::max(clear_worst, double(std::abs(clear.image.pixels[i] - background.image.pixels[i])));
        glass_worst = std::max(glass_worst, double(std::abs(glass.image.pixels[i] - background.image.pixels[i])));
    }
    EXPECT_LT(clear_worst, 1e-5);
    EXPECT_GT(glass_worst, 0.02) << "index 1.5 should bend the view";
}

render::RenderOptions refracting_plane(const texture::Environment& environment, double ior) {
    render::RenderOptions o;
    o.width = o.height = 33;
    o.camera = front_camera(2);
    o.environment = &environment;
    o.environment_surface = render::EnvironmentSurface::Refract;
    o.ior = ior;
    return o;
}

TEST(RenderEnvironment, FresnelAtNormalIncidenceIsTheReflectanceFormula) {
    EXPECT_NEAR(render::dielectric_fresnel(1, 1.5), 0.04, 1e-12);
    EXPECT_NEAR(render::dielectric_fresnel(1, 1.0), 0, 1e-15);
    // Glass at 45 degrees: R_s = 0.0920, R_p = 0.0085 (Hecht, Optics, fig. 4.49).
    EXPECT_NEAR(render::dielectric_fresnel(std::sqrt(0.5), 1.5), 0.5 * (0.0920 + 0.0085), 2e-4);
    EXPECT_DOUBLE_EQ(render::dielectric_fresnel(0.5, 0.5), 1);   // 60 degrees, past the critical 30
    const DirectionEnvironment environment;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), refracting_plane(environment, 1.5));
    // The centre: R = (0, 0, 1) shows (1, 1, 2), T = (0, 0, -1) shows (1, 1, 0).
    const double f = std::pow((1.5 - 1) / (1.5 + 1), 2);
    expect_near(pixel(r.image, 16, 16), {1, 1, 2 * f}, 1e-6);
}

TEST(RenderEnvironment, RefractionBendsByTheLawOfSnell) {
    // A pixel off centre: T from sin_t = sin_i / n in the plane of V and N.
    const DirectionEnvironment environment;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), refracting_plane(environment, 1.5));
    const int x = 26, y = 16;
    const Vec3 incident = unit(plane_point(x, y, 33, 33, 2) - Vec3{0, 0, 2});
    const double sin_i = std::hypot(incident.x, incident.y), sin_t = sin_i / 1.5;
    const Vec3 t{incident.x / sin_i * sin_t, incident.y / sin_i * sin_t, -std::sqrt(1 - sin_t * sin_t)};
    const double f = render::dielectric_fresnel(-incident.z, 1.5);
    const Vec3 reflected{incident.x, incident.y, -incident.z};
    const Vec3 want = Vec3{reflected.x + 1, reflected.y + 1, reflected.z + 1} * f + Vec3{t.x + 1, t.y + 1, t.z + 1} * (1 - f);
    expect_near(pixel(r.image, x, y), want, 1e-6);
}

TEST(RenderEnvironment, TotalInternalReflectionShowsTheReflection) {
    // Index 0.5 (a bubble): beyond 30 degrees from the normal no light refracts.
    const DirectionEnvironment environment;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), refracting_plane(environment, 0.5));
    const Vec3 v = unit(Vec3{0, 0, 2} - plane_point(0, 0, 33, 33, 2));   // 54.7 degrees
    expect_near(pixel(r.image, 0, 0), {1 - v.x, 1 - v.y, 1 + v.z}, 1e-6);
    // The centre refracts: F = ((0.5 - 1) / 1.5)^2 = 1/9.
    expect_near(pixel(r.image, 16, 16), {1, 1, 2.0 / 9}, 1e-6);
}

TEST(RenderEnvironment, IndexOfRefractionOutOfRangeIsAUsageError) {
    render::RenderOptions o;
    for (double ior : {0.0, 0.05, 11.0, std::nan("")}) {
        o.ior = ior;
        EXPECT_THROW(render::check_render_options(o), Error) << ior;
    }
    o.ior = 1;
    EXPECT_NO_THROW(render::check_render_options(o));
}

// An equirectangular map of alternating black and white columns, one texel each.
texture::EquirectEnvironment stripes(int width) {
    Image image(width, width / 2, 1);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < width; ++x) image.at(x, y, 0) = float(x % 2);
    return texture::EquirectEnvironment(texture::build_mipmap(image));
}

TEST(RenderEnvironment, MirrorFiltersTheEnvironmentOverThePixelFootprint) {
    // A flat mirror seen with a 90 degree field over 16 pixels: R turns by
    // some 5 degrees per pixel, 7 texels of a 512-wide map, so each pixel
    // sees the stripes' mean. A point lookup would see single stripes.
    const texture::EquirectEnvironment environment = stripes(512);
    render::RenderOptions o;
    o.width = o.height = 16;
    o.camera = front_camera(2);
    o.environment = &environment;
    o.reflectance = 1;
    const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
    double worst = 0;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) worst = std::max(worst, std::abs(r.image.at(x, y, 0) - 0.5));
    EXPECT_LT(worst, 0.05);
    // With 32 times the pixels a pixel spans a quarter texel: the stripes show.
    o.width = o.height = 512;
    const render::RenderResult fine = render::render(quad(-4, -4, 4, 4), o);
    float low = 1, high = 0;
    for (int x = 244; x < 268; ++x) low = std::min(low, fine.image.at(x, 256, 0)), high = std::max(high, fine.image.at(x, 256, 0));
    EXPECT_LT(low, 0.2);
    EXPECT_GT(high, 0.8);
}

}  // namespace
