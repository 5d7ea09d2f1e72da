// The automatic camera: the bounding box's centre lands on the image centre,
// and the whole bounding sphere lies inside the frame, touching it.
#include <meshtex/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace meshtex;

namespace {

struct Extent {
    double max_abs_ndc = 0;   // over x/w and y/w
    double min_w = HUGE_VAL;
};

// The NDC extent of points spread over the sphere's surface.
Extent sphere_extent(const render::Camera& camera, Vec3 centre, double radius) {
    Extent e;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        // A Fibonacci sphere: evenly spread directions.
        double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z), phi = i * std::numbers::pi * (3 - std::sqrt(5.0));
        Vec3 p = centre + Vec3{r * std::cos(phi), r * std::sin(phi), z} * radius;
        raster::ClipPosition c = camera.clip(p);
        e.max_abs_ndc = std::max({e.max_abs_ndc, std::abs(c.x / c.w), std::abs(c.y / c.w)});
        e.min_w = std::min(e.min_w, c.w);
    }
    return e;
}

struct Case {
    Box3 box;
    render::Framing framing;
    int width, height;
};

TEST(RenderCamera, CentreOnImageCentreAndSphereInsideFrame) {
    const Box3 offset_box{{3, -2, 10}, {5, 1, 10.5}};
    const Case cases[] = {
        {{{0, 0, 0}, {1, 1, 1}}, {}, 256, 256},
        {offset_box, {}, 512, 256},                                          // wide: the height limits
        {offset_box, {.azimuth = -140, .elevation = 65, .fov_y = 25}, 200, 600},   // tall: the width limits
        {offset_box, {.azimuth = 10, .elevation = 90}, 300, 300},            // straight down
        {offset_box, {.azimuth = 75, .elevation = -90, .fov_y = 100}, 300, 200},   // straight up
    };
    for (const Case& k : cases) {
        const render::Camera camera = render::frame_camera(k.box, k.framing, k.width, k.height);
        const Vec3 centre = (k.box.min + k.box.max) * 0.5;
        const double radius = length(k.box.size()) * 0.5;
        const raster::ClipPosition c = camera.clip(centre);
        EXPECT_NEAR(c.x / c.w, 0, 1e-12);
        EXPECT_NEAR(c.y / c.w, 0, 1e-12);
        // The eye looks from the direction asked for.
        const double az = k.framing.azimuth * std::numbers::pi / 180, el = k.framing.elevation * std::numbers::pi / 180;
        const Vec3 direction = (camera.eye - centre) * (1 / length(camera.eye - centre));
        EXPECT_NEAR(direction.y, std::sin(el), 1e-12);
        EXPECT_NEAR(direction.x, std::cos(el) * std::sin(az), 1e-12);
        const Extent e = sphere_extent(camera, centre, radius);
        EXPECT_LE(e.max_abs_ndc, 1 + 1e-9) << "the sphere leaves the frame";
        EXPECT_GE(e.max_abs_ndc, 0.99) << "the sphere does not fill the frame";
        EXPECT_GT(e.min_w, camera.near) << "the near plane cuts the sphere";
        // The basis is orthonormal and right-handed, and right is horizontal.
        EXPECT_NEAR(dot(camera.right, camera.up), 0, 1e-12);
        EXPECT_NEAR(camera.right.y, 0, 1e-12);
        EXPECT_NEAR(length(cross(camera.right, camera.up) - camera.back), 0, 1e-12);
    }
}

TEST(RenderCamera, DistanceMultipliesTheFittingDistance) {
    const Box3 box{{-1, -1, -1}, {1, 1, 1}};
    render::Framing near_framing, far_framing;
    far_framing.distance = 2.5;
    const render::Camera a = render::frame_camera(box, near_framing, 100, 100);
    const render::Camera b = render::frame_camera(box, far_framing, 100, 100);
    EXPECT_NEAR(length(b.eye), 2.5 * length(a.eye), 1e-12);
    // Fitting distance r / sin(fov / 2).
    EXPECT_NEAR(length(a.eye), std::sqrt(3.0) / std::sin(20 * std::numbers::pi / 180), 1e-12);
}

TEST(RenderCamera, InsideTheSphereTheNearPlaneStaysPositive) {
    render::Framing framing;
    framing.distance = 0.2;
    const render::Camera c = render::frame_camera({{0, 0, 0}, {1, 1, 1}}, framing, 64, 64);
    EXPECT_GT(c.near, 0);
    EXPECT_LT(c.near, 0.01);
}

TEST(RenderCamera, ProjectionIsGluPerspective) {
    render::Camera c;   // at (0, 0, 1) looking down -z, fov 40
    c.near = 0.5;
    c.far = 10;
    const raster::ClipPosition at_near = c.clip({0, 0, 0.5});
    const raster::ClipPosition at_far = c.clip({0, 0, -9});
    EXPECT_NEAR(at_near.z / at_near.w, -1, 1e-12);
    EXPECT_NEAR(at_far.z / at_far.w, 1, 1e-12);
    // A point on the top edge of the field of view.
    const double t = std::tan(20 * std::numbers::pi / 180);
    const raster::ClipPosition top = c.clip({0, 2 * t, -1});
    EXPECT_NEAR(top.y / top.w, 1, 1e-12);
    EXPECT_NEAR(top.w, 2, 1e-12);
}

}  // namespace
