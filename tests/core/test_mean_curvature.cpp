// mean_curvature on surfaces built in code whose mean curvature is known in
// closed form: spheres (1/R), cylinders (1/(2R)), planes (0), the saddle
// z = x^2 - y^2 (0 at the origin) and the paraboloid z = a(x^2 + y^2) (2a at
// the origin). Each test records the error it measured (RecordProperty, in
// the XML report).
#include <meshtex/core.h>
#include <meshtex/curvature.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace meshtex {
namespace {

constexpr double pi = std::numbers::pi;

// The icosahedron's faces split `levels` times into four and its vertices
// pushed onto the sphere of radius `radius` about the origin; faces
// counter-clockwise seen from outside.
Mesh icosphere(int levels, double radius) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3> unit = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<uint32_t, 3>> faces = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (Vec3& p : unit) p = normalized(p);
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
        auto middle = [&](uint32_t a, uint32_t b) {
            auto [it, added] = midpoint.try_emplace({std::min(a, b), std::max(a, b)}, uint32_t(unit.size()));
            if (added) unit.push_back(normalized(unit[a] + unit[b]));
            return it->second;
        };
        std::vector<std::array<uint32_t, 3>> finer;
        for (auto [a, b, c] : faces) {
            uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
        }
        faces = std::move(finer);
    }
    Mesh mesh;
    for (const Vec3& p : unit) mesh.positions.push_back(p * radius);
    for (auto [a, b, c] : faces) mesh.add_face({a, b, c});
    return mesh;
}

// A latitude-longitude sphere: `stacks` rings of `slices` quads between the
// poles (triangle fans at the poles), faces counter-clockwise from outside.
Mesh uv_sphere(uint32_t stacks, uint32_t slices, double radius) {
    Mesh mesh;
    mesh.positions.push_back({0, 0, radius});
    for (uint32_t i = 1; i < stacks; ++i)
        for (uint32_t j = 0; j < slices; ++j) {
            const double theta = pi * i / stacks, phi = 2 * pi * j / slices;
            mesh.positions.push_back(Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                          std::cos(theta)} * radius);
        }
    const uint32_t south = uint32_t(mesh.positions.size());
    mesh.positions.push_back({0, 0, -radius});
    auto id = [slices](uint32_t ring, uint32_t j) { return 1 + (ring - 1) * slices + j % slices; };
    for (uint32_t j = 0; j < slices; ++j) {
        mesh.add_face({0, id(1, j), id(1, j + 1)});
        for (uint32_t ring = 1; ring + 1 < stacks; ++ring)
            mesh.add_face({id(ring, j), id(ring + 1, j), id(ring + 1, j + 1), id(ring, j + 1)});
        mesh.add_face({south, id(stacks - 1, j + 1), id(stacks - 1, j)});
    }
    return mesh;
}

// An open cylinder about the z axis, `rows` rings of `slices` quads split
// into triangles along one diagonal, faces counter-clockwise from outside.
// Vertex (ring, j) is ring * slices + j; rings 0 and `rows` are the ends.
Mesh open_cylinder(uint32_t rows, uint32_t slices, double radius, double height) {
    Mesh mesh;
    for (uint32_t ring = 0; ring <= rows; ++ring)
        for (uint32_t j = 0; j < slices; ++j) {
            const double phi = 2 * pi * j / slices;
            mesh.positions.push_back({radius * std::cos(phi), radius * std::sin(phi), height * ring / rows});
        }
    auto id = [slices](uint32_t ring, uint32_t j) { return ring * slices + j % slices; };
    for (uint32_t ring = 0; ring < rows; ++ring)
        for (uint32_t j = 0; j < slices; ++j) {
            mesh.add_face({id(ring, j), id(ring, j + 1), id(ring + 1, j + 1)});
            mesh.add_face({id(ring, j), id(ring + 1, j + 1), id(ring + 1, j)});
        }
    return mesh;
}

// A (2n+1) x (2n+1) vertex grid over [-1, 1]^2 at height z(x, y), two
// triangles per cell, counter-clockwise seen from +z. The centre vertex,
// at the origin, is index centre_of(n).
template <class Height>
Mesh height_patch(int n, Height z) {
    Mesh mesh;
    for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
            const double x = double(i) / n, y = double(j) / n;
            mesh.positions.push_back({x, y, z(x, y)});
        }
    auto id = [n](int i, int j) { return uint32_t((j + n) * (2 * n + 1) + i + n); };
    for (int j = -n; j < n; ++j)
        for (int i = -n; i < n; ++i) {
            mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}
