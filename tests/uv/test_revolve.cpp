// Surfaces of revolution (uv.h, uv::revolve) against the analytic sphere and
// cylinder: exact u, arc-length v, welded seam, poles, normals, creases, and
// the tolerance-driven choice of N with its measured distance.
#include <meshtex/uv.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <numbers>
#include <set>

namespace meshtex {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// M points on the unit semicircle from the -y pole to the +y pole, evenly
// spaced in angle: ring j's exact arc fraction is j / (M - 1).
std::vector<Vec2> semicircle(int points) {
    std::vector<Vec2> profile;
    for (int j = 0; j < points; ++j) {
        double phi = kPi * j / (points - 1);
        profile.push_back({std::sin(phi), -std::cos(phi)});
    }
    return profile;
}

// A closed cylinder: bottom cap, side, top cap.
const std::vector<Vec2> kCappedCylinder{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

uv::RevolveResult run(const std::vector<Vec2>& profile, const uv::RevolveOptions& options, Diagnostics& diag) {
    return uv::revolve(profile, options, "test.profile", diag);
}
uv::RevolveResult run(const std::vector<Vec2>& profile, const uv::RevolveOptions& options = {}) {
    Diagnostics diag;
    return run(profile, options, diag);
}
uv::RevolveOptions with_segments(int n) {
    uv::RevolveOptions options;
    options.segments = n;
    return options;
}

Vec2 corner_uv(const Mesh& mesh, size_t corner) {
    const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
    return {uv[0], uv[1]};
}
Vec3 corner_normal(const Mesh& mesh, size_t corner) {
    const double* n = mesh.normal.value(mesh.normal.indices[corner]);
    return {n[0], n[1], n[2]};
}
bool same_bits(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Faces per unordered edge.
std::map<std::pair<uint32_t, uint32_t>, int> edge_uses(const Mesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = 0; k < mesh.face_size(f); ++k) {
            uint32_t a = mesh.face_vertices[mesh.face_begin(f) + k];
            uint32_t b = mesh.face_vertices[mesh.face_begin(f) + (k + 1) % mesh.face_size(f)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    return uses;
}

double face_area(const Mesh& mesh, size_t f) {
    const uint32_t* v = &mesh.face_vertices[mesh.face_begin(f)];
    Vec3 sum;
    for (uint32_t k = 1; k + 1 < mesh.face_size(f); ++k)
        sum = sum + cross(mesh.positions[v[k]] - mesh.positions[v[0]], mesh.positions[v[k + 1]] - mesh.positions[v[0]]);
    return 0.5 * length(sum);
}

// Error(status) with a message containing `what`.
void expect_error(const std::vector<Vec2>& profile, const uv::RevolveOptions& options, ExitStatus status,
                  const std::string& what) {
    try {
        run(profile, options);
        ADD_FAILURE() << "no error, expected " << what;
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), status) << e.what();
        EXPECT_THAT(e.what(), HasSubstr(what));
        EXPECT_EQ(e.file(), status == ExitStatus::Usage ? "" : "test.profile");
    }
}

TEST(Revolve, SphereRingsHaveExactArcFractionAndLieOnTheSphere) {
    const int rings = 17, n = 24;
    auto result = run(semicircle(rings), with_segments(n));
    const Mesh& mesh = result.mesh;
    EXPECT_EQ(result.segments, n);
    EXPECT_EQ(result.profile_points, size_t(rings));
    EXPECT_EQ(result.poles, 2u);
    EXPECT_EQ(mesh.vertex_count(), size_t(2 + (rings - 2) * n));
    for (Vec3 p : mesh.positions) EXPECT_NEAR(length(p), 1.0, 1e-12);
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        Vec2 uv = corner_uv(mesh, c);
        Vec3 p = mesh.positions[mesh.face_vertices[c]];
        // v is the exact arc fraction: polar angle from the -y pole over pi.
        EXPECT_NEAR(uv.y, std::atan2(std::hypot(p.x, p.z), -p.y) / kPi, 1e-12);
        if (std::abs(p.y) < 1) {   // not a pole: u is exactly i / N, and p is at theta_i
            int i = int(std::lround(uv.x * n));
            EXPECT_EQ(uv.x, double(i) / n);
            double r = std::hypot(p.x, p.z), theta = 2 * kPi * i / n;
            EXPECT_NEAR(p.x, r * std::cos(theta), 1e-12);
            EXPECT_NEAR(p.z, -r * std::sin(theta), 1e-12);   // side = axis x seam = -z
        }
    }
}

TEST(Revolve, SeamColumnIsColumnZerosVerticesAndNormalsWithItsOwnUvs) {
    const int n = 8;
    auto result = run(semicircle(9), with_segments(n));
    const Mesh& mesh = result.mesh;
    std::map<double, size_t> u0_corner_by_v, u1_corner_by_v;
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        Vec2 uv = corner_uv(mesh, c);
        if (uv.x == 0) u0_corner_by_v[uv.y] = c;
        if (uv.x == 1) u1_corner_by_v[uv.y] = c;
    }
    ASSERT_EQ(u1_corner_by_v.size(), 7u);   // every ring but the poles
    for (auto [v, c1] : u1_corner_by_v) {
        ASSERT_TRUE(u0_corner_by_v.count(v));
        size_t c0 = u0_corner_by_v[v];
        EXPECT_EQ(mesh.face_vertices[c1], mesh.face_vertices[c0]) << "seam not welded at v " << v;
        EXPECT_NE(mesh.uv.indices[c1], mesh.uv.indices[c0]);
        EXPECT_TRUE(same_bits(corner_normal(mesh, c1), corner_normal(mesh, c0)));
    }
}

