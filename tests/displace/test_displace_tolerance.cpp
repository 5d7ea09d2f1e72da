// displace with a tolerance: the estimate holds against the analytic
// displaced surface of a plane (measured here, independently, at every
// facet's edge midpoints and centre), refinement goes where the height
// field has detail, and seams stay closed.
#include <meshtex/displace.h>
#include <meshtex/statistics.h>
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

using namespace meshtex;
using displace::DisplaceOptions;
using displace::DisplaceResult;

namespace {

constexpr double kPi = std::numbers::pi;

// The plane z = 0 over [0, 1]^2 as n x n quads with UV = (x, y).
Mesh quad_plane(int n) {
    Mesh mesh;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            mesh.positions.push_back({double(i) / n, double(j) / n, 0});
            mesh.uv.values.insert(mesh.uv.values.end(), {double(i) / n, double(j) / n});
        }
    auto id = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
            mesh.uv.indices.insert(mesh.uv.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

template <class F>
Image field_image(int w, int h, F f) {
    Image image(w, h, 1);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) image.at(i, j, 0) = float(f((i + 0.5) / w, 1 - (j + 0.5) / h));
    return image;
}

struct Sine {
    double operator()(double u, double v) const { return 0.05 * std::sin(4 * kPi * u) * std::sin(4 * kPi * v); }
};

// One narrow bump, flat elsewhere: detail in one place.
struct Bump {
    double operator()(double u, double v) const {
        double r2 = (u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7);
        return 0.08 * std::exp(-r2 / (2 * 0.025 * 0.025));
    }
};

// The same plane as 2 n^2 triangles (each quad cut along the same
// diagonal), for Loop. With its corners sharp, Loop's limit of this regular
// lattice is the plane itself, each point at its own UV (the scheme
// reproduces linear functions there), so plane_error applies unchanged.
Mesh triangle_plane(int n) {
    Mesh quads = quad_plane(n), mesh;
    mesh.positions = quads.positions;
    mesh.uv.values = quads.uv.values;
    for (size_t f = 0; f < quads.face_count(); ++f) {
        const uint32_t* v = &quads.face_vertices[quads.face_begin(f)];
        for (auto [a, b, c] : {std::array{v[0], v[1], v[2]}, {v[0], v[2], v[3]}}) {
            mesh.add_face({a, b, c});
            mesh.uv.indices.insert(mesh.uv.indices.end(), {a, b, c});
        }
    }
    for (uint32_t corner : {0u, uint32_t(n), uint32_t(n * (n + 1)), uint32_t((n + 1) * (n + 1) - 1)})
        mesh.corners.push_back({corner, 10});   // Sdc's infinitely sharp
    return mesh;
}

DisplaceOptions bilinear_surface(double tolerance) {
    DisplaceOptions options;
    options.tolerance = tolerance;
    options.subdivision.scheme = subdiv::Scheme::Bilinear;   // the plane's own faces
    options.sampler.wrap = texture::Wrap::Clamp;
    return options;
}

DisplaceResult run(const Mesh& mesh, const Image& image, const DisplaceOptions& options) {
    Diagnostics diag;
    return displace::displace(mesh, image, options, "plane.obj", "height.exr", diag);
}

// The largest distance, measured vertically, between the displaced plane's
// facets and z = f(x, y), at every facet's corners, edge midpoints and
// centre (both diagonals' midpoints for quads).
template <class F>
double plane_error(const Mesh& mesh, F f) {
    double worst = 0;
    auto check = [&](Vec3 p) { worst = std::max(worst, std::abs(p.z - f(p.x, p.y))); };
    for (size_t face = 0; face < mesh.face_count(); ++face) {
        uint32_t n = mesh.face_size(face);
        const uint32_t* v = &mesh.face_vertices[mesh.face_begin(face)];
        for (uint32_t k = 0; k < n; ++k) {
            check(mesh.positions[v[k]]);
            check((mesh.positions[v[k]] + mesh.positions[v[(k + 1) % n]]) * 0.5);
        }
        if (n == 4) {
            check((mesh.positions[v[0]] + mesh.positions[v[2]]) * 0.5);
            check((mesh.positions[v[1]] + mesh.positions[v[3]]) * 0.5);
        } else {
            check((mesh.positions[v[0]] + mesh.positions[v[1]] + mesh.positions[v[2]]) * (1.0 / 3));
        }
    }
    return worst;
}

// Bilinear reconstruction of f from W texels errs by at most
// 2 (1/W)^2 / 8 max|f''|; plus float rounding of the texels.
constexpr int kTexels = 256;
double reconstruction_bound(double max_second_derivative) {
    return 2.0 / (8.0 * kTexels * kTexels) * max_second_derivative + 1e-7;
}

}  // namespace