uint32_t centre_of(int n) { return uint32_t(n * (2 * n + 1) + n); }

Mesh reversed(Mesh mesh) {
    for (size_t f = 0; f < mesh.face_count(); ++f)
        std::reverse(mesh.face_vertices.begin() + mesh.face_begin(f), mesh.face_vertices.begin() + mesh.face_offsets[f + 1]);
    return mesh;
}

// Vertices on an edge that one face uses, counted the obvious slow way.
std::vector<bool> boundary_of(const Mesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = 0; k < mesh.face_size(f); ++k) {
            uint32_t a = mesh.face_vertices[mesh.face_begin(f) + k];
            uint32_t b = mesh.face_vertices[mesh.face_begin(f) + (k + 1) % mesh.face_size(f)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    std::vector<bool> boundary(mesh.vertex_count(), false);
    for (auto [edge, count] : uses)
        if (count == 1) boundary[edge.first] = boundary[edge.second] = true;
    return boundary;
}

double max_relative_error(const std::vector<double>& h, double expected) {
    double worst = 0;
    for (double v : h) worst = std::max(worst, std::abs(v - expected) / std::abs(expected));
    return worst;
}

void record(const std::string& key, double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    ::testing::Test::RecordProperty(key, text);
}

class SphereOfRadius : public ::testing::TestWithParam<double> {};

TEST_P(SphereOfRadius, IcosphereIsOneOverRadiusEverywhereWithinOnePercent) {
    const double radius = GetParam();
    const Mesh mesh = icosphere(5, radius);
    const std::vector<double> h = mean_curvature(mesh, "sphere");
    ASSERT_EQ(h.size(), mesh.vertex_count());
    const double error = max_relative_error(h, 1 / radius);
    record("max_relative_error", error);
    EXPECT_LT(error, 0.01);
}

TEST_P(SphereOfRadius, ReversedFacesFlipTheSign) {
    const double radius = GetParam();
    const Mesh mesh = icosphere(3, radius);
    const std::vector<double> h = mean_curvature(mesh, "sphere"), flipped = mean_curvature(reversed(mesh), "sphere");
    ASSERT_EQ(flipped.size(), h.size());
    for (size_t v = 0; v < h.size(); ++v) {
        EXPECT_GT(h[v], 0) << v;
        EXPECT_NEAR(flipped[v], -h[v], 1e-12 * h[v]) << v;
    }
}

TEST_P(SphereOfRadius, LatitudeLongitudeSphereIsOneOverRadiusWithinOnePercent) {
    const double radius = GetParam();
    const std::vector<double> h = mean_curvature(uv_sphere(64, 128, radius), "sphere");
    const double error = max_relative_error(h, 1 / radius);
    record("max_relative_error", error);
    EXPECT_LT(error, 0.01);
}

TEST(MeanCurvature, IrregularSphereIsOneOverRadiusWithinSixPercent) {
    // Vertices moved tangentially by up to 15% of an edge: obtuse triangles
    // appear, and the cotangent operator is known not to converge pointwise
    // on such meshes (Xu 2004; Hildebrandt, Polthier, Wardetzky 2006), so the
    // bound is loose and pins down only that it gets no worse.
    Mesh mesh = icosphere(4, 1.0);
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
        const double k = double(v);
        const Vec3 shift{std::sin(12.9898 * k), std::sin(78.233 * k), std::sin(37.719 * k)};
        mesh.positions[v] = normalized(mesh.positions[v] + shift * (0.3 * 0.5 / 16));
    }
    const double error = max_relative_error(mean_curvature(mesh, "sphere"), 1.0);
    record("max_relative_error", error);
    EXPECT_LT(error, 0.06);
}

INSTANTIATE_TEST_SUITE_P(Radii, SphereOfRadius, ::testing::Values(1.0, 0.01, 1e4));