TEST(Revolve, PoleToPoleProfileGivesAClosedMeshWithoutZeroAreaFaces) {
    for (bool triangulate : {false, true}) {
        uv::RevolveOptions options = with_segments(12);
        options.triangulate = triangulate;
        auto result = run(semicircle(11), options);
        for (auto [edge, uses] : edge_uses(result.mesh)) EXPECT_EQ(uses, 2) << edge.first << "-" << edge.second;
        for (size_t f = 0; f < result.mesh.face_count(); ++f) EXPECT_GT(face_area(result.mesh, f), 1e-6);
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
    }
}

TEST(Revolve, PolesAreOneVertexWithFanTrianglesAtMidColumnU) {
    const int n = 6;
    auto result = run(semicircle(5), with_segments(n));
    const Mesh& mesh = result.mesh;
    std::set<uint32_t> pole_vertices;
    size_t pole_faces = 0;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t begin = mesh.face_begin(f);
        int pole_corner = -1;
        double min_u = 2;
        for (uint32_t k = 0; k < mesh.face_size(f); ++k) {
            Vec3 p = mesh.positions[mesh.face_vertices[begin + k]];
            if (p.x == 0 && p.z == 0) {
                pole_corner = int(k);
                pole_vertices.insert(mesh.face_vertices[begin + k]);
            } else {
                min_u = std::min(min_u, corner_uv(mesh, begin + k).x);
            }
        }
        if (pole_corner < 0) {
            EXPECT_EQ(mesh.face_size(f), 4u);
            continue;
        }
        ++pole_faces;
        EXPECT_EQ(mesh.face_size(f), 3u);
        int i = int(std::lround(min_u * n));
        EXPECT_EQ(corner_uv(mesh, begin + pole_corner).x, (i + 0.5) / n);
    }
    EXPECT_EQ(pole_vertices.size(), 2u);
    EXPECT_EQ(pole_faces, size_t(2 * n));
    EXPECT_EQ(mesh.face_count(), size_t(2 * n + 2 * n));
}

