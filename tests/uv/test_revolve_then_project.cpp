// Cross-checks between the uv module's parts: a projection applied to a
// surface of revolution must reproduce the revolution's own, analytic UVs,
// and the distortion metrics of a cylinder must match the closed form.
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace meshtex;

namespace {

// M points on the unit semicircle from the -y pole to the +y pole, evenly
// spaced in angle, so ring j's exact arc fraction is j / (M - 1).
std::vector<Vec2> semicircle(int points) {
    std::vector<Vec2> profile;
    for (int j = 0; j < points; ++j) {
        double phi = std::numbers::pi * j / (points - 1);
        profile.push_back({std::sin(phi), -std::cos(phi)});
    }
    profile.front().x = 0;
    profile.back().x = 0;
    return profile;
}

uv::RevolveResult revolve_sphere(int rings, int segments, bool triangulate) {
    uv::RevolveOptions options;
    options.segments = segments;
    options.triangulate = triangulate;
    Diagnostics diag;
    return uv::revolve(semicircle(rings), options, "sphere.profile", diag);
}

Vec2 corner_uv(const Mesh& mesh, size_t corner) {
    const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
    return {uv[0], uv[1]};
}

}  // namespace

// Sphere mapping about the revolution's own axis and seam gives back u = i/N
// and the arc fraction v at every corner, seam and pole corners included
// (the pole's u is the mean of its face's other corners: (i + 1/2) / N).
TEST(RevolveThenProject, SphereMapReproducesTheRevolutionUVs) {
    for (bool triangulate : {false, true}) {
        uv::RevolveResult sphere = revolve_sphere(17, 24, triangulate);
        Mesh mapped = sphere.mesh;
        uv::ProjectionOptions options;
        options.map = uv::Projection::Sphere;
        options.center = Vec3{0, 0, 0};
        options.axis = Vec3{0, 1, 0};
        options.seam = Vec3{1, 0, 0};
        options.replace = true;
        uv::ProjectionResult result = uv::project(mapped, options, "sphere");
        EXPECT_EQ(result.pierced_faces, 0u);
        ASSERT_EQ(mapped.corner_count(), sphere.mesh.corner_count());
        double worst = 0;
        for (size_t c = 0; c < mapped.corner_count(); ++c) {
            Vec2 expected = corner_uv(sphere.mesh, c), got = corner_uv(mapped, c);
            worst = std::max({worst, std::abs(got.x - expected.x), std::abs(got.y - expected.y)});
        }
        EXPECT_LT(worst, 1e-9) << (triangulate ? "triangles" : "quads");
    }
}

// A cylinder's side revolved from the segment (1, 0)-(1, h), in three
// bands so no face spans more than half the texture in v, and mapped
// cylindrically: each face's Jacobian UV -> 3D has singular values
// a = chord / (1/N) = 2 N sin(pi/N) across and b = h along the axis, so
// Sander's L2 = sqrt((a^2 + b^2) / (2 a b)) after the global normalisation.
TEST(RevolveThenProject, CylinderMapStretchMatchesTheClosedForm) {
    const int n = 32;
    const double a = 2 * n * std::sin(std::numbers::pi / n);
    for (double h : {2 * std::numbers::pi, 1.0}) {
        uv::RevolveOptions options;
        options.segments = n;
        Diagnostics diag;
        Mesh mesh = uv::revolve({{1, 0}, {1, h / 3}, {1, 2 * h / 3}, {1, h}}, options, "side.profile", diag).mesh;
        uv::ProjectionOptions map;
        map.map = uv::Projection::Cylinder;
        map.axis = Vec3{0, 1, 0};
        map.seam = Vec3{1, 0, 0};
        map.replace = true;
        uv::project(mesh, map, "side");
        uv::DistortionMetrics m = uv::measure_distortion(mesh);
        double expected = std::sqrt((a * a + h * h) / (2 * a * h));
        EXPECT_NEAR(m.l2_stretch, expected, 1e-9) << "h = " << h;
        EXPECT_NEAR(m.angle_distortion, std::max(a, h) / std::min(a, h), 1e-9);
        EXPECT_EQ(m.flipped, 0u);
        EXPECT_EQ(m.spanning, 0u);
        EXPECT_EQ(m.overlap_texels, 0u);
    }
}
