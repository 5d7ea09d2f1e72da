// --tolerance near extraordinary vertices, where a single rate per face
// cannot meet it (issue 21): the faces whose best rate fails are cut into
// cells of their parameter domain, squares of a quad's (Catmull-Clark) and
// triangles of a triangle's (Loop). The distance is measured here apart
// from the tessellator: at points of every output facet other than its
// vertices (edge midpoints, centroid), each located on the limit by the
// face and domain point it came from, and compared with Bfr's limit
// evaluated through LimitSurface, not through the code under test.
#include <meshtex/statistics.h>
#include <meshtex/io.h>
#include <meshtex/subdiv.h>

#include "../lib/subdiv/limit_surface.h"
#include "fixtures/cubes.h"
#include "fixtures/octahedra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

namespace meshtex {
namespace {

using testing::pulled_corner_cube;         // the shape (fixtures/cubes.h)
using testing::pulled_vertex_octahedron;   // its Loop case (fixtures/octahedra.h)

double diagonal(const Mesh& mesh) { return length(bounding_box(mesh.positions).size()); }

// The distance from a point near the limit surface to it: to the tangent
// plane of the nearest of a dense set of limit samples. The plane's error is
// about the curvature times the squared sample spacing, a few percent of the
// tolerance at the spacings below.
struct Sampling {
    std::vector<Vec3> points, normals;
    std::map<std::tuple<long, long, long>, std::vector<uint32_t>> cells;
    double cell = 0;
    std::tuple<long, long, long> key(Vec3 p) const {
        return {long(std::floor(p.x / cell)), long(std::floor(p.y / cell)), long(std::floor(p.z / cell))};
    }
    double distance(Vec3 p) const {
        double best = HUGE_VAL;
        uint32_t nearest = 0;
        auto [x, y, z] = key(p);
        for (long i = x - 1; i <= x + 1; ++i)
            for (long j = y - 1; j <= y + 1; ++j)
                for (long k = z - 1; k <= z + 1; ++k) {
                    auto it = cells.find({i, j, k});
                    if (it == cells.end()) continue;
                    for (uint32_t q : it->second)
                        if (length(points[q] - p) < best) best = length(points[q] - p), nearest = q;
                }
        return best == HUGE_VAL ? HUGE_VAL : std::abs(dot(p - points[nearest], normals[nearest]));
    }
};

// Dense samples of the limit near every base corner and everywhere else
// coarser: the rate n grid of every face, plus grids 64 times finer in the
// squares (triangles, for a triangle's domain) of 1/n at its corners, where
// the extraordinary vertices are.
Sampling limit_sampling(const Mesh& mesh, int n, double cell, const subdiv::SubdivideOptions& options = {}) {
    Sampling sampling;
    sampling.cell = cell;
    subdiv::LimitSurface surface(mesh, options, "test");
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        subdiv::LimitSurface::Face face;
        if (!surface.prepare(OpenSubdiv::Far::Index(f), 1 << 20, face)) continue;
        bool triangle = face.parameterization().GetType() == OpenSubdiv::Bfr::Parameterization::TRI;
        auto add = [&](double s, double t) {
            double st[2] = {s, t};
            subdiv::LimitPoint point = face.evaluate(st);
            sampling.points.push_back(point.position);
            sampling.normals.push_back(point.normal);
        };
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= (triangle ? n - i : n); ++j) add(double(i) / n, double(j) / n);
        const int fine = 64;
        for (int corner = 0; corner < (triangle ? 3 : 4); ++corner)
            for (int i = 0; i <= fine; ++i)
                for (int j = 0; j <= (triangle ? fine - i : fine); ++j) {
                    double s = double(i) / (fine * n), t = double(j) / (fine * n);
                    if (!triangle)
                        add(corner & 1 ? 1 - s : s, corner & 2 ? 1 - t : t);
                    else if (corner == 0)
                        add(s, t);
                    else if (corner == 1)
                        add(1 - s - t, t);
                    else
                        add(s, 1 - s - t);
                }
    }
    for (uint32_t q = 0; q < sampling.points.size(); ++q) sampling.cells[sampling.key(sampling.points[q])].push_back(q);
    return sampling;
}