TEST(Revolve, CappedCylinderHasTwoSharpRingsRadialSideNormalsAndAxialPoleNormals) {
    const int n = 7;
    uv::RevolveOptions options = with_segments(n);
    options.creases = true;
    auto result = run(kCappedCylinder, options);
    const Mesh& mesh = result.mesh;
    EXPECT_EQ(result.sharp_rings, 2u);
    EXPECT_EQ(result.poles, 2u);
    EXPECT_EQ(mesh.creases.size(), size_t(2 * n));
    for (const EdgeCrease& crease : mesh.creases) {
        EXPECT_EQ(crease.sharpness, 10);
        EXPECT_EQ(mesh.positions[crease.v0].y, mesh.positions[crease.v1].y);
    }
    size_t side_corners = 0;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        bool side = mesh.face_size(f) == 4;
        bool bottom = !side && mesh.positions[mesh.face_vertices[mesh.face_begin(f)]].y == 0;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            Vec3 normal = corner_normal(mesh, c);
            if (!side) {
                EXPECT_EQ(normal, (Vec3{0, bottom ? -1.0 : 1.0, 0})) << "face " << f;
                continue;
            }
            ++side_corners;
            double theta = 2 * kPi * (std::lround(corner_uv(mesh, c).x * n) % n) / n;
            EXPECT_EQ(normal, (Vec3{std::cos(theta), 0, -std::sin(theta)})) << "corner " << c;
        }
    }
    EXPECT_EQ(side_corners, size_t(4 * n));
    // Two normal sets on each sharp ring, one per pole band: 2 * 2n + 2n values.
    EXPECT_EQ(mesh.normal.value_count(), size_t(6 * n));

    options.crease_angle_degrees = 100;
    auto smooth = run(kCappedCylinder, options);
    EXPECT_EQ(smooth.sharp_rings, 0u);
    EXPECT_TRUE(smooth.mesh.creases.empty());
}

TEST(Revolve, PoleNormalIsTheAdjacentSegmentsNormalAtTheColumnMiddle) {
    // Two cones meeting at an interior pole: (1, 0) down to the axis at
    // height 1, then out to (1, 2). Below the pole the profile runs along
    // (-1, 1)/sqrt 2, above it along (1, 1)/sqrt 2.
    const int n = 5;
    auto result = run({{1, 0}, {0, 1}, {1, 2}}, with_segments(n));
    const Mesh& mesh = result.mesh;
    EXPECT_EQ(result.poles, 1u);
    EXPECT_EQ(mesh.vertex_count(), size_t(1 + 2 * n));
    EXPECT_EQ(mesh.face_count(), size_t(2 * n));
    const double s = std::sqrt(0.5);
    size_t pole_corners = 0;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        ASSERT_EQ(mesh.face_size(f), 3u);
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            Vec3 p = mesh.positions[mesh.face_vertices[c]];
            if (p != Vec3{0, 1, 0}) continue;
            ++pole_corners;
            double theta = 2 * kPi * corner_uv(mesh, c).x;   // u = (i + 0.5) / N
            bool upper_cone = f >= size_t(n);
            Vec2 normal2 = upper_cone ? Vec2{s, -s} : Vec2{s, s};   // tangent turned clockwise
            Vec3 expected{normal2.x * std::cos(theta), normal2.y, -normal2.x * std::sin(theta)};
            Vec3 got = corner_normal(mesh, c);
            EXPECT_NEAR(got.x, expected.x, 1e-15);
            EXPECT_NEAR(got.y, expected.y, 1e-15);
            EXPECT_NEAR(got.z, expected.z, 1e-15);
        }
    }
    EXPECT_EQ(pole_corners, size_t(2 * n));
    EXPECT_EQ(result.sharp_rings, 0u);   // a pole is not a sharp ring, whatever its turn
}

TEST(Revolve, RepeatedPointsAreMergedWithAWarning) {
    auto profile = semicircle(5);
    profile.insert(profile.begin() + 3, profile[2]);
    profile.insert(profile.begin() + 4, profile[2] + Vec2{1e-14, 0});
    Diagnostics diag;
    auto result = run(profile, with_segments(8), diag);
    EXPECT_EQ(result.merged_points, 2u);
    EXPECT_EQ(result.profile_points, 5u);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_THAT(diag.warnings[0], HasSubstr("merged 2 repeated profile points"));
    EXPECT_THAT(diag.warnings[0], HasSubstr("point 4"));
    auto plain = run(semicircle(5), with_segments(8));
    EXPECT_EQ(result.mesh.positions, plain.mesh.positions);
    EXPECT_EQ(result.mesh.uv.values, plain.mesh.uv.values);
}

TEST(Revolve, RejectsBadProfiles) {
    uv::RevolveOptions options;
    expect_error({{0, 0}, {1, 0}, {1, 1}, {-0.5, 2}}, options, ExitStatus::InvalidInput, "point 4 has radius -0.5");
    expect_error({{0, 0}, {NAN, 1}}, options, ExitStatus::InvalidInput, "point 2 has a non-finite coordinate");
    expect_error({{0, 0}, {1, INFINITY}}, options, ExitStatus::InvalidInput, "non-finite");
    expect_error({{1, 1}}, options, ExitStatus::InvalidInput, "at least 2 points");
    expect_error({}, options, ExitStatus::InvalidInput, "at least 2 points");
    expect_error({{1, 1}, {1, 1}, {1, 1}}, options, ExitStatus::InvalidInput, "total length 0");
    expect_error({{0, 0}, {0, 1}}, options, ExitStatus::InvalidInput, "lies on the axis");
}

