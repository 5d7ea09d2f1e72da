// compute_statistics on fixtures built in code; expected values are worked
// out by hand or by an independent (slow, obvious) calculation in the test.
#include <meshtex/core.h>
#include <meshtex/statistics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace meshtex {
namespace {

Mesh make_mesh(std::vector<Vec3> positions, const std::vector<std::vector<uint32_t>>& faces) {
    Mesh mesh;
    mesh.positions = std::move(positions);
    for (const auto& face : faces) {
        mesh.face_vertices.insert(mesh.face_vertices.end(), face.begin(), face.end());
        mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
    }
    return mesh;
}

// Unit cube, vertex index x + 2y + 4z, quads counter-clockwise seen from outside.
Mesh make_cube(bool with_top = true) {
    std::vector<Vec3> positions;
    for (int v = 0; v < 8; ++v) positions.push_back({double(v & 1), double((v >> 1) & 1), double((v >> 2) & 1)});
    std::vector<std::vector<uint32_t>> faces = {
        {0, 2, 3, 1}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    if (with_top) faces.push_back({4, 5, 7, 6});
    return make_mesh(std::move(positions), faces);
}

// A torus of n x m quads; vertex (i, j) is i * m + j.
Mesh make_torus(uint32_t n, uint32_t m) {
    std::vector<Vec3> positions;
    for (uint32_t i = 0; i < n; ++i) {
        double theta = 2 * std::numbers::pi * i / n;
        for (uint32_t j = 0; j < m; ++j) {
            double phi = 2 * std::numbers::pi * j / m, radius = 2 + std::cos(phi);
            positions.push_back({radius * std::cos(theta), radius * std::sin(theta), std::sin(phi)});
        }
    }
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j) {
            uint32_t i1 = (i + 1) % n, j1 = (j + 1) % m;
            faces.push_back({i * m + j, i1 * m + j, i1 * m + j1, i * m + j1});
        }
    return make_mesh(std::move(positions), faces);
}

double triangle_area(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * length(cross(b - a, c - a)); }

// Gives every corner its own UV value.
void set_corner_uvs(Mesh& mesh, const std::vector<Vec2>& uvs) {
    ASSERT_EQ(uvs.size(), mesh.corner_count());
    mesh.uv.values.clear();
    mesh.uv.indices.clear();
    for (size_t c = 0; c < uvs.size(); ++c) {
        mesh.uv.values.insert(mesh.uv.values.end(), {uvs[c].x, uvs[c].y});
        mesh.uv.indices.push_back(uint32_t(c));
    }
}

TEST(Statistics, CubeIsAClosedGenusZeroSurface) {
    MeshStatistics s = compute_statistics(make_cube());
    EXPECT_EQ(s.vertices, 8u);
    EXPECT_EQ(s.faces, 6u);
    EXPECT_EQ(s.corners, 24u);
    EXPECT_EQ(s.edges, 12u);
    EXPECT_EQ(s.quads, 6u);
    EXPECT_EQ(s.triangles, 0u);
    EXPECT_EQ(s.euler_characteristic, 8 - 12 + 6);
    EXPECT_EQ(s.genus, 0.0);
    EXPECT_TRUE(s.manifold);
    EXPECT_EQ(s.components, 1u);
    EXPECT_EQ(s.boundary_edges, 0u);
    EXPECT_EQ(s.boundary_loops, 0u);
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_EQ(s.non_manifold_vertices, 0u);
    EXPECT_EQ(s.isolated_vertices, 0u);
    EXPECT_EQ(s.degenerate_faces, 0u);
    EXPECT_EQ(s.surface_area, 6.0);
    EXPECT_EQ(s.bounds.min, (Vec3{0, 0, 0}));
    EXPECT_EQ(s.bounds.max, (Vec3{1, 1, 1}));
}

TEST(Statistics, OpenBoxHasOneBoundaryLoopOfFourEdges) {
    MeshStatistics s = compute_statistics(make_cube(false));
    EXPECT_EQ(s.faces, 5u);
    EXPECT_EQ(s.edges, 12u);
    EXPECT_EQ(s.boundary_edges, 4u);
    EXPECT_EQ(s.boundary_loops, 1u);
    EXPECT_EQ(s.euler_characteristic, 8 - 12 + 5);
    EXPECT_EQ(s.genus, 0.0);   // 1 = 2 * 1 - 2g - 1
    EXPECT_TRUE(s.manifold);
    EXPECT_EQ(s.surface_area, 5.0);
}

TEST(Statistics, TorusHasGenusOne) {
    for (auto [n, m] : {std::pair{3u, 3u}, {4u, 7u}, {12u, 5u}}) {
        SCOPED_TRACE(testing::Message() << n << " x " << m);
        Mesh torus = make_torus(n, m);
        MeshStatistics s = compute_statistics(torus);
        EXPECT_EQ(s.vertices, n * m);
        EXPECT_EQ(s.edges, 2 * n * m);
        EXPECT_EQ(s.euler_characteristic, 0);
        EXPECT_EQ(s.genus, 1.0);
        EXPECT_TRUE(s.manifold);
        EXPECT_EQ(s.boundary_loops, 0u);
        EXPECT_EQ(s.components, 1u);
        // The quads are isosceles trapezoids, hence planar: two triangles each.
        double area = 0;
        for (size_t f = 0; f < torus.face_count(); ++f) {
            const uint32_t* q = &torus.face_vertices[torus.face_begin(f)];
            const auto& p = torus.positions;
            area += triangle_area(p[q[0]], p[q[1]], p[q[2]]) + triangle_area(p[q[0]], p[q[2]], p[q[3]]);
        }
        EXPECT_NEAR(s.surface_area, area, 1e-12 * area);
    }
}

TEST(Statistics, MoebiusStripIsManifoldWithOneBoundaryLoop) {
    // Quads (t_i, b_i, b_i+1, t_i+1), the last one joined with a half twist,
    // so it disagrees in orientation with the first.
    const uint32_t n = 8;
    std::vector<Vec3> positions;
    for (uint32_t i = 0; i < n; ++i) {
        double theta = std::numbers::pi * i / n, twist = theta / 2;
        Vec3 centre{2 * std::cos(2 * theta), 2 * std::sin(2 * theta), 0};
        Vec3 offset{std::cos(twist) * std::cos(2 * theta), std::cos(twist) * std::sin(2 * theta), std::sin(twist)};
        positions.push_back(centre + offset * 0.5);   // t_i = 2i
        positions.push_back(centre - offset * 0.5);   // b_i = 2i + 1
    }
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t i = 0; i + 1 < n; ++i) faces.push_back({2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2});
    faces.push_back({2 * n - 2, 2 * n - 1, 0, 1});
    MeshStatistics s = compute_statistics(make_mesh(positions, faces));
    EXPECT_EQ(s.edges, 3 * n);
    EXPECT_EQ(s.boundary_edges, 2 * n);
    EXPECT_EQ(s.boundary_loops, 1u);
    EXPECT_EQ(s.euler_characteristic, 0);
    EXPECT_TRUE(s.manifold);
    EXPECT_EQ(s.genus, 0.5);   // non-orientable: 0 = 2 - 2g - 1
}