TEST(MeanCurvature, ScalingByAPowerOfTwoScalesTheCurvatureExactly) {
    Mesh mesh = icosphere(3, 0.7);
    const std::vector<double> h = mean_curvature(mesh, "sphere");
    for (Vec3& p : mesh.positions) p = p * 0x1p-300;
    const std::vector<double> tiny = mean_curvature(mesh, "sphere");
    for (size_t v = 0; v < h.size(); ++v) EXPECT_EQ(tiny[v], h[v] * 0x1p300) << v;
}

TEST(MeanCurvature, HugeAndTinyMeshesStayFinite) {
    for (double radius : {1e150, 1e-150}) {
        const std::vector<double> h = mean_curvature(icosphere(3, radius), "sphere");
        EXPECT_LT(max_relative_error(h, 1 / radius), 0.01) << radius;
    }
}

TEST(MeanCurvature, CylinderInteriorIsOneOverTwiceTheRadius) {
    for (double radius : {1.0, 0.01, 1e4}) {
        const Mesh mesh = open_cylinder(40, 96, radius, 2 * radius);
        const std::vector<double> h = mean_curvature(mesh, "cylinder");
        const std::vector<bool> boundary = boundary_of(mesh);
        double error = 0;
        for (size_t v = 0; v < h.size(); ++v)
            if (!boundary[v]) error = std::max(error, std::abs(h[v] * 2 * radius - 1));
        record("max_relative_error_interior_R" + std::to_string(radius), error);
        EXPECT_LT(error, 0.01) << radius;
    }
}

TEST(MeanCurvature, CylinderEndTakesItsInteriorNeighboursValue) {
    // Rings of different radii (a surface of revolution), so that rings 1
    // and 2 differ.
    Mesh mesh = open_cylinder(3, 24, 1.0, 3.0);
    const double ring_radius[4] = {1.0, 1.3, 1.5, 1.6};
    for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
        Vec3& p = mesh.positions[v];
        const double r = ring_radius[v / 24];
        p.x *= r, p.y *= r;
    }
    const std::vector<double> h = mean_curvature(mesh, "cylinder");
    const std::vector<bool> boundary = boundary_of(mesh);
    // The interior neighbours of end vertex (0, j) are (1, j) and (1, j + 1),
    // of (3, j) they are (2, j - 1) and (2, j); each ring shares one value.
    for (uint32_t j = 0; j < 24; ++j) {
        ASSERT_TRUE(boundary[j]);
        ASSERT_FALSE(boundary[24 + j]);
        EXPECT_NEAR(h[j], h[24 + (j + 1) % 24], 1e-12) << j;
        EXPECT_NEAR(h[3 * 24 + j], h[2 * 24 + j], 1e-12) << j;
    }
    EXPECT_GT(std::abs(h[24] - h[48]), 1e-6);
}

TEST(MeanCurvature, BoundaryWeightsAreTheNeighboursMixedAreas) {
    // An uneven curved patch, so that neighbouring values and areas differ.
    const int n = 4;
    Mesh mesh = height_patch(n, [](double x, double y) { return 0.3 * x * x + 0.1 * y * y * y + 0.2 * x; });
    const std::vector<double> h = mean_curvature(mesh, "patch");
    const std::vector<bool> boundary = boundary_of(mesh);
    auto id = [n](int i, int j) { return uint32_t((j + n) * (2 * n + 1) + i + n); };
    // The left edge vertex (-n, j) for |j| < n - 1 has edge neighbours
    // (-n, j +- 1) (boundary), (-n + 1, j) and (-n + 1, j + 1) (interior,
    // from the diagonal of the cell above it).
    const std::vector<double> area = [&] {
        // Mixed areas worked out independently: Meyer's rule from the angles
        // themselves (acos) and tan, not from dot / cross.
        std::vector<double> a(mesh.vertex_count(), 0.0);
        for (size_t f = 0; f < mesh.face_count(); ++f) {
            const uint32_t* v = &mesh.face_vertices[3 * f];
            const Vec3 p[3] = {mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]};
            const double area_t = length(cross(p[1] - p[0], p[2] - p[0])) / 2;
            double angle[3];
            for (int i = 0; i < 3; ++i) {
                const Vec3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
                angle[i] = std::acos(dot(u, w) / (length(u) * length(w)));
            }
            for (int i = 0; i < 3; ++i) {
                const int j = (i + 1) % 3, k = (i + 2) % 3;
                if (angle[i] > pi / 2) a[v[i]] += area_t / 2;
                else if (angle[j] > pi / 2 || angle[k] > pi / 2) a[v[i]] += area_t / 4;
                else {
                    const Vec3 ij = p[j] - p[i], ik = p[k] - p[i];
                    a[v[i]] += (dot(ik, ik) / std::tan(angle[j]) + dot(ij, ij) / std::tan(angle[k])) / 8;
                }
            }
        }
        return a;
    }();
    for (int j = -n + 1; j < n - 1; ++j) {
        const uint32_t edge = id(-n, j), a = id(-n + 1, j), b = id(-n + 1, j + 1);
        ASSERT_TRUE(boundary[edge]);
        ASSERT_FALSE(boundary[a] || boundary[b]);
        const double expected = (area[a] * h[a] + area[b] * h[b]) / (area[a] + area[b]);
        EXPECT_NEAR(h[edge], expected, 1e-9 * std::abs(expected)) << j;
    }
    // A corner whose neighbours are all boundary gets 0.
    EXPECT_EQ(h[id(n, -n)], 0);
}