TEST(Revolve, RejectsBadOptions) {
    const auto profile = semicircle(5);
    auto expect_usage = [&](auto change, const std::string& what) {
        uv::RevolveOptions options;
        change(options);
        expect_error(profile, options, ExitStatus::Usage, what);
        try {   // the same check, before any profile is read
            uv::check_revolve_options(options);
            ADD_FAILURE() << "check_revolve_options accepts what revolve rejects: " << what;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage);
            EXPECT_THAT(e.what(), HasSubstr(what));
        }
    };
    EXPECT_NO_THROW(uv::check_revolve_options({}));
    expect_usage([](auto& o) { o.segments = 2; }, "needs 3 to");
    expect_usage([](auto& o) { o.sweep_degrees = 90, o.segments = 0; }, "needs 1 to");
    expect_usage([](auto& o) { o.sweep_degrees = 0; }, "sweep");
    expect_usage([](auto& o) { o.sweep_degrees = 360.5; }, "sweep");
    expect_usage([](auto& o) { o.sweep_degrees = NAN; }, "sweep");
    expect_usage([](auto& o) { o.tolerance = -1; }, "tolerance");
    expect_usage([](auto& o) { o.tolerance = INFINITY; }, "tolerance");
    expect_usage([](auto& o) { o.samples_per_span = 0; }, "samples per span");
    expect_usage([](auto& o) { o.axis = {0, 0, 0}; }, "axis");
    expect_usage([](auto& o) { o.crease_angle_degrees = -1; }, "crease angle");
    // Segments are ignored when the tolerance picks them.
    uv::RevolveOptions options;
    options.segments = 0;
    options.tolerance = 0.01;
    EXPECT_GE(run(profile, options).segments, 3);
}

TEST(Revolve, IndexVModeIgnoresSegmentLengths) {
    const std::vector<Vec2> profile{{1, 0}, {1, 1}, {1, 4}};
    uv::RevolveOptions options = with_segments(3);
    std::set<double> arc, index;
    for (double v : {0.0, 0.25, 1.0}) arc.insert(v);
    for (double v : {0.0, 0.5, 1.0}) index.insert(v);
    auto v_values = [](const Mesh& mesh) {
        std::set<double> vs;
        for (size_t k = 1; k < mesh.uv.values.size(); k += 2) vs.insert(mesh.uv.values[k]);
        return vs;
    };
    EXPECT_EQ(v_values(run(profile, options).mesh), arc);
    options.v_mode = uv::VMode::Index;
    EXPECT_EQ(v_values(run(profile, options).mesh), index);
}

TEST(Revolve, PartialSweepIsOpenWithItsOwnLastColumn) {
    uv::RevolveOptions options = with_segments(4);
    options.sweep_degrees = 90;
    auto result = run(kCappedCylinder, options);
    const Mesh& mesh = result.mesh;
    EXPECT_EQ(mesh.vertex_count(), size_t(2 + 2 * 5));
    size_t boundary = 0;
    for (auto [edge, uses] : edge_uses(mesh)) {
        EXPECT_LE(uses, 2);
        boundary += uses == 1;
    }
    EXPECT_EQ(boundary, 6u);   // three edges along each of the two open sides
    // The last column is at theta = 90 degrees: seam x turned to side -z.
    bool found = false;
    for (Vec3 p : mesh.positions)
        if (p.y == 0 && std::abs(p.z + 1) < 1e-15) found = std::abs(p.x) < 1e-15;
    EXPECT_TRUE(found);
}

TEST(Revolve, TriangulateSplitsQuadsAndKeepsPoleTriangles) {
    uv::RevolveOptions options = with_segments(5);
    auto quads = run(semicircle(6), options);
    options.triangulate = true;
    auto triangles = run(semicircle(6), options);
    EXPECT_EQ(quads.mesh.face_count(), size_t(5 * 5));
    EXPECT_EQ(triangles.mesh.face_count(), size_t(2 * 5 + 2 * 3 * 5));
    EXPECT_TRUE(triangles.mesh.is_triangle_mesh());
    EXPECT_EQ(triangles.mesh.positions, quads.mesh.positions);
}