// The largest distance to `limit` of every facet's edge midpoints and
// centroid (points a facet's corners, which lie on the limit, do not give).
double distance_to_limit(const Mesh& out, const Sampling& limit) {
    double worst = 0;
    for (size_t f = 0; f < out.face_count(); ++f) {
        uint32_t n = out.face_size(f);
        const uint32_t* v = &out.face_vertices[out.face_begin(f)];
        Vec3 centroid;
        for (uint32_t k = 0; k < n; ++k) {
            Vec3 a = out.positions[v[k]], b = out.positions[v[(k + 1) % n]];
            worst = std::max(worst, limit.distance((a + b) * 0.5));
            centroid = centroid + a * (1.0 / n);
        }
        worst = std::max(worst, limit.distance(centroid));
    }
    return worst;
}

bool watertight_and_closed(const Mesh& mesh) {
    MeshStatistics stats = compute_statistics(mesh);
    return stats.boundary_edges == 0 && stats.non_manifold_edges == 0 && stats.components == 1;
}

// A shared regression shape (OBJ), or nothing when the file is absent.
std::optional<Mesh> read_shape(const std::filesystem::path& path, Diagnostics& diag) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream bytes;
    bytes << in.rdbuf();
    return read_mesh(bytes.str(), MeshFormat::Obj, {path.filename().string(), {}}, diag);
}

subdiv::SubdivideOptions loop_scheme() {
    subdiv::SubdivideOptions options;
    options.scheme = subdiv::Scheme::Loop;
    return options;
}

subdiv::SubdivideResult to_tolerance(const Mesh& mesh, double tolerance, size_t max_faces = 50'000'000,
                                     subdiv::SubdivideOptions options = {}) {
    options.tolerance = tolerance;
    options.max_faces = max_faces;
    Diagnostics diag;
    return subdiv::subdivide(mesh, options, "test", diag);
}

// Every edge is used by exactly two facets, in opposite directions: no crack,
// and no T-junction (a vertex inside another facet's edge leaves that edge
// with one user).
bool edges_pair_up(const Mesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = 0, n = mesh.face_size(f); k < n; ++k) {
            uint32_t a = mesh.face_vertices[mesh.face_begin(f) + k];
            uint32_t b = mesh.face_vertices[mesh.face_begin(f) + (k + 1) % n];
            ++directed[{a, b}];
        }
    for (const auto& [edge, count] : directed) {
        auto back = directed.find({edge.second, edge.first});
        if (count != 1 || back == directed.end() || back->second != 1) return false;
    }
    return true;
}

TEST(ExtraordinaryTolerance, PulledCornerCubeMeetsTheTolerance) {
    Mesh cube = pulled_corner_cube();
    const double tolerance = 1e-4;
    subdiv::SubdivideResult result = to_tolerance(cube, tolerance);
    EXPECT_TRUE(result.tolerance_met);
    EXPECT_FALSE(result.budget_exceeded);
    EXPECT_LE(result.max_distance, tolerance);
    EXPECT_GT(result.split_faces, 0u);
    EXPECT_EQ(find_mesh_defect(result.mesh), "");
    EXPECT_TRUE(watertight_and_closed(result.mesh));
    EXPECT_TRUE(edges_pair_up(result.mesh));
    // Refined where the corners need it, not everywhere: a quarter of the
    // faces of a uniform tessellation at the finest squares' spacing.
    EXPECT_LT(result.mesh.face_count() * 4, result.uniform_faces);

    // Independently: every facet's edge midpoints and centroid against a
    // dense sampling of the limit.
    double worst = distance_to_limit(result.mesh, limit_sampling(cube, 512, 0.01));
    // 1.1 T allows for the tangent planes' error.
    EXPECT_LE(worst, 1.1 * tolerance);
    EXPECT_GT(worst, tolerance / 20);   // the check sees the facets' error
}

