// Perspective-correct interpolation: a checkerboard floor and wall stretching
// to grazing angles (and behind the camera, so the near plane cuts them) give
// at every pixel the UV of the analytic ray-plane intersection within 1e-3
// texel of a 1024-texel texture (in practice 1e-12), analytic derivatives equal to finite
// differences of that UV, and depth z/w; the depth test keeps the nearest.
#include "screen_scenes.h"

#include <gtest/gtest.h>

using namespace meshtex;
using namespace screen_test;

namespace {

constexpr int kWidth = 256, kHeight = 192;
constexpr double kTexels = 1024;

// A planar rectangle origin + a * edge_a + b * edge_b, (a, b) in [0, 1]^2,
// textured with uv = (a, b).
struct Rectangle {
    Vec3 origin, edge_a, edge_b;

    Triangles mesh(const Camera& camera) const {
        Triangles m;
        m.positions = {camera.clip(origin), camera.clip(origin + edge_a), camera.clip(origin + edge_a + edge_b),
                       camera.clip(origin + edge_b)};
        m.add(0, 1, 2);
        m.add(0, 2, 3);
        return m;
    }
    // The UV of triangle t's corners (the quad is split along a = b).
    static const Vec2* corner_uv(uint32_t t) {
        static const Vec2 corners[2][3] = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}};
        return corners[t];
    }
    // UV where the eye ray through screen point (x, y) meets the plane,
    // solved by Cramer's rule: t dir = origin + a edge_a + b edge_b.
    Vec2 analytic_uv(const Camera& camera, double x, double y) const {
        Vec3 dir = camera.ray(2 * x / kWidth - 1, 1 - 2 * y / kHeight);
        Vec3 n = cross(edge_a, edge_b);
        double t = dot(origin, n) / dot(dir, n);
        Vec3 p = dir * t - origin;
        // p = a edge_a + b edge_b: project with the dual basis.
        return {dot(cross(p, edge_b), n) / dot(n, n), dot(cross(edge_a, p), n) / dot(n, n)};
    }
};

// What the shader reports per pixel, in double (a float image would round
// the UV to 6e-5 texel).
struct Sample {
    bool covered = false;
    float depth = 0;
    Vec2 uv, dx, dy;
};

// A 16 x 16 checkerboard (cells of 64 texels): 0 or 1.
float checker(Vec2 uv) { return float((int(std::floor(uv.x * 16)) + int(std::floor(uv.y * 16))) & 1); }

// Distance from uv to the nearest cell border, in texels.
double to_cell_border(Vec2 uv) {
    auto d = [](double t) { return std::abs(t * 16 - std::round(t * 16)) * kTexels / 16; };
    return std::min(d(uv.x), d(uv.y));
}

}  // namespace