// The sagitta of one step: the rotation error of N segments at radius r.
double rotation_error(double r, int n, double sweep = 2 * kPi) { return r * (1 - std::cos(sweep / n / 2)); }

TEST(Revolve, MeasuresTheSagittaOfAPolylineCylinder) {
    auto result = run({{1, 0}, {1, 1}}, with_segments(8));
    EXPECT_NEAR(result.max_distance, rotation_error(1, 8), 1e-12);
}

TEST(Revolve, ToleranceChoosesTheSmallestSegmentsThatMeetIt) {
    const std::vector<Vec2> tube{{2, 0}, {2, 1}, {1.5, 2}};
    for (double sweep : {360.0, 120.0})
        for (double tolerance : {1e-2, 1e-3, 1e-4}) {
            uv::RevolveOptions options;
            options.tolerance = tolerance;
            options.sweep_degrees = sweep;
            auto result = run(tube, options);
            double radians = sweep * kPi / 180;
            int n = result.segments;
            EXPECT_LE(result.max_distance, tolerance);
            EXPECT_LE(rotation_error(2, n, radians), tolerance * (1 + 1e-9));
            if (n > (sweep == 360 ? 3 : 1)) {
                EXPECT_GT(rotation_error(2, n - 1, radians), tolerance);
                options.tolerance = 0;
                options.segments = n - 1;
                EXPECT_GT(run(tube, options).max_distance, tolerance) << "N - 1 = " << n - 1;
            }
        }
}

TEST(Revolve, SmoothProfilesMeetTheToleranceAndUniformSamplingIsMeasured) {
    for (auto smoothing : {uv::ProfileSmoothing::CatmullRom, uv::ProfileSmoothing::BSpline}) {
        uv::RevolveOptions options;
        options.smoothing = smoothing;
        for (double tolerance : {1e-2, 1e-3, 1e-4}) {
            options.tolerance = tolerance;
            auto result = run(semicircle(9), options);
            EXPECT_LE(result.max_distance, tolerance);
            EXPECT_GT(result.max_distance, tolerance / 20) << "suspiciously far below the target";
            EXPECT_EQ(result.poles, 2u);
            EXPECT_EQ(result.mesh.positions.front(), (Vec3{0, -1, 0}));   // the curve ends at the points
            EXPECT_EQ(result.mesh.positions.back(), (Vec3{0, 1, 0}));
        }
        options.tolerance = 0;
        options.segments = 64;
        options.samples_per_span = 1;
        auto coarse = run(semicircle(9), options);
        EXPECT_EQ(coarse.profile_points, smoothing == uv::ProfileSmoothing::CatmullRom ? 9u : 7u);
        EXPECT_GT(coarse.max_distance, 1e-2);
        options.samples_per_span = 8;
        EXPECT_LT(run(semicircle(9), options).max_distance, coarse.max_distance);
    }
}

TEST(Revolve, SmoothSphereNormalsFollowTheCurve) {
    uv::RevolveOptions options = with_segments(16);
    options.smoothing = uv::ProfileSmoothing::CatmullRom;
    auto result = run(semicircle(9), options);
    EXPECT_EQ(result.sharp_rings, 0u);
    for (size_t c = 0; c < result.mesh.corner_count(); ++c) {
        Vec3 p = result.mesh.positions[result.mesh.face_vertices[c]];
        if (p.x == 0 && p.z == 0) continue;   // pole normals point at the column middle
        EXPECT_NEAR(length(corner_normal(result.mesh, c)), 1, 1e-12);
        EXPECT_GT(dot(corner_normal(result.mesh, c), p * (1 / length(p))), 0.97);
    }
}

