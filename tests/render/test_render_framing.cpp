// The preview's default picture: framing on the projected bounds, the
// detected front, and the shadow-catching ground.
#include <meshtex/io.h>
#include <meshtex/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace meshtex;

namespace {

// A lumpy point cloud with no symmetry, off the origin.
std::vector<Vec3> cloud() {
    std::vector<Vec3> points;
    for (int i = 0; i < 400; ++i) {
        const double a = i * 2.399963, b = std::fmod(i * 0.618034, 1.0) * 2 - 1;
        const double r = 1 + 0.3 * std::sin(3 * a) + (i % 7 == 0 ? 0.8 : 0);
        points.push_back({5 + r * std::sqrt(1 - b * b) * std::cos(a) * 2.5, -3 + r * b, 1 + r * std::sqrt(1 - b * b) * std::sin(a)});
    }
    return points;
}

// Normalised device coordinates of p.
Vec2 ndc(const render::Camera& camera, Vec3 p) {
    const raster::ClipPosition c = camera.clip(p);
    return {c.x / c.w, c.y / c.w};
}

TEST(RenderFraming, ProjectedPointsFillTheFrameLessTheMargin) {
    const std::vector<Vec3> points = cloud();
    for (const auto& [az, el, fov, w, h] : {std::tuple{30.0, 20.0, 40.0, 512, 512}, std::tuple{-75.0, 60.0, 25.0, 1920, 1080},
                                          std::tuple{200.0, -40.0, 70.0, 300, 900}}) {
        render::Framing framing;
        framing.azimuth = az, framing.elevation = el, framing.fov_y = fov;
        const render::Camera camera = render::frame_points(points, framing, w, h);
        double x_max = 0, y_max = 0;
        for (const Vec3& p : points) {
            const Vec2 q = ndc(camera, p);
            ASSERT_GT(camera.clip(p).w, camera.near);
            x_max = std::max(x_max, std::abs(q.x)), y_max = std::max(y_max, std::abs(q.y));
        }
        const double limit = 1 - render::kFramingMargin;
        EXPECT_LE(x_max, limit + 1e-9);
        EXPECT_LE(y_max, limit + 1e-9);
        // Tight: the limiting axis reaches the margin.
        EXPECT_NEAR(std::max(x_max, y_max), limit, 1e-9) << az << "," << el;
    }
}

TEST(RenderFraming, DistanceScalesTheFitAndPointsOfNoExtentStillFrame) {
    const std::vector<Vec3> points = cloud();
    render::Framing near_framing, far_framing;
    far_framing.distance = 2;
    const render::Camera a = render::frame_points(points, near_framing, 256, 256);
    const render::Camera b = render::frame_points(points, far_framing, 256, 256);
    double a_max = 0, b_max = 0;
    for (const Vec3& p : points) {
        const Vec2 qa = ndc(a, p), qb = ndc(b, p);
        a_max = std::max({a_max, std::abs(qa.x), std::abs(qa.y)});
        b_max = std::max({b_max, std::abs(qb.x), std::abs(qb.y)});
    }
    EXPECT_LT(b_max, a_max * 0.75);   // about half as large, less the perspective
    const render::Camera single = render::frame_points({{1, 2, 3}}, near_framing, 64, 64);
    EXPECT_TRUE(std::isfinite(single.eye.x) && single.near > 0 && single.far > single.near);
}

// A sphere of n x 2n quads with fine ripples on the side facing `detail`
// (a horizontal unit vector): the detailed end a viewer should be shown.
Mesh rippled_sphere(Vec3 detail) {
    Mesh mesh;
    const int n = 48;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i < 2 * n; ++i) {
            const double theta = std::numbers::pi * j / n, phi = std::numbers::pi * i / n;
            const Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
            const double facing = std::max(0.0, dot(d, detail));
            const double ripple = 0.04 * facing * facing * std::sin(17 * theta) * std::sin(23 * phi);
            mesh.positions.push_back(d * (1 + ripple));
        }
    auto id = [n](int i, int j) { return uint32_t(j * 2 * n + (i % (2 * n))); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < 2 * n; ++i) mesh.add_face({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
    return mesh;
}

TEST(RenderFraming, FrontIsTheDetailedEndAndTurnsWithTheMesh) {
    EXPECT_EQ(render::detect_front_azimuth(rippled_sphere({1, 0, 0})), 90);
    EXPECT_EQ(render::detect_front_azimuth(rippled_sphere({-1, 0, 0})), 270);
    EXPECT_EQ(render::detect_front_azimuth(rippled_sphere({0, 0, -1})), 180);
    EXPECT_EQ(render::detect_front_azimuth(rippled_sphere({0, 0, 1})), 0);
    // No detailed end: glTF's +z.
    EXPECT_EQ(render::detect_front_azimuth(rippled_sphere({0, 1, 0})), 0);
    // Moved and scaled: the same answer; turned 90 degrees about +y (x to -z):
    // the answer turns with it.
    Mesh moved = rippled_sphere({1, 0, 0}), turned = moved;
    for (Vec3& p : moved.positions) p = p * 1e-3 + Vec3{1e4, -2e3, 5e3};
    for (Vec3& p : turned.positions) p = {p.z, p.y, -p.x};
    EXPECT_EQ(render::detect_front_azimuth(moved), 90);
    EXPECT_EQ(render::detect_front_azimuth(turned), 180);
}

Mesh read_obj(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    Diagnostics diag;
    return read_mesh(bytes.str(), MeshFormat::Obj, {path.string(), {}}, diag);
}

// The rows and columns of `image` that differ from `background`.
struct Extent {
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;
};
Extent covered(const Image& image, Vec3 background) {
    Extent e;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (std::abs(image.at(x, y, 0) - background.x) + std::abs(image.at(x, y, 1) - background.y) +
                    std::abs(image.at(x, y, 2) - background.z) > 1e-4)
                e.x0 = std::min(e.x0, x), e.y0 = std::min(e.y0, y), e.x1 = std::max(e.x1, x), e.y1 = std::max(e.y1, y);
    return e;
}

TEST(RenderFraming, SharedMeshesFillAtLeastFourFifthsOfTheFrame) {
    const std::filesystem::path data = MESHTEX_SHARED_DATA;
    if (!std::filesystem::exists(data / "meshes")) GTEST_SKIP() << "no shared data at " << data;
    for (const char* name : {"bunny", "spot_triangulated", "kitten", "teapot", "cowhead", "fish"}) {
        const std::filesystem::path path = data / "meshes" / (std::string(name) + ".obj");
        if (!std::filesystem::exists(path)) continue;
        const Mesh mesh = read_obj(path);
        for (const auto& [w, h] : {std::pair{160, 160}, std::pair{240, 120}}) {
            render::RenderOptions o;
            o.width = w, o.height = h;
            o.framing.front = render::FrontAxis::Detected;
            const Extent e = covered(render::render(mesh, o).image, o.background);
            ASSERT_GE(e.x1, 0) << name;
            const double fill = std::max(double(e.x1 - e.x0 + 1) / w, double(e.y1 - e.y0 + 1) / h);
            EXPECT_GE(fill, 0.8) << name << " " << w << "x" << h;
            // Nothing cut off: the border rows and columns are background.
            EXPECT_TRUE(e.x0 > 0 && e.y0 > 0 && e.x1 < w - 1 && e.y1 < h - 1) << name;
        }
    }
}

// A box standing on y = 0 above a light from the upper left.
Mesh standing_box() {
    Mesh mesh;
    for (int k = 0; k < 8; ++k) mesh.positions.push_back({k & 1 ? 0.5 : -0.5, k & 2 ? 1.5 : 0.0, k & 4 ? 0.5 : -0.5});
    for (auto f : {std::array<uint32_t, 4>{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}})
        mesh.add_face({f[0], f[1], f[2], f[3]});
    return mesh;
}

TEST(RenderFraming, GroundCatchesTheShadowAndChangesNothingElse) {
    const Mesh box = standing_box();
    render::RenderOptions o;
    o.width = o.height = 128;
    o.framing.distance = 1.6;
    o.shadows = true;
    const Image plain = render::render(box, o).image;
    o.ground = true;
    const Image grounded = render::render(box, o).image;
    int darker = 0, brighter = 0, box_changed = 0;
    for (size_t i = 0; i < plain.pixels.size(); ++i) {
        darker += grounded.pixels[i] < plain.pixels[i] - 1e-4f;
        brighter += grounded.pixels[i] > plain.pixels[i] + 1e-6f;
    }
    // Only background pixels change: the box's own pixels are identical.
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x)
            if (std::abs(plain.at(x, y, 1) - o.background.y) > 1e-6)
                box_changed += plain.at(x, y, 1) != grounded.at(x, y, 1);
    EXPECT_GT(darker, 3 * 200);        // a shadow of a few hundred pixels (3 channels)
    EXPECT_EQ(brighter, 0);
    EXPECT_EQ(box_changed, 0);
    // Seen from below there is no ground.
    o.framing.elevation = -30;
    const Image below = render::render(box, o).image;
    o.ground = false;
    EXPECT_EQ(below.pixels, render::render(box, o).image.pixels);
}

}  // namespace

namespace {

TEST(RenderFraming, SphereFitIsTheBoxCameraWhateverTheVertices) {
    // Two meshes of one bounding box: the sphere fit sees them from the same
    // camera, the projected bounds do not.
    Mesh a = standing_box(), b = standing_box();
    b.positions[6] = {-0.5, 0.2, 0.5};   // a corner pulled down: other outlines, the same box
    render::RenderOptions o;
    o.width = o.height = 64;
    o.framing.fit = render::Framing::Fit::BoundingSphere;
    const render::Camera ca = render::render(a, o).camera, cb = render::render(b, o).camera;
    const render::Camera box_camera = render::frame_camera(bounding_box(a.positions), o.framing, 64, 64);
    EXPECT_EQ(ca.eye.x, box_camera.eye.x);
    EXPECT_EQ(ca.eye.z, box_camera.eye.z);
    EXPECT_EQ(cb.eye.x, ca.eye.x);
    EXPECT_EQ(cb.eye.y, ca.eye.y);
    o.framing.fit = render::Framing::Fit::ProjectedBounds;
    EXPECT_NE(render::render(a, o).camera.eye.x, render::render(b, o).camera.eye.x);
}

}  // namespace
