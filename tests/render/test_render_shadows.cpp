// Shadow maps: an occluder's shadow where the analytic projection puts it,
// no acne on a lone tilted plane, thread independence.
#include "render_scenes.h"

#include <meshtex/render.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace meshtex;
using namespace render_test;

namespace {

// A ground quad over [-4, 4]^2 at z = 0 and a floating quad over
// [0, 1] x [-1, 1] at z = 1, both facing +z.
Mesh ground_and_occluder() {
    Mesh m;
    m.positions = {{-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}, {0, -1, 1}, {1, -1, 1}, {1, 1, 1}, {0, 1, 1}};
    m.add_face({0, 1, 2, 3});
    m.add_face({4, 5, 6, 7});
    m.normal.values = {0, 0, 1};
    m.normal.indices.assign(8, 0);
    return m;
}

// Signed distance from (x, y) to the rectangle [x0, x1] x [y0, y1]: negative inside.
double rectangle_distance(double x, double y, double x0, double y0, double x1, double y1) {
    const double dx = std::max(x0 - x, x - x1), dy = std::max(y0 - y, y - y1);
    if (dx <= 0 && dy <= 0) return std::max(dx, dy);
    return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

render::RenderOptions shadow_options(Vec3 light) {
    render::RenderOptions o;
    o.width = o.height = 128;   // 1/16 unit per pixel on the ground
    o.camera = front_camera(4);  // camera basis = world basis: the light is in world coordinates
    o.light = light;
    o.specular = 0;
    o.shadows = true;
    o.shadow_size = 512;
    return o;
}

TEST(RenderShadows, OccluderShadowsTheGroundWhereItsProjectionFalls) {
    // Light at 45 degrees from +z towards +x: the occluder's points (x, y, 1)
    // fall on (x - 1, y, 0), so its shadow is [-1, 0] x [-1, 1]. Seen from
    // (0, 0, 4) the occluder itself covers [0, 4/3] x [-4/3, 4/3] of the ground.
    const render::RenderOptions o = shadow_options({1, 0, 1});
    const render::RenderResult r = render::render(ground_and_occluder(), o);
    const double lit = 0.8 * (o.ambient + o.diffuse * std::sqrt(0.5)), dark = 0.8 * o.ambient;
    const double px = 1.0 / 16, margin = 2 * px;
    int checked_dark = 0, checked_lit = 0, wrong = 0;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const Vec3 p = plane_point(x, y, o.width, o.height, 4);
            if (rectangle_distance(p.x, p.y, 0, -4.0 / 3, 4.0 / 3, 4.0 / 3) < margin) continue;   // occluder or near it
            const double d = rectangle_distance(p.x, p.y, -1, -1, 0, 1);
            if (std::abs(d) < margin) continue;
            const double want = d < 0 ? dark : lit;
            (d < 0 ? checked_dark : checked_lit)++;
            wrong += std::abs(r.image.at(x, y, 0) - want) > 1e-6;
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(checked_dark, 300);   // (1 - 4 px) x (2 - 4 px) at 16 px per unit: 336
    EXPECT_GT(checked_lit, 8000);
    // Along the row through y = 0 the shadow's left edge, where the value
    // crosses half way, lies at x = -1 within a pixel.
    const int row = 64;
    for (int x = 1; x < o.width; ++x) {
        const double mid = 0.5 * (lit + dark);
        if (r.image.at(x - 1, row, 0) >= mid && r.image.at(x, row, 0) < mid) {
            EXPECT_NEAR(plane_point(x, row, o.width, o.height, 4).x, -1, px);
            break;
        }
    }
    // Without shadows the same pixels are lit: the darkness is the shadow's.
    render::RenderOptions unshadowed = o;
    unshadowed.shadows = false;
    const render::RenderResult plain = render::render(ground_and_occluder(), unshadowed);
    EXPECT_NEAR(plain.image.at(56, 64, 0), lit, 1e-6);   // x = -0.47, inside the shadow
    EXPECT_NEAR(r.image.at(56, 64, 0), dark, 1e-6);
}

TEST(RenderShadows, LonePlaneLitAtSixtyDegreesHasNoAcne) {
    render::RenderOptions o = shadow_options({std::sin(std::numbers::pi / 3), 0, 0.5});
    o.width = o.height = 96;
    for (int size : {64, 512, 2048}) {
        o.shadow_size = size;
        const render::RenderResult r = render::render(quad(-4, -4, 4, 4), o);
        const double lit = 0.8 * (o.ambient + o.diffuse * 0.5);
        int wrong = 0;
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x) wrong += std::abs(r.image.at(x, y, 0) - lit) > 1e-6;
        EXPECT_EQ(wrong, 0) << "shadow size " << size;
    }
}

TEST(RenderShadows, OutputIsIdenticalForOneAndTwoThreads) {
    render::RenderOptions o = shadow_options({1, 0.5, 1});
    o.width = 150;
    o.height = 130;
    o.samples = 4;
    o.camera.reset();   // framed, at an angle
    o.specular = 0.3;
    set_thread_count(1);
    const render::RenderResult a = render::render(ground_and_occluder(), o);
    set_thread_count(2);
    const render::RenderResult b = render::render(ground_and_occluder(), o);
    set_thread_count(0);
    ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
    EXPECT_EQ(std::memcmp(a.image.pixels.data(), b.image.pixels.data(), a.image.pixels.size() * sizeof(float)), 0);
}

TEST(RenderShadows, ShadowSizeOutOfRangeIsAUsageError) {
    render::RenderOptions o;
    o.shadow_size = 15;
    EXPECT_THROW(render::check_render_options(o), Error);
    o.shadow_size = 8193;
    EXPECT_THROW(render::check_render_options(o), Error);
    o.shadow_size = 16;
    EXPECT_NO_THROW(render::check_render_options(o));
}

}  // namespace