TEST(ExtraordinaryTolerance, SplitFacesDoNotDependOnTheThreadCount) {
    Mesh cube = pulled_corner_cube();
    set_thread_count(1);
    Mesh one = to_tolerance(cube, 3e-4).mesh;
    set_thread_count(0);
    Mesh all = to_tolerance(cube, 3e-4).mesh;
    EXPECT_TRUE(one.positions == all.positions);
    EXPECT_EQ(one.face_vertices, all.face_vertices);
    EXPECT_EQ(one.face_offsets, all.face_offsets);
}

TEST(ExtraordinaryTolerance, TheFaceBudgetStopsItAndSaysSo) {
    Mesh cube = pulled_corner_cube();
    const size_t budget = 3000;
    subdiv::SubdivideOptions options;
    options.tolerance = 1e-4;
    options.max_faces = budget;
    Diagnostics diag;
    subdiv::SubdivideResult result = subdiv::subdivide(cube, options, "cube", diag);
    EXPECT_TRUE(result.budget_exceeded);
    EXPECT_FALSE(result.tolerance_met);
    EXPECT_LE(result.mesh.face_count(), budget);
    EXPECT_GT(result.max_distance, options.tolerance);
    EXPECT_TRUE(watertight_and_closed(result.mesh));
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("subdiv::SubdivideOptions::max_faces 3000"), std::string::npos) << diag.warnings[0];

    options.max_faces = 0;
    EXPECT_THROW(subdiv::check_subdivide_options(options), Error);
    options.max_faces = 5;   // below the six faces of the coarsest tessellation
    EXPECT_THROW(subdiv::subdivide(cube, options, "cube", diag), Error);
}

// Regression shapes with extraordinary vertices at 1e-5 of the diagonal,
// the cheap ones (a few base faces each): valence 3 (cube), valence 4 amid
// triangles (pyramid, refined once into quads) and a boundary
// extraordinary vertex (xord_boundary). catmark_xord_interior also meets it
// but takes 4 s of CPU, more than these three together.
TEST(ExtraordinaryTolerance, RegressionShapesAtATenThousandthOfAPercent) {
    std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "osd-shapes";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (the shared test data)";
    for (const char* name : {"catmark_cube.obj", "catmark_pyramid.obj", "catmark_xord_boundary.obj"}) {
        SCOPED_TRACE(name);
        Diagnostics diag;
        std::optional<Mesh> read = read_shape(dir / name, diag);
        if (!read) {
            ADD_FAILURE() << "missing " << name;
            continue;
        }
        Mesh& mesh = *read;
        subdiv::SubdivideOptions options;
        options.tolerance = 1e-5;
        options.tolerance_relative = true;
        subdiv::SubdivideResult result = subdiv::subdivide(mesh, options, name, diag);
        EXPECT_TRUE(result.tolerance_met);
        EXPECT_LE(result.max_distance, 1e-5 * diagonal(mesh) * (1 + 1e-12));
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
        EXPECT_TRUE(edges_pair_up(result.mesh) || compute_statistics(mesh).boundary_edges > 0);
    }
}

// Loop (issue 21, part 2): a triangle face that no rate meets is cut into
// triangles of its barycentric domain, as the octahedron's six valence-4
// vertices need at 1e-5 of the diagonal.
TEST(ExtraordinaryTolerance, PulledVertexOctahedronMeetsTheToleranceUnderLoop) {
    Mesh octahedron = pulled_vertex_octahedron();
    for (auto [relative, samples] : {std::pair{1e-4, 512}, {1e-5, 1024}}) {
        SCOPED_TRACE(relative);
        const double tolerance = relative * diagonal(octahedron);
        subdiv::SubdivideResult result = to_tolerance(octahedron, tolerance, 50'000'000, loop_scheme());
        EXPECT_TRUE(result.tolerance_met);
        EXPECT_FALSE(result.budget_exceeded);
        EXPECT_LE(result.max_distance, tolerance);
        // At 1e-4 one rate per face still does (valence 4 falls faster
        // than valence 3 under Catmull-Clark); at 1e-5 every face is split.
        if (relative < 1e-4) {
            EXPECT_EQ(result.split_faces, 8u);
            EXPECT_LT(result.mesh.face_count() * 4, result.uniform_faces);
        }
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
        EXPECT_TRUE(watertight_and_closed(result.mesh));
        EXPECT_TRUE(edges_pair_up(result.mesh));
        // Every output facet a triangle: Loop's cells are triangles.
        EXPECT_EQ(result.mesh.corner_count(), 3 * result.mesh.face_count());

        double worst = distance_to_limit(result.mesh, limit_sampling(octahedron, samples, 0.01, loop_scheme()));
        EXPECT_LE(worst, 1.1 * tolerance);
        EXPECT_GT(worst, tolerance / 20);
    }
}