TEST(MeanCurvature, StripOneTriangleWideIsZero) {
    const std::vector<double> h = mean_curvature(open_cylinder(1, 12, 1.0, 0.5), "strip");
    for (double v : h) EXPECT_EQ(v, 0);
}

TEST(MeanCurvature, PlaneIsZero) {
    // A regular grid, the same jittered within the plane, and the jittered
    // grid tilted out of the coordinate planes: zero up to rounding.
    const int n = 12;
    const double spacing = 1.0 / n;
    auto jitter = [](int i, int j) { return 0.3 * std::sin(12.9898 * i + 78.233 * j); };
    const Vec3 u = normalized({1, 2, 0.5}), w = normalized(cross(u, {0.3, -1, 2}));
    for (int variant = 0; variant < 3; ++variant) {
        Mesh mesh = height_patch(n, [](double, double) { return 0.0; });
        for (int j = -n + 1; j < n; ++j)
            for (int i = -n + 1; i < n; ++i) {
                Vec3& p = mesh.positions[uint32_t((j + n) * (2 * n + 1) + i + n)];
                if (variant >= 1) p = p + Vec3{jitter(i, j), jitter(j, -i), 0} * spacing;
            }
        if (variant == 2)
            for (Vec3& p : mesh.positions) p = u * p.x + w * p.y + Vec3{3, -1, 2};
        const std::vector<double> h = mean_curvature(mesh, "plane");
        double worst = 0;
        for (double v : h) worst = std::max(worst, std::abs(v) * spacing);
        record("max_abs_H_times_spacing_variant" + std::to_string(variant), worst);
        EXPECT_LT(worst, 1e-12) << variant;
    }
}

TEST(MeanCurvature, SaddleIsZeroAtTheCentre) {
    const int n = 20;
    const std::vector<double> h = mean_curvature(height_patch(n, [](double x, double y) { return x * x - y * y; }), "saddle");
    record("abs_H_centre", std::abs(h[centre_of(n)]));
    // Against the scale of the principal curvatures there, |k1| = |k2| = 2.
    EXPECT_LT(std::abs(h[centre_of(n)]), 0.02);
}

TEST(MeanCurvature, ParaboloidIsTwiceItsCoefficientAtTheCentre) {
    // Seen from +z (the faces' normal side) the bowl bends towards the
    // normal, unlike a sphere from outside, so H(0) = -2a; reversed, +2a.
    const int n = 20;
    for (double a : {0.5, 2.0}) {
        const Mesh mesh = height_patch(n, [a](double x, double y) { return a * (x * x + y * y); });
        const double up = mean_curvature(mesh, "paraboloid")[centre_of(n)];
        const double down = mean_curvature(reversed(mesh), "paraboloid")[centre_of(n)];
        record("relative_error_a" + std::to_string(a), std::abs(-up / (2 * a) - 1));
        EXPECT_NEAR(up, -2 * a, 0.03 * 2 * a) << a;
        EXPECT_NEAR(down, 2 * a, 0.03 * 2 * a) << a;
    }
}