TEST(DisplaceToTolerance, PlaneLiesWithinTheToleranceOfTheAnalyticSurface) {
    Image image = field_image(kTexels, kTexels, Sine{});
    double tolerance = 2e-3;
    DisplaceResult result = run(quad_plane(4), image, bilinear_surface(tolerance));
    EXPECT_TRUE(result.tolerance_met);
    EXPECT_LE(result.max_error, tolerance);
    double error = plane_error(result.mesh, Sine{});
    double slack = reconstruction_bound(0.05 * 16 * kPi * kPi);
    EXPECT_LE(error, tolerance + slack);
    EXPECT_GT(error, tolerance / 10);   // the estimate is not wildly pessimistic
    EXPECT_LE(error, result.max_error + slack);
}

// The faces a uniform level needs for the same measured error, against the
// tolerance's: uniform refinement must cut the flat region as finely as the
// bump.
TEST(DisplaceToTolerance, RefinesOnlyWhereTheHeightFieldNeedsIt) {
    Image image = field_image(kTexels, kTexels, Bump{});
    Mesh plane = quad_plane(8);
    double tolerance = 1e-3;
    DisplaceResult adaptive = run(plane, image, bilinear_surface(tolerance));
    EXPECT_TRUE(adaptive.tolerance_met);
    double slack = reconstruction_bound(0.08 / (0.025 * 0.025));
    EXPECT_LE(plane_error(adaptive.mesh, Bump{}), tolerance + slack);

    DisplaceOptions uniform;
    uniform.subdivision.scheme = subdiv::Scheme::Bilinear;
    uniform.sampler.wrap = texture::Wrap::Clamp;
    int level = 0;
    Mesh refined;
    for (; level <= 8; ++level) {
        uniform.levels = level;
        refined = run(plane, image, uniform).mesh;
        if (plane_error(refined, Bump{}) <= tolerance) break;
    }
    ASSERT_LE(level, 8);
    EXPECT_LT(adaptive.mesh.face_count() * 4, refined.face_count()) << adaptive.mesh.face_count();
    EXPECT_GE(adaptive.uniform_levels, level);   // the estimate's uniform level is no finer than needed
    EXPECT_EQ(adaptive.uniform_faces, plane.face_count() << (2 * adaptive.uniform_levels));
}

TEST(DisplaceToTolerance, BicubicAndRelativeTolerance) {
    Image image = field_image(kTexels, kTexels, Sine{});
    DisplaceOptions options = bilinear_surface(1e-3);
    options.tolerance_relative = true;   // of the diagonal, sqrt 2
    options.sampler.filter = texture::Filter::Bicubic;
    DisplaceResult result = run(quad_plane(4), image, options);
    EXPECT_DOUBLE_EQ(result.tolerance, 1e-3 * std::sqrt(2.0));
    EXPECT_LE(plane_error(result.mesh, Sine{}), result.tolerance + reconstruction_bound(0.05 * 16 * kPi * kPi));
}

// A revolved sphere under Catmull-Clark: the seam u = 0 | 1 samples a
// discontinuous height, and the tessellation still closes.
TEST(DisplaceToTolerance, SphereSeamStaysClosed) {
    std::vector<Vec2> profile;
    for (int j = 0; j <= 8; ++j) profile.push_back({std::sin(kPi * j / 8), -std::cos(kPi * j / 8)});
    Diagnostics diag;
    Mesh sphere = uv::revolve(profile, {}, "sphere.profile", diag).mesh;
    Image ramp = field_image(64, 32, [](double u, double v) { return u + 0.1 * v; });
    DisplaceOptions options;
    options.tolerance = 0.01;
    options.scale = 0.2;
    options.sampler.wrap = texture::Wrap::Clamp;
    DisplaceResult result = run(sphere, ramp, options);
    MeshStatistics stats = compute_statistics(result.mesh);
    EXPECT_EQ(stats.boundary_edges, 0u);
    EXPECT_EQ(stats.non_manifold_edges, 0u);
    EXPECT_EQ(stats.components, 1u);
    EXPECT_GT(result.seam_vertices, 10u);
    EXPECT_GT(result.max_displacement, 0.1);
}