TEST(ExtraordinaryTolerance, SplitTrianglesDoNotDependOnTheThreadCount) {
    Mesh octahedron = pulled_vertex_octahedron();
    set_thread_count(1);
    subdiv::SubdivideResult first = to_tolerance(octahedron, 3e-5, 50'000'000, loop_scheme());
    EXPECT_GT(first.split_faces, 0u);
    const Mesh& one = first.mesh;
    set_thread_count(0);
    Mesh all = to_tolerance(octahedron, 3e-5, 50'000'000, loop_scheme()).mesh;
    EXPECT_TRUE(one.positions == all.positions);
    EXPECT_EQ(one.face_vertices, all.face_vertices);
    EXPECT_EQ(one.face_offsets, all.face_offsets);
}

TEST(ExtraordinaryTolerance, TheFaceBudgetStopsLoopAndSaysSo) {
    Mesh octahedron = pulled_vertex_octahedron();
    const size_t budget = 3000;
    subdiv::SubdivideOptions options = loop_scheme();
    options.tolerance = 1e-4;
    options.max_faces = budget;
    Diagnostics diag;
    subdiv::SubdivideResult result = subdiv::subdivide(octahedron, options, "octahedron", diag);
    EXPECT_TRUE(result.budget_exceeded);
    EXPECT_FALSE(result.tolerance_met);
    EXPECT_LE(result.mesh.face_count(), budget);
    EXPECT_GT(result.max_distance, options.tolerance);
    EXPECT_TRUE(watertight_and_closed(result.mesh));
    EXPECT_TRUE(edges_pair_up(result.mesh));
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("subdiv::SubdivideOptions::max_faces 3000"), std::string::npos) << diag.warnings[0];

    options.max_faces = 7;   // below the eight faces of the coarsest tessellation
    EXPECT_THROW(subdiv::subdivide(octahedron, options, "octahedron", diag), Error);
}

// OpenSubdiv's Loop regression shapes with extraordinary vertices at 1e-5 of
// the diagonal, split and unsplit faces side by side: valence 3
// (tetrahedron), interior and boundary extraordinary vertices; at least
// one of them needs its faces split.
TEST(ExtraordinaryTolerance, LoopRegressionShapesAtATenThousandthOfAPercent) {
    std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "osd-shapes";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (the shared test data)";
    size_t split = 0;
    for (const char* name : {"loop_tetrahedron.obj", "loop_xord_interior.obj", "loop_xord_boundary.obj"}) {
        SCOPED_TRACE(name);
        Diagnostics diag;
        std::optional<Mesh> read = read_shape(dir / name, diag);
        if (!read) {
            ADD_FAILURE() << "missing " << name;
            continue;
        }
        Mesh& mesh = *read;
        subdiv::SubdivideOptions options = loop_scheme();
        options.tolerance = 1e-5;
        options.tolerance_relative = true;
        subdiv::SubdivideResult result = subdiv::subdivide(mesh, options, name, diag);
        EXPECT_TRUE(result.tolerance_met);
        split += result.split_faces;
        EXPECT_LE(result.max_distance, 1e-5 * diagonal(mesh) * (1 + 1e-12));
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
        // Open shapes: a crack or T-junction would open a hole of its own.
        MeshStatistics base = compute_statistics(mesh), out = compute_statistics(result.mesh);
        if (base.boundary_edges == 0) {
            EXPECT_TRUE(edges_pair_up(result.mesh));
        }
        EXPECT_EQ(out.boundary_loops, base.boundary_loops);
        EXPECT_EQ(out.non_manifold_edges, 0u);
    }
    EXPECT_GT(split, 0u);
}

}  // namespace
}  // namespace meshtex