TEST(Statistics, TwoSeparateTrianglesAreTwoComponents) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}}, {{0, 1, 2}, {3, 4, 5}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.components, 2u);
    EXPECT_EQ(s.boundary_edges, 6u);
    EXPECT_EQ(s.boundary_loops, 2u);
    EXPECT_EQ(s.euler_characteristic, 6 - 6 + 2);
    EXPECT_EQ(s.genus, 0.0);   // 2 = 2 * 2 - 2g - 2
    EXPECT_EQ(s.surface_area, 1.0);
}

TEST(Statistics, IsolatedVertexIsCountedButNotInEulerOrComponents) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {9, 9, 9}}, {{0, 1, 2}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.vertices, 4u);
    EXPECT_EQ(s.isolated_vertices, 1u);
    EXPECT_EQ(s.components, 1u);
    EXPECT_EQ(s.euler_characteristic, 3 - 3 + 1);
    EXPECT_EQ(s.genus, 0.0);
    EXPECT_EQ(s.bounds.max, (Vec3{9, 9, 9}));   // bounds cover every position
}

TEST(Statistics, OpenFanIsManifoldDisk) {
    std::vector<Vec3> positions{{0, 0, 0}};
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t k = 0; k < 6; ++k) {
        double angle = std::numbers::pi * k / 6;   // half a disk: the fan stays open
        positions.push_back({std::cos(angle), std::sin(angle), 0});
        if (k > 0) faces.push_back({0, k, k + 1});
    }
    MeshStatistics s = compute_statistics(make_mesh(positions, faces));
    EXPECT_EQ(s.non_manifold_vertices, 0u);
    EXPECT_EQ(s.boundary_edges, 7u);   // 5 rim edges and the two end spokes
    EXPECT_EQ(s.boundary_loops, 1u);
    EXPECT_EQ(s.euler_characteristic, 7 - 11 + 5);
    EXPECT_EQ(s.genus, 0.0);
}