TEST(ScreenPerspective, GrazingPlanesMatchTheAnalyticUvAndDerivatives) {
    Camera camera{1 / std::tan(std::numbers::pi / 6), double(kWidth) / kHeight, 0.1, 100};
    // A floor 1 below the eye and a wall 3 to the right, both from 2 behind
    // the camera to 400 ahead: at the far end the rays meet them at 0.14
    // and 0.43 degrees.
    const Rectangle planes[] = {{{-40, -1, 2}, {80, 0, 0}, {0, 0, -402}}, {{3, -20, 2}, {0, 0, -402}, {0, 40, 0}}};
    for (const Rectangle& plane : planes) {
        Triangles m = plane.mesh(camera);
        raster::Framebuffer fb(kWidth, kHeight, 1);
        std::vector<Sample> samples(size_t(kWidth * kHeight));
        raster::DrawStats stats = raster::draw(fb, m.positions, m.indices, {}, [&](const raster::Fragment& f, float* c) {
            const Vec2* t = Rectangle::corner_uv(f.triangle);
            c[0] = 1 + checker(raster::interpolate(f, t[0], t[1], t[2]));
            // Each pixel is shaded by one thread: writing its own sample is safe.
            samples[size_t(f.y * kWidth + f.x)] = {true, f.depth, raster::interpolate(f, t[0], t[1], t[2]),
                                                   raster::interpolate_dx(f, t[0], t[1], t[2]),
                                                   raster::interpolate_dy(f, t[0], t[1], t[2])};
        });
        EXPECT_EQ(stats.clipped, 2u);   // both triangles reach behind the camera
        size_t checked = 0, minified = 0;
        double worst_texels = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const Sample& c = samples[size_t(y * kWidth + x)];
                if (!c.covered) continue;
                const double px = x + 0.5, py = y + 0.5;
                Vec2 uv = plane.analytic_uv(camera, px, py);
                double err = std::max(std::abs(c.uv.x - uv.x), std::abs(c.uv.y - uv.y)) * kTexels;
                worst_texels = std::max(worst_texels, err);
                ASSERT_LT(err, 1e-3) << x << "," << y;
                if (to_cell_border(uv) > 1e-3) {
                    EXPECT_EQ(fb.colour.at(x, y, 0), 1 + checker(uv)) << x << "," << y;
                }
                // Central differences of the analytic UV, h = 1e-3 px.
                const double h = 1e-3;
                Vec2 ddx = (plane.analytic_uv(camera, px + h, py) - plane.analytic_uv(camera, px - h, py)) * (0.5 / h);
                Vec2 ddy = (plane.analytic_uv(camera, px, py + h) - plane.analytic_uv(camera, px, py - h)) * (0.5 / h);
                double scale = std::max({std::abs(ddx.x), std::abs(ddx.y), std::abs(ddy.x), std::abs(ddy.y)});
                double tol = 1e-4 * scale + 1e-9;
                EXPECT_NEAR(c.dx.x, ddx.x, tol) << x << "," << y;
                EXPECT_NEAR(c.dx.y, ddx.y, tol) << x << "," << y;
                EXPECT_NEAR(c.dy.x, ddy.x, tol) << x << "," << y;
                EXPECT_NEAR(c.dy.y, ddy.y, tol) << x << "," << y;
                minified += scale * kTexels > 4;   // over 4 texels per pixel: grazing
                // Depth is z/w of the hit point.
                Vec3 dir = camera.ray(2 * px / kWidth - 1, 1 - 2 * py / kHeight);
                Vec3 n = cross(plane.edge_a, plane.edge_b);
                Vec3 hit = dir * (dot(plane.origin, n) / dot(dir, n));
                ClipPosition clip = camera.clip(hit);
                EXPECT_NEAR(c.depth, clip.z / clip.w, 1e-6 * std::abs(clip.z / clip.w)) << x << "," << y;
                ++checked;
            }
        EXPECT_GT(checked, size_t(kWidth * kHeight / 5));
        EXPECT_GT(minified, 100u);
        EXPECT_LT(worst_texels, 1e-6);   // double all the way: far below the 1e-3 asked
        RecordProperty("worst_uv_error_texels", testing::PrintToString(worst_texels));
    }
}

TEST(ScreenDepth, LessKeepsTheNearestInEitherOrderAndTheFirstOnTies) {
    const int w = 64, h = 64;
    Triangles m;
    auto square = [&](double z) {
        uint32_t base = uint32_t(m.positions.size());
        for (Vec2 p : {Vec2{4, 4}, Vec2{60, 4}, Vec2{60, 60}, Vec2{4, 60}}) m.positions.push_back(at_screen(p.x, p.y, w, h, 1, z));
        m.add(base, base + 1, base + 2);
        m.add(base, base + 2, base + 3);
    };
    square(0.7);   // triangles 0, 1
    square(0.3);   // 2, 3
    square(0.3);   // 4, 5: ties with 2, 3
    for (bool reversed : {false, true}) {
        Triangles order = m;
        if (reversed)   // the far square after the first near one
            std::swap_ranges(order.indices.begin(), order.indices.begin() + 6, order.indices.begin() + 6);
        raster::Framebuffer fb(w, h, 1);
        raster::draw(fb, order.positions, order.indices, {}, [&](const raster::Fragment& f, float* c) {
            c[0] = float(f.triangle / 2);
        });
        for (int y = 4; y < 60; ++y)
            for (int x = 4; x < 60; ++x) {
                // The first of the two near squares in submission order wins.
                EXPECT_EQ(fb.colour.at(x, y, 0), reversed ? 0.0f : 1.0f) << x << "," << y;
                EXPECT_FLOAT_EQ(fb.depth[size_t(y * w + x)], 0.3f);
            }
        EXPECT_EQ(fb.depth[0], std::numeric_limits<float>::infinity());
    }
}