TEST(DisplaceToTolerance, Errors) {
    Image image = field_image(8, 8, Sine{});
    Mesh plane = quad_plane(2);
    auto status = [&](const DisplaceOptions& options) {
        try {
            run(plane, image, options);
        } catch (const Error& e) {
            return e.status();
        }
        return ExitStatus::Success;
    };
    DisplaceOptions options = bilinear_surface(0.01);
    options.sampler.filter = texture::Filter::Nearest;
    EXPECT_EQ(status(options), ExitStatus::Usage);
    options = bilinear_surface(0.01);
    options.levels = 1;
    EXPECT_EQ(status(options), ExitStatus::Usage);
    options = bilinear_surface(0.01);
    options.normals = displace::NormalSource::Mesh;
    EXPECT_EQ(status(options), ExitStatus::Usage);
    options = bilinear_surface(-1);
    EXPECT_EQ(status(options), ExitStatus::Usage);
    EXPECT_EQ(status(bilinear_surface(0.01)), ExitStatus::Success);
}

// One face under a narrow bump: 128 segments per edge leave the bump's
// facets above the tolerance (h^2/8 f'' = 9.8e-4 at h = 1/128), so the face's
// domain is cut into squares, and the analytic surface confirms the result.
// The same under Loop: the triangle faces under the bump are cut into
// triangles of their domain, matched across their edges.
TEST(DisplaceToTolerance, ALoopFaceBeyondOneRateIsSplitIntoTriangles) {
    Image image = field_image(kTexels, kTexels, Bump{});
    const double tolerance = 3e-4;
    DisplaceOptions options = bilinear_surface(tolerance);
    options.subdivision.scheme = subdiv::Scheme::Loop;
    options.subdivision.uv_interpolation = subdiv::UvInterpolation::All;
    DisplaceResult result = run(triangle_plane(2), image, options);
    EXPECT_TRUE(result.tolerance_met);
    EXPECT_GT(result.split_faces, 0u);
    EXPECT_LE(result.max_error, tolerance);
    EXPECT_LE(plane_error(result.mesh, Bump{}), tolerance + reconstruction_bound(0.08 / (0.025 * 0.025)));
    MeshStatistics stats = compute_statistics(result.mesh);
    EXPECT_EQ(stats.non_manifold_edges, 0u);
    EXPECT_EQ(stats.boundary_loops, 1u);   // a crack or T-junction would open another
    EXPECT_EQ(stats.components, 1u);
    EXPECT_EQ(result.mesh.corner_count(), 3 * result.mesh.face_count());

    DisplaceOptions capped = options;
    capped.subdivision.max_faces = 2000;
    DisplaceResult within = run(triangle_plane(2), image, capped);
    EXPECT_TRUE(within.budget_exceeded);
    EXPECT_FALSE(within.tolerance_met);
    EXPECT_LE(within.mesh.face_count(), 2000u);
    EXPECT_GT(within.max_error, tolerance);
}

TEST(DisplaceToTolerance, AFaceBeyondOneRateIsSplitIntoSquares) {
    Image image = field_image(kTexels, kTexels, Bump{});
    const double tolerance = 3e-4;
    DisplaceResult result = run(quad_plane(1), image, bilinear_surface(tolerance));
    EXPECT_TRUE(result.tolerance_met);
    EXPECT_EQ(result.split_faces, 1u);
    EXPECT_LE(result.max_error, tolerance);
    EXPECT_LE(plane_error(result.mesh, Bump{}), tolerance + reconstruction_bound(0.08 / (0.025 * 0.025)));
    MeshStatistics stats = compute_statistics(result.mesh);
    EXPECT_EQ(stats.non_manifold_edges, 0u);
    EXPECT_EQ(stats.components, 1u);

    // Under a budget, the finest output within it, and the result says so.
    DisplaceOptions capped = bilinear_surface(tolerance);
    capped.subdivision.max_faces = 2000;
    DisplaceResult within = run(quad_plane(1), image, capped);
    EXPECT_TRUE(within.budget_exceeded);
    EXPECT_FALSE(within.tolerance_met);
    EXPECT_LE(within.mesh.face_count(), 2000u);
    EXPECT_GT(within.max_error, tolerance);
}