// Centripetal Catmull-Rom by its published definition, independent of the
// library's power-basis form: Barry and Goldman's pyramid over the knots
// t_{i+1} = t_i + |P_{i+1} - P_i|^(1/2), the ends reflected (P_-1 = 2 P_0 -
// P_1), at global parameter g = span + s with t linear in s over the span.
Vec2 catmull_rom(const std::vector<Vec2>& points, double g) {
    int n = int(points.size()), span = std::min(int(g), n - 2);
    auto at = [&](int i) {
        if (i < 0) return points[0] * 2 - points[1];
        if (i >= n) return points[n - 1] * 2 - points[n - 2];
        return points[i];
    };
    Vec2 p[4] = {at(span - 1), at(span), at(span + 1), at(span + 2)};
    double t[4] = {0, 0, 0, 0};
    for (int i = 1; i < 4; ++i) t[i] = t[i - 1] + std::sqrt(std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y));
    double x = t[1] + (g - span) * (t[2] - t[1]);
    auto blend = [&](Vec2 a, Vec2 b, double ta, double tb) {
        return a * ((tb - x) / (tb - ta)) + b * ((x - ta) / (tb - ta));
    };
    Vec2 a1 = blend(p[0], p[1], t[0], t[1]), a2 = blend(p[1], p[2], t[1], t[2]), a3 = blend(p[2], p[3], t[2], t[3]);
    return blend(blend(a1, a2, t[0], t[2]), blend(a2, a3, t[1], t[3]), t[1], t[2]);
}

// Arc length of the curve over [g0, g1] from polylines of m and 2m chords,
// Richardson-extrapolated (the chords' error falls as 1/m^2).
double dense_arc_length(const std::function<Vec2(double)>& curve, double g0, double g1, int m) {
    auto polyline = [&](int chords) {
        double sum = 0;
        Vec2 a = curve(g0);
        for (int k = 1; k <= chords; ++k) {
            Vec2 b = curve(g0 + (g1 - g0) * k / chords);
            sum += std::hypot(b.x - a.x, b.y - a.y);
            a = b;
        }
        return sum;
    };
    double coarse = polyline(m), fine = polyline(2 * m);
    return fine + (fine - coarse) / 3;
}

// Per ring of a mesh revolved about y without poles, in order: its point in
// the profile plane (column 0's vertex) and its v.
std::pair<std::vector<Vec2>, std::vector<double>> ring_points_and_v(const Mesh& mesh) {
    std::vector<Vec2> points;
    for (Vec3 p : mesh.positions)
        if (p.z == 0 && p.x > 0) points.push_back({p.x, p.y});
    std::vector<double> v;
    for (size_t k = 0; k < mesh.uv.value_count(); ++k)
        if (v.empty() || mesh.uv.value(k)[1] != v.back()) v.push_back(mesh.uv.value(k)[1]);
    return {points, v};
}

TEST(Revolve, SmoothVIsTheArcLengthFractionOfTheCurve) {
    // Unevenly spaced points: the chords of the samples fall short of the
    // arc by different fractions, so a chord-length v would be off by ~1e-4.
    const std::vector<Vec2> profile{{1, 0}, {1.3, 0.2}, {1.2, 1.5}, {0.6, 1.9}, {0.8, 3}};
    const int per_span = 3, rings = 4 * per_span + 1;
    uv::RevolveOptions options = with_segments(8);
    options.smoothing = uv::ProfileSmoothing::CatmullRom;
    options.samples_per_span = per_span;
    auto [points, v] = ring_points_and_v(run(profile, options).mesh);
    ASSERT_EQ(points.size(), size_t(rings));
    ASSERT_EQ(v.size(), size_t(rings));
    auto curve = [&](double g) { return catmull_rom(profile, g); };
    std::vector<double> arc{0}, chord{0};
    for (int j = 1; j < rings; ++j) {
        arc.push_back(arc.back() + dense_arc_length(curve, double(j - 1) / per_span, double(j) / per_span, 4096));
        chord.push_back(chord.back() + std::hypot(points[j].x - points[j - 1].x, points[j].y - points[j - 1].y));
    }
    double chord_error = 0;
    for (int j = 0; j < rings; ++j) {
        Vec2 expected = curve(double(j) / per_span);
        EXPECT_NEAR(points[j].x, expected.x, 1e-12) << "ring " << j;   // the same curve
        EXPECT_NEAR(points[j].y, expected.y, 1e-12) << "ring " << j;
        EXPECT_NEAR(v[j], arc[j] / arc.back(), 1e-12) << "ring " << j;
        chord_error = std::max(chord_error, std::abs(chord[j] / chord.back() - arc[j] / arc.back()));
    }
    EXPECT_EQ(v.front(), 0);
    EXPECT_EQ(v.back(), 1);
    EXPECT_GT(chord_error, 1e-5) << "the profile does not tell arc length from chord length";
}