TEST(Statistics, BowTieHasOneNonManifoldVertexAndTwoLoops) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.non_manifold_vertices, 1u);
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_FALSE(s.manifold);
    EXPECT_EQ(s.genus, 0.0);
    EXPECT_EQ(s.components, 1u);
    EXPECT_EQ(s.boundary_edges, 6u);
    EXPECT_EQ(s.boundary_loops, 2u);   // split by fan at the shared vertex
}

TEST(Statistics, TetrahedraSharingAVertexHaveOneNonManifoldVertex) {
    // Closed fans: no boundary edge gives the pinch away.
    std::vector<Vec3> positions{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    Mesh mesh = make_mesh(positions, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                      {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.non_manifold_vertices, 1u);
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_EQ(s.boundary_loops, 0u);
    EXPECT_EQ(s.edges, 12u);
    EXPECT_EQ(s.euler_characteristic, 7 - 12 + 8);
    EXPECT_FALSE(s.manifold);
}

TEST(Statistics, ThreeTrianglesOnOneEdgeAreNonManifold) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.edges, 7u);
    EXPECT_EQ(s.non_manifold_edges, 1u);
    EXPECT_EQ(s.non_manifold_vertices, 2u);   // both ends of the edge
    EXPECT_EQ(s.boundary_edges, 6u);
    EXPECT_EQ(s.boundary_loops, 3u);          // one chain per sheet
    EXPECT_FALSE(s.manifold);
    EXPECT_EQ(s.genus, 0.0);
}

TEST(Statistics, DegenerateFacesAreBelowTheRelativeThreshold) {
    // Bounding box 2 x 1 x 0: the threshold is 1e-12 * 5.
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0.5, 1e-12, 0}, {0.5, 1e-5, 0}},
                          {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 1, 5}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.degenerate_faces, 2u);   // the collinear one and the 5e-13 sliver, not the 5e-6 one
    EXPECT_DOUBLE_EQ(s.surface_area, 0.5 + 0.5e-12 + 0.5e-5);
}

TEST(Statistics, NewellAreaOfATiltedNonConvexPolygon) {
    // An L-shaped hexagon of area 3, rotated 30 degrees about the x axis.
    double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    std::vector<Vec3> positions;
    for (auto [x, y] : {std::pair{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}, {0.0, 2.0}})
        positions.push_back({x + 100, y * c, y * s});
    MeshStatistics stats = compute_statistics(make_mesh(positions, {{0, 1, 2, 3, 4, 5}}));
    EXPECT_NEAR(stats.surface_area, 3.0, 1e-12);
    EXPECT_EQ(stats.polygons, 1u);
}

TEST(Statistics, CountsFacesBySize) {
    std::vector<Vec3> positions;
    for (int k = 0; k < 6; ++k) positions.push_back({std::cos(k * 1.0), std::sin(k * 1.0), 0});
    Mesh mesh = make_mesh(positions, {{0, 1, 2}, {0, 1, 2, 3}, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4, 5}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.triangles, 1u);
    EXPECT_EQ(s.quads, 1u);
    EXPECT_EQ(s.polygons, 2u);
    EXPECT_EQ(s.corners, 3u + 4 + 5 + 6);
}

TEST(Statistics, FacesNamingAVertexTwiceAreCounted) {
    std::vector<Vec3> positions;
    for (int k = 0; k < 20; ++k) positions.push_back({std::cos(k * 0.3), std::sin(k * 0.3), 0});
    std::vector<uint32_t> clean(20), repeated;
    for (uint32_t k = 0; k < 20; ++k) clean[k] = k;
    for (uint32_t k = 0; k < 19; ++k) {   // long enough to take the sorting path
        repeated.push_back(k);
        if (k == 9) repeated.push_back(3);
    }
    Mesh mesh = make_mesh(positions, {{0, 1, 1, 2}, {0, 1, 2}, clean, repeated});
    EXPECT_EQ(compute_statistics(mesh).repeated_vertex_faces, 2u);
}

TEST(Statistics, CountsChannelValuesCreasesAndCorners) {
    Mesh mesh = make_cube();
    mesh.normal.values.assign(3 * 6, 0.0);
    mesh.normal.indices.assign(mesh.corner_count(), 5);
    mesh.tangent.values.assign(4 * 2, 1.0);   // values without indices: absent
    mesh.creases = {{0, 1, 2.0}, {1, 3, 10.0}};
    mesh.corners = {{7, 3.0}};
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.normal_values, 6u);
    EXPECT_EQ(s.tangent_values, 0u);
    EXPECT_EQ(s.uv_values, 0u);
    EXPECT_EQ(s.creases, 2u);
    EXPECT_EQ(s.vertex_corners, 1u);
    EXPECT_EQ(s.uv_area, 0.0);
    EXPECT_GT(s.uv_min.x, s.uv_max.x);   // no UVs: the range stays empty
}