// The mean curvature of the graph z = f(x, y) with the normal up, in
// mean_curvature's sign (a sphere from outside positive, so the graph's
// usual div(grad f / sqrt(1 + |grad f|^2)) / 2 negated), from f's
// derivatives.
double graph_mean_curvature(double fx, double fy, double fxx, double fxy, double fyy) {
    const double g = 1 + fx * fx + fy * fy;
    return -((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) / (2 * g * std::sqrt(g));
}

TEST(MeanCurvature, HeightFieldsFollowTheAnalyticCurvatureAwayFromTheCentre) {
    const int n = 40;
    struct Case {
        const char* name;
        double (*z)(double, double);
        double (*h)(double, double);
    };
    const Case cases[] = {
        {"saddle", [](double x, double y) { return x * x - y * y; },
         [](double x, double y) { return graph_mean_curvature(2 * x, -2 * y, 2, 0, -2); }},
        {"paraboloid", [](double x, double y) { return 0.5 * (x * x + y * y); },
         [](double x, double y) { return graph_mean_curvature(x, y, 1, 0, 1); }},
    };
    for (const Case& c : cases) {
        const Mesh mesh = height_patch(n, c.z);
        const std::vector<double> h = mean_curvature(mesh, c.name);
        double worst = 0;
        for (size_t v = 0; v < h.size(); ++v) {
            const Vec3 p = mesh.positions[v];
            if (std::abs(p.x) <= 0.5 && std::abs(p.y) <= 0.5)
                worst = std::max(worst, std::abs(h[v] - c.h(p.x, p.y)));
        }
        record(std::string("max_abs_error_") + c.name, worst);
        // Against curvatures of order 1 to 2 there.
        EXPECT_LT(worst, 0.03) << c.name;
    }
}

TEST(MeanCurvature, ZeroAreaTrianglesGiveFiniteValues) {
    Mesh mesh = icosphere(3, 1.0);
    const uint32_t a = mesh.face_vertices[0], b = mesh.face_vertices[1];
    // A sliver on edge a-b (its third vertex the edge's midpoint, so no
    // area), and a triangle of three coincident points.
    const uint32_t mid = uint32_t(mesh.vertex_count());
    mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]) * 0.5);
    mesh.add_face({a, b, mid});
    const uint32_t point = uint32_t(mesh.vertex_count());
    mesh.positions.insert(mesh.positions.end(), 3, Vec3{0.1, 0.2, 0.3});
    mesh.add_face({point, point + 1, point + 2});
    const std::vector<double> h = mean_curvature(mesh, "degenerate");
    for (uint32_t v = 0; v < mid; ++v) EXPECT_NEAR(h[v], 1.0, 0.02) << v;
    // The midpoint has no area of its own: the mean of a and b.
    EXPECT_NEAR(h[mid], 1.0, 0.02);
    for (uint32_t v = point; v < point + 3; ++v) EXPECT_EQ(h[v], 0) << v;
}

TEST(MeanCurvature, QuadsCountAsTheirFanTriangles) {
    const Mesh quads = uv_sphere(16, 32, 2.0);
    Mesh triangles = quads;
    triangulate(triangles);
    const std::vector<double> h = mean_curvature(quads, "quads");
    EXPECT_EQ(h, mean_curvature(triangles, "triangles"));
    for (double v : h) EXPECT_TRUE(std::isfinite(v) && v > 0);
}

TEST(MeanCurvature, UnusedVertexIsZero) {
    Mesh mesh = icosphere(2, 1.0);
    mesh.positions.push_back({5, 5, 5});
    EXPECT_EQ(mean_curvature(mesh, "sphere").back(), 0);
}

TEST(MeanCurvature, ResultDoesNotDependOnTheThreadCount) {
    const Mesh mesh = icosphere(5, 1.0);   // 20480 faces: several chunks
    set_thread_count(1);
    const std::vector<double> one = mean_curvature(mesh, "sphere");
    set_thread_count(4);
    const std::vector<double> four = mean_curvature(mesh, "sphere");
    set_thread_count(0);
    EXPECT_EQ(one, four);
}

TEST(MeanCurvature, MeshWithoutFacesIsInvalidInput) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}};
    try {
        mean_curvature(mesh, "empty.obj");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "empty.obj");
        EXPECT_STREQ(e.what(), "the mesh has no faces to measure curvature on");
    }
}

}  // namespace
}  // namespace meshtex
