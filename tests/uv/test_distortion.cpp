// measure_distortion on meshes built in code. Expected values are worked out
// by hand in the comments (Sander et al. 2001's stretch from the Jacobian
// columns Ss = dq/du, St = dq/dv) or counted by brute force over texel
// centres with coordinates that are exact in binary (multiples of 1/64 and
// power-of-two resolutions), so every cross product below is exact.
#include <meshtex/uv.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>
#include <vector>

namespace meshtex {
namespace {

using uv::DistortionMetrics;
using uv::measure_distortion;
using Triangle = std::array<Vec2, 3>;

constexpr double kExact = 1e-12;

DistortionMetrics measure(const Mesh& mesh, int resolution = 1024) {
    uv::DistortionOptions options;
    options.overlap_resolution = resolution;
    return measure_distortion(mesh, options);
}

// Appends a face with its own positions and UV values (so it shares no edge
// and is a chart of its own); positions default to the UVs at z = 0.
void add_separate_face(Mesh& mesh, const std::vector<Vec2>& uvs, std::vector<Vec3> positions = {}) {
    if (positions.empty())
        for (Vec2 p : uvs) positions.push_back({p.x, p.y, 0});
    uint32_t first = uint32_t(mesh.positions.size()), first_uv = uint32_t(mesh.uv.value_count());
    for (size_t k = 0; k < uvs.size(); ++k) {
        mesh.positions.push_back(positions[k]);
        mesh.uv.values.insert(mesh.uv.values.end(), {uvs[k].x, uvs[k].y});
        mesh.face_vertices.push_back(first + uint32_t(k));
        mesh.uv.indices.push_back(first_uv + uint32_t(k));
    }
    mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
}

Mesh separate_triangles(const std::vector<Triangle>& triangles) {
    Mesh mesh;
    for (const Triangle& t : triangles) add_separate_face(mesh, {t[0], t[1], t[2]});
    return mesh;
}

// A square [x0, x1] x [y0, y1] as two triangles split along the diagonal from
// (x0, y0) to (x1, y1).
std::vector<Triangle> square(double x0, double y0, double x1, double y1) {
    return {Triangle{Vec2{x0, y0}, {x1, y0}, {x1, y1}}, Triangle{Vec2{x0, y0}, {x1, y1}, {x0, y1}}};
}

std::vector<Triangle> joined(std::vector<Triangle> a, const std::vector<Triangle>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

bool strictly_inside(const Triangle& t, Vec2 p) {
    double d0 = cross2(t[1] - t[0], p - t[0]), d1 = cross2(t[2] - t[1], p - t[1]), d2 = cross2(t[0] - t[2], p - t[2]);
    return (d0 > 0 && d1 > 0 && d2 > 0) || (d0 < 0 && d1 < 0 && d2 < 0);
}

struct Coverage {
    size_t covered = 0, overlapped = 0;
};

// The slow, obvious count: every texel centre of the tile and its copies
// shifted by up to `tiles` whole tiles in u and v, against every triangle.
Coverage brute_force(const std::vector<Triangle>& triangles, int resolution, int tiles) {
    Coverage c;
    for (int j = 0; j < resolution; ++j)
        for (int i = 0; i < resolution; ++i) {
            int count = 0;
            for (int sy = -tiles; sy <= tiles; ++sy)
                for (int sx = -tiles; sx <= tiles; ++sx) {
                    Vec2 centre{(i + 0.5) / resolution + sx, (j + 0.5) / resolution + sy};
                    for (const Triangle& t : triangles) count += strictly_inside(t, centre);
                }
            c.covered += count >= 1;
            c.overlapped += count >= 2;
        }
    return c;
}

void expect_overlap_as_brute_force(const std::vector<Triangle>& triangles, int resolution, int tiles) {
    Coverage expected = brute_force(triangles, resolution, tiles);
    DistortionMetrics m = measure(separate_triangles(triangles), resolution);
    EXPECT_EQ(m.overlap_texels, expected.overlapped) << "resolution " << resolution;
    EXPECT_DOUBLE_EQ(m.overlap_fraction,
                     expected.covered ? double(expected.overlapped) / double(expected.covered) : 0.0);
}

// ---------------------------------------------------------------------------
// Stretch

TEST(DistortionStretch, IsometricGridUpToScaleIsOne) {
    // A plane through (1, 2, 3) spanned by orthonormal e1, e2, with UV =
    // position / (n h): Ss = n h e1, St = n h e2, so Gamma = gamma = n h.
    const int n = 8;
    const double h = 0.3;
    const Vec3 origin{1, 2, 3}, e1{0.6, 0.8, 0}, e2{0, 0, 1};
    Mesh mesh = testing::uv_grid(n, [&](int i, int j) { return origin + e1 * (i * h) + e2 * (j * h); });
    DistortionMetrics m = measure(mesh);
    EXPECT_EQ(m.triangles, size_t(2 * n * n));
    EXPECT_EQ(m.degenerate_uv, 0u);
    EXPECT_EQ(m.degenerate_3d, 0u);
    EXPECT_NEAR(m.l2_stretch, 1, kExact);
    EXPECT_NEAR(m.linf_stretch, 1, kExact);
    EXPECT_NEAR(m.angle_distortion, 1, kExact);
    EXPECT_NEAR(m.area_distortion, 1, kExact);
    EXPECT_NEAR(m.density_min, 1 / (n * h), kExact);
    EXPECT_NEAR(m.density_max, 1 / (n * h), kExact);
    EXPECT_NEAR(m.density_spread, 1, kExact);
    EXPECT_EQ(m.charts, 1u);
    EXPECT_EQ(m.flipped, 0u);
    EXPECT_EQ(m.spanning, 0u);
    EXPECT_EQ(m.overlap_texels, 0u);
    EXPECT_EQ(m.overlap_fraction, 0);
    EXPECT_EQ(m.overlap_resolution, 1024);
}

TEST(DistortionStretch, AnisotropicScaleMatchesClosedForm) {
    // u = 2x, v = y: Ss = dq/du = (1/2, 0, 0), St = (0, 1, 0), so Gamma = 1,
    // gamma = 1/2. Per triangle (Gamma^2 + gamma^2)/2 = 5/8, and
    // sum Auv / sum A3d = 2, so L2 = sqrt(5/8) * sqrt(2) = sqrt(5)/2,
    // Linf = 1 * sqrt(2), angle Gamma/gamma = 2; the area ratio is the same
    // everywhere, so area distortion 1; density sqrt(Auv/A3d) = sqrt(2).
    const int n = 6;
    Mesh mesh = testing::uv_grid(n, [&](int i, int j) { return Vec3{i / (2.0 * n), double(j) / n, 0}; });
    DistortionMetrics m = measure(mesh);
    EXPECT_NEAR(m.l2_stretch, std::sqrt(5.0) / 2, kExact);
    EXPECT_NEAR(m.linf_stretch, std::sqrt(2.0), kExact);
    EXPECT_NEAR(m.angle_distortion, 2, kExact);
    EXPECT_NEAR(m.area_distortion, 1, kExact);
    EXPECT_NEAR(m.density_min, std::sqrt(2.0), kExact);
    EXPECT_NEAR(m.density_max, std::sqrt(2.0), kExact);
}

// The side of a cylinder of radius r and height H as N x rows quads, u =
// theta / 2pi, v = height / H; the seam column has its own UVs (u = 1).
Mesh cylinder_side(int segments, int rows, double radius, double height) {
    Mesh mesh;
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i < segments; ++i) {
            double theta = 2 * std::numbers::pi * i / segments;
            mesh.positions.push_back({radius * std::cos(theta), height * j / rows, radius * std::sin(theta)});
        }
        for (int i = 0; i <= segments; ++i)
            mesh.uv.values.insert(mesh.uv.values.end(), {double(i) / segments, double(j) / rows});
    }
    auto position = [&](int i, int j) { return uint32_t(j * segments + i % segments); };
    auto uv = [&](int i, int j) { return uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < segments; ++i) {
            mesh.add_face({position(i, j), position(i + 1, j), position(i + 1, j + 1), position(i, j + 1)});
            mesh.uv.indices.insert(mesh.uv.indices.end(), {uv(i, j), uv(i + 1, j), uv(i + 1, j + 1), uv(i, j + 1)});
        }
    return mesh;
}

TEST(DistortionStretch, CylinderSideIsIsometricUpToTheChordError) {
    // Each side quad is a chord c = 2r sin(pi/N) wide and H/rows tall, its UV
    // 1/N by 1/rows: Ss = c N (along the chord), St = H (along the axis), at
    // right angles. With x = c N / H, L2 = sqrt((c^2N^2 + H^2)/2 / (N c H))
    // = sqrt((x + 1/x)/2), Linf = sqrt(H / (N c)) = 1/sqrt(x), angle 1/x.
    // H = 2 pi r matches the aspect: x = N sin(pi/N) / pi -> 1.
    const double radius = 0.7, height = 2 * std::numbers::pi * radius;
    for (int segments : {16, 64, 256}) {
        SCOPED_TRACE(segments);
        DistortionMetrics m = measure(cylinder_side(segments, 5, radius, height));
        const double x = segments * std::sin(std::numbers::pi / segments) / std::numbers::pi;
        EXPECT_NEAR(m.l2_stretch, std::sqrt((x + 1 / x) / 2), kExact);
        EXPECT_NEAR(m.linf_stretch, 1 / std::sqrt(x), kExact);
        EXPECT_NEAR(m.angle_distortion, 1 / x, kExact);
        EXPECT_NEAR(m.area_distortion, 1, kExact);
        // sin t >= t - t^3/6 gives 1 - x <= d = pi^2 / (6 N^2), and
        // sqrt(1 + (1-x)^2/(2x)) - 1 <= (1-x)^2 / (4x).
        const double d = std::numbers::pi * std::numbers::pi / (6.0 * segments * segments);
        EXPECT_GE(m.l2_stretch, 1 - kExact);
        EXPECT_LE(m.l2_stretch - 1, d * d / (4 * (1 - d)) + kExact);
        EXPECT_EQ(m.charts, 1u);
        EXPECT_EQ(m.flipped, 0u);
        EXPECT_EQ(m.spanning, 0u);
        EXPECT_EQ(m.overlap_texels, 0u);
    }
}

TEST(DistortionStretch, TwoChartsAtDifferentScales) {
    // Two unit squares in 3D, one mapped at scale 1/2 (density 0.5, Gamma 2)
    // and one at 1/4 (density 0.25, Gamma 4), equal surface areas.
    // sum (Gamma^2+gamma^2)/2 A3d / sum A3d = (4 + 16)/2 = 10;
    // sum Auv / sum A3d = (1/4 + 1/16) / 2 = 0.15625: L2 = sqrt(1.5625) = 1.25,
    // Linf = 4 sqrt(0.15625) = sqrt(2.5). Normalised area ratios 0.25/0.15625
    // = 1.6 and 0.0625/0.15625 = 0.4, so area distortion (1.6 + 2.5)/2 = 2.05.
    // Density percentiles (equal weights): p5 = 0.25, p95 = 0.5, spread 2.
    Mesh mesh;
    const std::vector<Vec3> unit{{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
    add_separate_face(mesh, {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}}, unit);
    add_separate_face(mesh, {{0.5, 0.5}, {0.75, 0.5}, {0.75, 0.75}, {0.5, 0.75}}, unit);
    DistortionMetrics m = measure(mesh);
    EXPECT_EQ(m.triangles, 4u);
    EXPECT_EQ(m.charts, 2u);
    EXPECT_NEAR(m.l2_stretch, 1.25, kExact);
    EXPECT_NEAR(m.linf_stretch, std::sqrt(2.5), kExact);
    EXPECT_NEAR(m.angle_distortion, 1, kExact);
    EXPECT_NEAR(m.area_distortion, 2.05, kExact);
    EXPECT_NEAR(m.density_min, 0.25, kExact);
    EXPECT_NEAR(m.density_max, 0.5, kExact);
    EXPECT_NEAR(m.density_spread, 2, kExact);
    EXPECT_EQ(m.overlap_texels, 0u);
}

TEST(DistortionDensity, SpreadIsWeightedBySurfaceArea) {
    // Densities 0.25 and 0.5 on unit squares, and 2 on a square of area a:
    // min 0.25, max 2. Cumulative weights in ascending density are 1, 2,
    // 2 + a; p95 is the first to reach 0.95 (2 + a): 0.5 while a < 2/19
    // (spread 2), else 2 (spread 8). p5 stays 0.25.
    for (auto [side, spread] : {std::pair{0.2, 2.0}, std::pair{0.4, 8.0}}) {
        Mesh mesh;
        const std::vector<Vec3> unit{{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
        const std::vector<Vec3> small{{0, 0, 0}, {side, 0, 0}, {side, side, 0}, {0, side, 0}};
        const double s = 2 * side;
        add_separate_face(mesh, {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}}, unit);
        add_separate_face(mesh, {{0.5, 0.5}, {0.75, 0.5}, {0.75, 0.75}, {0.5, 0.75}}, unit);
        add_separate_face(mesh, {{0, 0.5}, {s, 0.5}, {s, 0.5 + s}, {0, 0.5 + s}}, small);
        DistortionMetrics m = measure(mesh);
        EXPECT_NEAR(m.density_min, 0.25, kExact);
        EXPECT_NEAR(m.density_max, 2, kExact);
        EXPECT_NEAR(m.density_spread, spread, kExact) << side;
    }
}

TEST(DistortionStretch, DegenerateTrianglesAreCountedAndLeftOut) {
    // An isometric grid (every figure 1) plus faces of their own: collinear
    // UVs, one repeated UV point, collinear positions, and both at once.
    const int n = 4;
    Mesh mesh = testing::uv_grid(n, [&](int i, int j) { return Vec3{double(i) / n, double(j) / n, 0}; });
    const std::vector<Vec3> fine{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, collinear{{0, 0, 1}, {1, 0, 1}, {3, 0, 1}};
    add_separate_face(mesh, {{0.1, 0.1}, {0.2, 0.2}, {0.4, 0.4}}, fine);
    add_separate_face(mesh, {{0.3, 0.7}, {0.3, 0.7}, {0.3, 0.7}}, fine);
    add_separate_face(mesh, {{0, 0}, {0.9, 0}, {0, 0.9}}, collinear);
    add_separate_face(mesh, {{0, 0}, {0, 0}, {0, 0.9}}, collinear);
    DistortionMetrics m = measure(mesh);
    EXPECT_EQ(m.triangles, size_t(2 * n * n + 4));
    EXPECT_EQ(m.degenerate_uv, 3u);
    EXPECT_EQ(m.degenerate_3d, 2u);
    EXPECT_NEAR(m.l2_stretch, 1, kExact);
    EXPECT_NEAR(m.linf_stretch, 1, kExact);
    EXPECT_NEAR(m.angle_distortion, 1, kExact);
    EXPECT_NEAR(m.area_distortion, 1, kExact);
    EXPECT_NEAR(m.density_min, 1, kExact);
    EXPECT_NEAR(m.density_max, 1, kExact);
    EXPECT_EQ(m.flipped, 0u);
}

TEST(DistortionStretch, AllDegenerateGivesZeroFigures) {
    // seamed_quad_cube's 13 UVs lie on one line (u = k/16, v = 1 - k/32).
    DistortionMetrics m = measure(testing::seamed_quad_cube());
    EXPECT_EQ(m.triangles, 12u);
    EXPECT_EQ(m.degenerate_uv, 12u);
    EXPECT_EQ(m.degenerate_3d, 0u);
    EXPECT_EQ(m.l2_stretch, 0);
    EXPECT_EQ(m.linf_stretch, 0);
    EXPECT_EQ(m.density_max, 0);
    EXPECT_EQ(m.flipped, 0u);
    EXPECT_EQ(m.overlap_texels, 0u);
}

// ---------------------------------------------------------------------------
// Charts, flips, spanning faces

TEST(DistortionCharts, SeamedCubes) {
    // Quad cube: the bottom face (0 3 2 1) gives every corner a UV index no
    // other face uses at that vertex; the other five join along the edges of
    // the top face and the side edges 1-5 and 2-6: 2 charts.
    EXPECT_EQ(measure(testing::seamed_quad_cube()).charts, 2u);
    // Triangle cube: a cross; the side strip, top and bottom all join (the
    // strip's closing edge is the only side seam): 1 chart.
    DistortionMetrics m = measure(testing::seamed_triangle_cube());
    EXPECT_EQ(m.charts, 1u);
    EXPECT_EQ(m.flipped, 0u);
    EXPECT_EQ(m.degenerate_uv, 0u);
    EXPECT_EQ(m.spanning, 0u);
    EXPECT_EQ(m.overlap_texels, 0u);
}

TEST(DistortionCharts, SeparateUvIndicesSplitCharts) {
    // The same grid with every face given its own UV values: one chart per face.
    Mesh mesh = testing::uv_grid(3, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    Mesh split = mesh;
    split.uv.values.clear();
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        split.uv.values.insert(split.uv.values.end(), mesh.uv.value(mesh.uv.indices[c]),
                               mesh.uv.value(mesh.uv.indices[c]) + 2);
        split.uv.indices[c] = uint32_t(c);
    }
    EXPECT_EQ(measure(mesh).charts, 1u);
    EXPECT_EQ(measure(split).charts, 18u);
}

TEST(DistortionFlips, MirroredChartIsNotFlipped) {
    Mesh mesh = testing::uv_grid(4, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    for (size_t k = 0; k < mesh.uv.values.size(); k += 2) mesh.uv.values[k] = 1 - mesh.uv.values[k];
    DistortionMetrics m = measure(mesh);
    EXPECT_EQ(m.charts, 1u);
    EXPECT_EQ(m.flipped, 0u);
    EXPECT_NEAR(m.l2_stretch, 1, kExact);
}

// Two triangles a b c and c b d sharing the edge b-c (and its UV indices),
// with d's UV on a's side of the edge: the second is folded over the first.
Mesh folded_pair(bool mirrored) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<Vec2> uvs = {{0, 0}, {0.5, 0}, {0, 0.5}, {0.125, 0.125}};
    for (Vec2 p : uvs) mesh.uv.values.insert(mesh.uv.values.end(), {mirrored ? 1 - p.x : p.x, p.y});
    mesh.add_face({0, 1, 2});
    mesh.add_face({2, 1, 3});
    mesh.uv.indices = mesh.face_vertices;
    return mesh;
}

TEST(DistortionFlips, FaceAgainstItsChartIsFlipped) {
    // UV signed areas: a b c = +1/8, c b d = cross((0.5, -0.5), (0.125, -0.375))
    // / 2 = -1/16; the chart is counter-clockwise on balance, so c b d is the
    // one flipped. Mirrored, both signs change and it is still c b d.
    for (bool mirrored : {false, true}) {
        DistortionMetrics m = measure(folded_pair(mirrored));
        EXPECT_EQ(m.charts, 1u);
        EXPECT_EQ(m.flipped, 1u) << mirrored;
    }
}

TEST(DistortionFlips, OneMirroredChartBesideAnother) {
    Mesh mesh = separate_triangles({Triangle{Vec2{0, 0}, {0.25, 0}, {0, 0.25}}});
    add_separate_face(mesh, {{0.5, 0.5}, {0.5, 0.75}, {0.75, 0.5}});   // clockwise
    DistortionMetrics m = measure(mesh);
    EXPECT_EQ(m.charts, 2u);
    EXPECT_EQ(m.flipped, 0u);
}

TEST(DistortionSpanning, FacesWiderThanHalfTheTexture) {
    Mesh mesh;
    add_separate_face(mesh, {{0, 0}, {0.625, 0}, {0, 0.25}});               // u extent 0.625
    add_separate_face(mesh, {{0.1, 0}, {0.2, 0}, {0.1, 0.75}});             // v extent 0.75
    add_separate_face(mesh, {{0, 0}, {0.5, 0}, {0.5, 0.5}});                // exactly 0.5: not
    add_separate_face(mesh, {{0, 0}, {0.25, 0}, {0.5625, 0.25}, {0, 0.25}});   // quad, u extent 0.5625
    add_separate_face(mesh, {{0.9, 0.9}, {1.1, 0.9}, {1.0, 1.1}});          // across the seam, narrow
    EXPECT_EQ(measure(mesh).spanning, 3u);
}

// ---------------------------------------------------------------------------
// Overlap

TEST(DistortionOverlap, IdenticalChartsOverlapEverywhereTheyCover) {
    // [1/4, 3/4]^2 at 16 texels: centres (i + 0.5)/16 inside for i = 4..11,
    // 8 x 8 = 64, less the 8 on the shared diagonal (inside neither
    // triangle): 56, all covered twice.
    std::vector<Triangle> two = joined(square(0.25, 0.25, 0.75, 0.75), square(0.25, 0.25, 0.75, 0.75));
    DistortionMetrics m = measure(separate_triangles(two), 16);
    EXPECT_EQ(m.overlap_texels, 56u);
    EXPECT_EQ(m.overlap_fraction, 1);
    EXPECT_EQ(brute_force(two, 16, 0).overlapped, 56u);
}

TEST(DistortionOverlap, ShiftedChartsMatchBruteForce) {
    std::vector<Triangle> two = joined(square(0.25, 0.25, 0.75, 0.75), square(0.375, 0.3125, 0.875, 0.8125));
    for (int resolution : {8, 16, 32, 64}) expect_overlap_as_brute_force(two, resolution, 0);
    EXPECT_GT(brute_force(two, 64, 0).overlapped, 0u);
}

TEST(DistortionOverlap, SharedEdgeThroughTexelCentresNeverOverlaps) {
    // The whole tile split along its diagonal, which passes through the
    // centres (i + 0.5)/R for every R; and a fan of four triangles about the
    // tile centre, another such diagonal pair; and a skewed split.
    std::vector<std::vector<Triangle>> layouts = {
        square(0, 0, 1, 1),
        {Triangle{Vec2{0.5, 0.5}, {0, 0}, {1, 0}}, Triangle{Vec2{0.5, 0.5}, {1, 0}, {1, 1}},
         Triangle{Vec2{0.5, 0.5}, {1, 1}, {0, 1}}, Triangle{Vec2{0.5, 0.5}, {0, 1}, {0, 0}}},
        {Triangle{Vec2{0, 0}, {1, 0}, {0.25, 1}}, Triangle{Vec2{1, 0}, {1, 1}, {0.25, 1}}}};
    for (const auto& layout : layouts) {
        Mesh mesh = separate_triangles(layout);
        for (int resolution : {1, 2, 3, 5, 8, 16, 64, 100, 1000, 1024}) {
            DistortionMetrics m = measure(mesh, resolution);
            EXPECT_EQ(m.overlap_texels, 0u) << "resolution " << resolution;
            EXPECT_EQ(m.overlap_fraction, 0);
        }
    }
}

TEST(DistortionOverlap, SharedEdgeWithInexactCoordinatesNeverOverlaps) {
    // Edges through texel centres at resolutions that are not powers of two,
    // so the coordinates round and only evaluating the edge the same way on
    // both sides keeps a centre on it out of one of the two triangles.
    for (int resolution : {100, 300, 1000, 3000}) {
        for (int step = 1; step <= 7; ++step) {
            // The shared edge a-b runs along (11, 7) texels through the centre
            // of texel (3, 5) and its multiples, its ends off the centres.
            auto at = [&](double i, double j) { return Vec2{(i + 0.5) / resolution, (j + 0.5) / resolution}; };
            Vec2 a = at(3 - 11 * 0.37, 5 - 7 * 0.37), b = at(3 + 11 * (step + 0.61), 5 + 7 * (step + 0.61));
            Vec2 c = at(-4, 5 + 9 * step), d = at(6 + 11 * step, -2);
            Mesh mesh;
            mesh.positions = {{a.x, a.y, 0}, {b.x, b.y, 0}, {c.x, c.y, 0}, {d.x, d.y, 0}};
            for (Vec2 p : {a, b, c, d}) mesh.uv.values.insert(mesh.uv.values.end(), {p.x, p.y});
            mesh.add_face({0, 1, 2});
            mesh.add_face({1, 0, 3});
            mesh.uv.indices = mesh.face_vertices;
            EXPECT_EQ(measure(mesh, resolution).overlap_texels, 0u) << resolution << " " << step;
        }
    }
}

TEST(DistortionOverlap, CoverageOfASplitTileMatchesBruteForce) {
    // The split tile (diagonal centres uncovered) under a triangle larger
    // than a tile, whose repeated copies cover u + v < 1 three times.
    std::vector<Triangle> layout = joined(square(0, 0, 1, 1), {Triangle{Vec2{0, 0}, {2, 0}, {0, 2}}});
    for (int resolution : {4, 8, 16, 32}) expect_overlap_as_brute_force(layout, resolution, 2);
}

TEST(DistortionOverlap, FaceAcrossTheSeamCountsOnBothEdges) {
    // A triangle over u in [0.875, 1.125] wraps onto both edges of the tile:
    // it overlaps a square at the left edge and one at the right edge.
    const Triangle across{Vec2{0.875, 0.25}, {1.125, 0.25}, {1.0, 0.5}};
    for (const auto& edge : {square(0, 0.25, 0.25, 0.5), square(0.75, 0.25, 1, 0.5)}) {
        std::vector<Triangle> layout = joined({across}, edge);
        EXPECT_GT(brute_force(layout, 32, 1).overlapped, 0u);
        for (int resolution : {16, 32, 64}) expect_overlap_as_brute_force(layout, resolution, 1);
    }
}

TEST(DistortionOverlap, TriangleLargerThanATile) {
    // [0, 2] x [0, 1] split along (0,0)-(2,1): every centre off the split line
    // is covered by two copies of the triangles.
    std::vector<Triangle> layout = square(0, 0, 2, 1);
    for (int resolution : {4, 8, 16}) expect_overlap_as_brute_force(layout, resolution, 2);
    DistortionMetrics m = measure(separate_triangles(layout), 16);
    EXPECT_GT(m.overlap_texels, 200u);
}

TEST(DistortionOverlap, ResolutionZeroSkipsTheTest) {
    DistortionMetrics m = measure(separate_triangles(joined(square(0, 0, 1, 1), square(0, 0, 1, 1))), 0);
    EXPECT_EQ(m.overlap_resolution, 0);
    EXPECT_EQ(m.overlap_texels, 0u);
    EXPECT_EQ(m.overlap_fraction, 0);
}

TEST(DistortionOverlap, HugeTriangleSaturatesTheGrid) {
    DistortionMetrics m = measure(separate_triangles({Triangle{Vec2{0, 0}, {1e6, 0}, {0, 1e6}}}), 8);
    EXPECT_EQ(m.overlap_texels, 64u);
    EXPECT_EQ(m.overlap_fraction, 1);
}

// ---------------------------------------------------------------------------
// Determinism and errors

auto fields(const DistortionMetrics& m) {
    return std::tuple(m.triangles, m.degenerate_uv, m.degenerate_3d, m.l2_stretch, m.linf_stretch,
                      m.angle_distortion, m.area_distortion, m.charts, m.flipped, m.spanning, m.overlap_texels,
                      m.overlap_fraction, m.overlap_resolution, m.density_min, m.density_max, m.density_spread);
}

TEST(DistortionDeterminism, SameForAnyThreadCount) {
    // A jittered grid of 51,200 triangles (many parallel chunks) with flips,
    // overlaps and stretch everywhere.
    const int n = 160;
    Mesh mesh = testing::uv_grid(n, [](int i, int j) { return Vec3{double(i), double(j), 0.1 * ((i * j) % 7)}; });
    uint32_t state = 12345;
    for (double& v : mesh.uv.values) {
        state = state * 1664525u + 1013904223u;
        v += (double(state >> 8) / double(1 << 24) - 0.5) * 1.5 / n;
    }
    set_thread_count(1);
    DistortionMetrics one = measure(mesh);
    set_thread_count(3);
    DistortionMetrics three = measure(mesh);
    set_thread_count(0);
    EXPECT_GT(one.flipped, 0u);
    EXPECT_GT(one.overlap_texels, 0u);
    EXPECT_EQ(fields(one), fields(three));
}

TEST(DistortionErrors, NoUvsOrBadResolutionIsAUsageError) {
    Mesh mesh = testing::uv_grid(2, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    uv::DistortionOptions bad;
    bad.overlap_resolution = -1;
    try {
        measure_distortion(mesh, bad);
        ADD_FAILURE() << "no error for resolution -1";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
    }
    mesh.uv = Channel{2, {}, {}};
    try {
        measure_distortion(mesh);
        ADD_FAILURE() << "no error without UVs";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
    }
}

}  // namespace
}  // namespace meshtex