TEST(Statistics, UnitSquareUvQuadHasAreaOne) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}});
    set_corner_uvs(mesh, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    mesh.uv.values.insert(mesh.uv.values.end(), {5.0, 5.0});   // referenced by no corner
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.uv_values, 5u);
    EXPECT_EQ(s.uv_min, (Vec2{0, 0}));
    EXPECT_EQ(s.uv_max, (Vec2{1, 1}));
    EXPECT_EQ(s.uv_area, 1.0);
    EXPECT_EQ(s.flipped_uv_faces, 0u);
    EXPECT_EQ(s.zero_area_uv_faces, 0u);
}

TEST(Statistics, MirroredAndCollapsedUvFaces) {
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}},
                          {{0, 1, 2, 3}, {1, 4, 5, 2}, {1, 4, 5}});
    set_corner_uvs(mesh, {{0, 0}, {1, 0}, {1, 1}, {0, 1},          // counter-clockwise
                          {2, 0}, {1, 0}, {1, 1}, {2, 1},          // mirrored: clockwise
                          {0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}});    // collapsed to a point
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.flipped_uv_faces, 1u);
    EXPECT_EQ(s.zero_area_uv_faces, 1u);
    EXPECT_EQ(s.uv_area, 2.0);
    EXPECT_EQ(s.uv_min, (Vec2{0, 0}));
    EXPECT_EQ(s.uv_max, (Vec2{2, 1}));
}

TEST(Statistics, AllMirroredUvsAreAllFlipped) {
    // Clockwise in UV everywhere: flipped is a per-face sign, not a minority vote.
    Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
    set_corner_uvs(mesh, {{0, 0}, {0, 1}, {1, 1}, {0, 0}, {1, 1}, {1, 0}});
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.flipped_uv_faces, 2u);
    EXPECT_EQ(s.uv_area, 1.0);
}

TEST(Statistics, EmptyMeshHasNoTopology) {
    MeshStatistics s = compute_statistics(Mesh{});
    EXPECT_EQ(s.faces, 0u);
    EXPECT_EQ(s.edges, 0u);
    EXPECT_EQ(s.components, 0u);
    EXPECT_EQ(s.euler_characteristic, 0);
    EXPECT_TRUE(s.manifold);
    EXPECT_TRUE(s.bounds.empty());
}

// A triangulated, jittered torus with holes and UVs: large enough for
// several parallel chunks and an order-sensitive area sum.
Mesh make_holed_torus() {
    Mesh quads = make_torus(300, 200);
    Mesh mesh;
    mesh.positions = quads.positions;
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        mesh.positions[v].z += 1e-3 * std::sin(double(v * v % 9973));
    std::vector<Vec2> uvs;
    for (size_t f = 0; f < quads.face_count(); ++f) {
        if (f % 97 == 13) continue;   // a hole
        const uint32_t* q = &quads.face_vertices[quads.face_begin(f)];
        double i = double(f / 200), j = double(f % 200), sign = f % 5 == 0 ? -1 : 1;   // every fifth mirrored
        const Vec2 corner_uv[4] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
        for (uint32_t k : {0, 1, 2, 0, 2, 3}) {
            mesh.face_vertices.push_back(q[k]);
            uvs.push_back({corner_uv[k].x / 300, sign * corner_uv[k].y / 200});
            if (mesh.face_vertices.size() % 3 == 0) mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
        }
    }
    set_corner_uvs(mesh, uvs);
    return mesh;
}

TEST(Statistics, EdgeCountsAgreeWithAMapOfVertexPairs) {
    Mesh mesh = make_holed_torus();
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = 0; k < 3; ++k) {
            uint32_t a = mesh.face_vertices[3 * f + k], b = mesh.face_vertices[3 * f + (k + 1) % 3];
            ++uses[std::minmax(a, b)];
        }
    size_t boundary = 0;
    for (const auto& [edge, count] : uses) boundary += count == 1;
    MeshStatistics s = compute_statistics(mesh);
    EXPECT_EQ(s.edges, uses.size());
    EXPECT_EQ(s.boundary_edges, boundary);
    size_t holes = (60000 + 96 - 13) / 97;   // faces f < 60000 with f % 97 == 13
    EXPECT_EQ(boundary, 4 * holes);
    EXPECT_EQ(s.boundary_loops, holes);       // the holes never touch each other
    EXPECT_EQ(s.euler_characteristic, (long long)s.vertices - (long long)uses.size() + (long long)s.faces);
    EXPECT_EQ(s.genus, 1.0);
}