TEST(Revolve, BSplineOnALineHasTheHeightFractionAsV) {
    // Control points on the line r = 1 + h / 4, unevenly spaced: the curve is
    // the straight segment, traced at an uneven speed, and its arc fraction is
    // the height fraction.
    std::vector<Vec2> profile;
    for (double h : {0.0, 0.1, 0.15, 1.4, 1.5, 3.0}) profile.push_back({1 + h / 4, h});
    uv::RevolveOptions options = with_segments(4);
    options.smoothing = uv::ProfileSmoothing::BSpline;
    options.samples_per_span = 5;
    auto [points, v] = ring_points_and_v(run(profile, options).mesh);
    ASSERT_EQ(points.size(), size_t(3 * 5 + 1));
    ASSERT_EQ(v.size(), points.size());
    double uneven = 0;
    for (size_t j = 0; j < points.size(); ++j) {
        EXPECT_NEAR(points[j].x, 1 + points[j].y / 4, 1e-12);
        EXPECT_NEAR(v[j], points[j].y / 3, 1e-12) << "ring " << j;
        uneven = std::max(uneven, std::abs(points[j].y / 3 - double(j) / (points.size() - 1)));
    }
    EXPECT_GT(uneven, 0.02) << "the parameter's speed is even: the test shows nothing";
}

TEST(Revolve, ToleranceIsNoWorseThanTheCheapestUniformSampling) {
    const std::vector<Vec2> vase{{0.5, 0}, {1, 0.4}, {0.7, 1.2}, {0.45, 2}, {0.8, 3}};
    uv::RevolveOptions options;
    options.smoothing = uv::ProfileSmoothing::CatmullRom;
    for (double tolerance : {1e-2, 1e-3}) {
        options.tolerance = tolerance;
        auto chosen = run(vase, options);
        ASSERT_LE(chosen.max_distance, tolerance);
        for (int per_span : {1, 2, 4, 8, 16}) {
            uv::RevolveOptions uniform = options;
            uniform.tolerance = 0;
            uniform.samples_per_span = per_span;
            auto meets = [&](int n) {
                uniform.segments = n;
                return run(vase, uniform).max_distance <= tolerance;
            };
            int fails = 2, high = 4096;   // bisection for the smallest N that meets the tolerance
            if (!meets(high)) continue;   // this sampling alone is too coarse
            while (high - fails > 1) {
                int middle = (fails + high) / 2;
                (meets(middle) ? high : fails) = middle;
            }
            size_t uniform_faces = size_t(4 * per_span) * size_t(high);
            EXPECT_LE(chosen.mesh.face_count(), uniform_faces)
                << "tolerance " << tolerance << ": " << per_span << " samples per span and N = " << high;
        }
    }
}

TEST(Revolve, RejectsASmoothCurveThatDipsBelowTheAxis) {
    uv::RevolveOptions options;
    options.smoothing = uv::ProfileSmoothing::CatmullRom;
    expect_error({{1, 0}, {0, 1}, {1, 1.01}, {1, 3}}, options, ExitStatus::InvalidInput, "dips below the axis");
}

TEST(Revolve, IsDeterministic) {
    uv::RevolveOptions options;
    options.tolerance = 1e-3;
    options.smoothing = uv::ProfileSmoothing::CatmullRom;
    auto a = run(semicircle(7), options), b = run(semicircle(7), options);
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_EQ(a.mesh.face_vertices, b.mesh.face_vertices);
    EXPECT_EQ(a.mesh.uv.values, b.mesh.uv.values);
    EXPECT_EQ(a.mesh.normal.values, b.mesh.normal.values);
    EXPECT_EQ(a.max_distance, b.max_distance);
}

TEST(Revolve, OtherAxesUseTheirFrames) {
    uv::RevolveOptions options = with_segments(4);
    options.axis = {0, 0, 1};
    auto result = run({{1, 0}, {1, 2}}, options);
    for (Vec3 p : result.mesh.positions) {
        EXPECT_NEAR(std::hypot(p.x, p.y), 1, 1e-15);
        EXPECT_TRUE(p.z == 0 || p.z == 2);
    }
    EXPECT_EQ(result.mesh.positions[0], (Vec3{1, 0, 0}));   // z's seam is x
}

}  // namespace
}  // namespace meshtex