void expect_same(const MeshStatistics& a, const MeshStatistics& b) {
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.components, b.components);
    EXPECT_EQ(a.boundary_edges, b.boundary_edges);
    EXPECT_EQ(a.boundary_loops, b.boundary_loops);
    EXPECT_EQ(a.non_manifold_edges, b.non_manifold_edges);
    EXPECT_EQ(a.non_manifold_vertices, b.non_manifold_vertices);
    EXPECT_EQ(a.euler_characteristic, b.euler_characteristic);
    EXPECT_EQ(a.genus, b.genus);
    EXPECT_EQ(a.degenerate_faces, b.degenerate_faces);
    EXPECT_EQ(a.flipped_uv_faces, b.flipped_uv_faces);
    EXPECT_EQ(a.zero_area_uv_faces, b.zero_area_uv_faces);
    EXPECT_EQ(a.uv_min, b.uv_min);
    EXPECT_EQ(a.uv_max, b.uv_max);
    EXPECT_EQ(a.uv_area, b.uv_area);             // bit for bit
    EXPECT_EQ(a.surface_area, b.surface_area);   // bit for bit
}

TEST(Statistics, ResultsDoNotDependOnTheThreadCount) {
    Mesh mesh = make_holed_torus();
    set_thread_count(1);
    MeshStatistics reference = compute_statistics(mesh);
    EXPECT_EQ(reference.flipped_uv_faces, 2u * 12000 - 2 * 124);   // every fifth quad minus the holes among them
    for (int threads : {2, 3, 8}) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        expect_same(compute_statistics(mesh), reference);
    }
    set_thread_count(0);
}

// Issue 21, numbers at the edge: areas and zero-area counts of the same
// shapes scaled by powers of two, so the expected values are exact: from
// 2^-1040 (denormal coordinates) through 1 to 2^500, and a triangle reaching
// 1e308, whose squared coordinates overflow.
TEST(Statistics, AreasAndZeroAreaCountsDoNotDependOnScale) {
    // A unit right triangle, a unit square, and a collinear (zero-area) triangle.
    const Mesh base = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}, {3, 0, 0}},
                                {{0, 1, 2}, {1, 3, 2}, {0, 4, 5}, {0, 1, 3, 2}});
    for (int k : {-1040, -600, -300, 0, 300, 500}) {
        Mesh mesh = base;
        for (Vec3& p : mesh.positions) p = {std::ldexp(p.x, k), std::ldexp(p.y, k), std::ldexp(p.z, k)};
        const MeshStatistics s = compute_statistics(mesh);
        // 0.5 + 0.5 + 0 + 1, times 4^k (0 once that is below double's range).
        EXPECT_EQ(s.surface_area, std::ldexp(2.0, 2 * k)) << "2^" << k;
        EXPECT_EQ(s.degenerate_faces, 1u) << "2^" << k;
    }
    // Corners at 0, (1, 0, 0) and (1e308, 1e308, 1e308): area |(0, -1e308,
    // 1e308)| / 2, finite although every square of a coordinate overflows.
    const MeshStatistics far = compute_statistics(make_mesh({{0, 0, 0}, {1, 0, 0}, {1e308, 1e308, 1e308}}, {{0, 1, 2}}));
    EXPECT_DOUBLE_EQ(far.surface_area, 1e308 * std::numbers::sqrt2 / 2);
    // Relative to its bounding box (diagonal 1.7e308) it is a sliver: its area
    // is 2e-309 of the diagonal squared, below the 1e-12 of a zero-area face.
    EXPECT_EQ(far.degenerate_faces, 1u);
}

TEST(Statistics, UvAreaDoesNotDependOnScale) {
    for (int k : {-1040, 0, 1000}) {
        Mesh mesh = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
        set_corner_uvs(mesh, {{0, 0}, {std::ldexp(1.0, k), 0}, {0, std::ldexp(1.0, k)}});
        const MeshStatistics s = compute_statistics(mesh);
        EXPECT_EQ(s.uv_area, std::ldexp(0.5, 2 * k)) << "2^" << k;
        EXPECT_EQ(s.zero_area_uv_faces, 0u) << "2^" << k;
        EXPECT_EQ(s.flipped_uv_faces, 0u) << "2^" << k;
    }
}

}  // namespace
}  // namespace meshtex
