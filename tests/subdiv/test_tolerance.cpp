// Tolerance-driven subdivision. The references do not share the code under
// test: Far's exact limit (uniform refinement then Limit(), the oracle of
// docs/subdivision.md) checks the Bfr limit the tessellator samples, and the
// uniform levels' errors are measured from Far alone.
#include <meshtex/io.h>
#include <meshtex/statistics.h>
#include <meshtex/subdiv.h>

#include "../lib/subdiv/limit_surface.h"
#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace meshtex {
namespace {

using testing::height_grid;
using testing::octahedron;
using testing::seamed_quad_cube;

Mesh refine(const Mesh& mesh, subdiv::SubdivideOptions options) {
    Diagnostics diag;
    return subdiv::subdivide(mesh, options, "test", diag).mesh;
}

subdiv::SubdivideResult to_tolerance(const Mesh& mesh, double tolerance,
                                     subdiv::Scheme scheme = subdiv::Scheme::CatmullClark) {
    subdiv::SubdivideOptions options;
    options.scheme = scheme;
    options.tolerance = tolerance;
    Diagnostics diag;
    return subdiv::subdivide(mesh, options, "test", diag);
}

double diagonal(const Mesh& mesh) { return length(bounding_box(mesh.positions).size()); }



Mesh creased_cube() {
    Mesh cube = seamed_quad_cube();
    cube.creases.push_back({0, 1, 2.5});
    cube.creases.push_back({1, 2, 2.5});
    return cube;
}

// A flat 8 x 8 grid with one raised vertex: detail in one place only.
Mesh bumped_plane() {
    return height_grid(8, [](int i, int j) { return i == 2 && j == 5 ? 1.5 : 0.0; });
}

// Far's level-(k+1) vertex V_k + g is the child of level-k face g (Far numbers
// the children of vertices first, then of faces), and a quad's child faces
// are its four quadrants in corner order, numbered after their parent's.
// The test checks the first of these facts before relying on it.
TEST(LimitSurface, MatchesFarsExactLimitAtFaceCentres) {
    for (const Mesh& mesh : {seamed_quad_cube(), creased_cube(), height_grid(3, [](int i, int j) {
                                 return 0.2 * i * j - 0.1 * j * j;
                             })}) {
        subdiv::SubdivideOptions one;
        Mesh level1 = refine(mesh, one);
        for (size_t f = 0; f < mesh.face_count(); ++f) {
            Vec3 centroid;
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c)
                centroid = centroid + mesh.positions[mesh.face_vertices[c]] * 0.25;
            ASSERT_LT(length(level1.positions[mesh.vertex_count() + f] - centroid), 1e-12);
        }

        subdiv::LimitSurface surface(mesh, {}, "test");
        const int depth = 3;
        std::vector<Mesh> limits;   // limits[k]: level k + 1 on the limit surface
        std::vector<size_t> vertices{mesh.vertex_count()};
        for (int k = 0; k <= depth; ++k) {
            subdiv::SubdivideOptions options;
            options.levels = k + 1;
            options.limit = true;
            limits.push_back(refine(mesh, options));
            if (k < depth) {
                subdiv::SubdivideOptions plain;
                plain.levels = k + 1;
                vertices.push_back(refine(mesh, plain).vertex_count());
            }
        }
        double worst = 0;
        const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (size_t f = 0; f < mesh.face_count(); ++f) {
            subdiv::LimitSurface::Face face;
            ASSERT_TRUE(surface.prepare(OpenSubdiv::Far::Index(f), 1 << depth, face));
            // (level-k face index, its parametric square's origin and size)
            struct Square { size_t face; double s, t, size; };
            std::vector<Square> squares{{f, 0, 0, 1}};
            for (int k = 0; k <= depth; ++k) {
                std::vector<Square> next;
                for (const Square& q : squares) {
                    double centre[2] = {q.s + q.size / 2, q.t + q.size / 2};
                    Vec3 bfr = face.evaluate(centre).position;
                    Vec3 far = limits[size_t(k)].positions[vertices[size_t(k)] + q.face];
                    worst = std::max(worst, length(bfr - far));
                    for (int c = 0; c < 4; ++c)
                        next.push_back({4 * q.face + size_t(c), q.s + corners[c][0] * q.size / 2,
                                        q.t + corners[c][1] * q.size / 2, q.size / 2});
                }
                squares = std::move(next);
            }
        }
        EXPECT_LT(worst, 1e-12 * diagonal(mesh));
    }
}

// The error of the uniform level-L limit tessellation, from Far alone: each
// level-L facet against the exact limit at its edge midpoints and centre
// (both diagonals' midpoints), those being level-(L+1) vertices.
double uniform_limit_error(const Mesh& mesh, int levels, subdiv::Scheme scheme) {
    subdiv::SubdivideOptions coarse_options, fine_options;
    coarse_options.scheme = fine_options.scheme = scheme;
    coarse_options.levels = levels;
    fine_options.levels = levels + 1;
    coarse_options.limit = fine_options.limit = true;
    Mesh coarse = refine(mesh, coarse_options), fine = refine(mesh, fine_options);
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> fine_edges;   // sorted ends -> faces' third parties
    std::vector<std::set<uint32_t>> neighbours(fine.vertex_count());
    for (size_t f = 0; f < fine.face_count(); ++f)
        for (uint32_t k = 0, n = fine.face_size(f); k < n; ++k) {
            uint32_t a = fine.face_vertices[fine.face_begin(f) + k];
            uint32_t b = fine.face_vertices[fine.face_begin(f) + (k + 1) % n];
            neighbours[a].insert(b);
            neighbours[b].insert(a);
        }
    double worst = 0;
    for (size_t f = 0; f < coarse.face_count(); ++f) {
        uint32_t n = coarse.face_size(f);
        const uint32_t* v = &coarse.face_vertices[coarse.face_begin(f)];
        for (uint32_t k = 0; k < n; ++k) {
            uint32_t a = v[k], b = v[(k + 1) % n];
            std::vector<uint32_t> common;
            std::set_intersection(neighbours[a].begin(), neighbours[a].end(), neighbours[b].begin(),
                                  neighbours[b].end(), std::back_inserter(common));
            if (common.size() != 1) return NAN;
            worst = std::max(worst, length((coarse.positions[a] + coarse.positions[b]) * 0.5 - fine.positions[common[0]]));
        }
        if (n == 4) {
            Vec3 centre = fine.positions[coarse.vertex_count() + f];   // vertex children first, then faces'
            for (int d = 0; d < 2; ++d)
                worst = std::max(worst, length((coarse.positions[v[d]] + coarse.positions[v[d + 2]]) * 0.5 - centre));
        }
    }
    return worst;
}

bool watertight_and_closed(const Mesh& mesh) {
    MeshStatistics stats = compute_statistics(mesh);
    return stats.boundary_edges == 0 && stats.non_manifold_edges == 0 && stats.components == 1;
}

TEST(SubdivideToTolerance, MeetsTheToleranceWithFewerFacesThanUniform) {
    struct Case { const char* name; Mesh mesh; subdiv::Scheme scheme; double relative; bool closed; };
    std::vector<Case> cases;
    cases.push_back({"cube", seamed_quad_cube(), subdiv::Scheme::CatmullClark, 2e-3, true});
    cases.push_back({"creased cube", creased_cube(), subdiv::Scheme::CatmullClark, 2e-3, true});
    cases.push_back({"bumped plane", bumped_plane(), subdiv::Scheme::CatmullClark, 1e-3, false});
    for (Case& c : cases) {
        SCOPED_TRACE(c.name);
        double tolerance = c.relative * diagonal(c.mesh);
        subdiv::SubdivideResult result = to_tolerance(c.mesh, tolerance, c.scheme);
        EXPECT_TRUE(result.tolerance_met);
        EXPECT_LE(result.max_distance, tolerance);
        EXPECT_GT(result.max_distance, tolerance / 10);   // not wildly finer than asked
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
        if (c.closed) {
            EXPECT_TRUE(watertight_and_closed(result.mesh));
        }
        // The uniform figure is Far's: the level below fails, the level meets.
        ASSERT_GE(result.uniform_levels, 1);
        EXPECT_GT(uniform_limit_error(c.mesh, result.uniform_levels - 1, c.scheme), tolerance);
        EXPECT_LE(uniform_limit_error(c.mesh, result.uniform_levels, c.scheme), tolerance);
        EXPECT_LT(result.mesh.face_count(), result.uniform_faces);
        EXPECT_EQ(result.uniform_faces, c.mesh.face_count() << (2 * result.uniform_levels));
    }
}

// Detail in one place: the flat faces stay coarse. Uniform refinement would
// cut all 64 faces as finely as the bump's.
TEST(SubdivideToTolerance, RefinesOnlyWhereTheDetailIs) {
    Mesh plane = bumped_plane();
    subdiv::SubdivideResult result = to_tolerance(plane, 1e-3 * diagonal(plane));
    EXPECT_LT(result.mesh.face_count() * 4, result.uniform_faces);
    // Faces far from the bump are flat and need one facet each.
    size_t unit_quads = 0;
    for (size_t f = 0; f < result.mesh.face_count(); ++f) {
        if (result.mesh.face_size(f) != 4) continue;
        Vec3 a = result.mesh.positions[result.mesh.face_vertices[result.mesh.face_begin(f)]];
        Vec3 c = result.mesh.positions[result.mesh.face_vertices[result.mesh.face_begin(f) + 2]];
        if (std::abs(length(a - c) - std::sqrt(2.0)) < 1e-9 && std::abs(a.z) < 1e-12 && std::abs(c.z) < 1e-12)
            ++unit_quads;
    }
    EXPECT_GT(unit_quads, 10u);
}

// Triangles under Catmull-Clark (refined once into quads first) and under
// Loop; every output vertex lies on the limit, so the corners of the base
// mesh land where Far's exact limit puts them.
TEST(SubdivideToTolerance, TrianglesUnderBothSchemes) {
    for (subdiv::Scheme scheme : {subdiv::Scheme::CatmullClark, subdiv::Scheme::Loop}) {
        Mesh mesh = octahedron();
        double tolerance = 2e-3 * diagonal(mesh);
        subdiv::SubdivideResult result = to_tolerance(mesh, tolerance, scheme);
        EXPECT_LE(result.max_distance, tolerance);
        EXPECT_TRUE(watertight_and_closed(result.mesh));
        subdiv::SubdivideOptions exact;
        exact.scheme = scheme;
        exact.levels = 0;
        exact.limit = true;
        Mesh corners = refine(mesh, exact);
        for (Vec3 corner : corners.positions) {
            double nearest = HUGE_VAL;
            for (Vec3 p : result.mesh.positions) nearest = std::min(nearest, length(p - corner));
            EXPECT_LT(nearest, 1e-12);
        }
        if (scheme == subdiv::Scheme::Loop) {
            EXPECT_TRUE(result.mesh.is_triangle_mesh());
        }
        EXPECT_GT(uniform_limit_error(mesh, result.uniform_levels - 1, scheme), tolerance);
    }
}

// UV seams stay seams: the cube's seamed corners keep their distinct UVs,
// and the normals are the limit's (unit, outward on a convex shape).
TEST(SubdivideToTolerance, CarriesUvSeamsAndWritesLimitNormals) {
    Mesh cube = seamed_quad_cube();
    subdiv::SubdivideOptions options;
    options.tolerance = 0.01;
    options.limit_normals = true;
    Diagnostics diag;
    Mesh out = subdiv::subdivide(cube, options, "cube", diag).mesh;
    ASSERT_TRUE(out.uv.present());
    ASSERT_TRUE(out.normal.present());
    std::set<std::pair<double, double>> base_uvs, out_uvs;
    for (size_t i = 0; i < cube.uv.value_count(); ++i) base_uvs.insert({cube.uv.value(i)[0], cube.uv.value(i)[1]});
    std::vector<std::set<uint32_t>> uvs_per_vertex(out.vertex_count());
    for (size_t c = 0; c < out.corner_count(); ++c) uvs_per_vertex[out.face_vertices[c]].insert(out.uv.indices[c]);
    size_t seam_vertices = 0;
    for (const auto& s : uvs_per_vertex) seam_vertices += s.size() > 1;
    EXPECT_GT(seam_vertices, 8u);   // the base seams' corners and the points along them
    Vec3 centre{0.5, 0.5, 0.5};
    for (size_t c = 0; c < out.corner_count(); ++c) {
        const double* n = out.normal.value(out.normal.indices[c]);
        Vec3 normal{n[0], n[1], n[2]};
        EXPECT_NEAR(length(normal), 1, 1e-12);
        EXPECT_GT(dot(normal, out.positions[out.face_vertices[c]] - centre), 0);
    }
}

TEST(SubdivideToTolerance, ThreadCountDoesNotChangeTheOutput) {
    Mesh mesh = creased_cube();
    set_thread_count(1);
    Mesh one = to_tolerance(mesh, 0.004).mesh;
    set_thread_count(0);
    Mesh all = to_tolerance(mesh, 0.004).mesh;
    EXPECT_EQ(one.positions.size(), all.positions.size());
    EXPECT_TRUE(one.positions == all.positions);
    EXPECT_EQ(one.face_vertices, all.face_vertices);
    EXPECT_EQ(one.uv.values, all.uv.values);
}

TEST(SubdivideToTolerance, Errors) {
    subdiv::SubdivideOptions options;
    options.tolerance = -1;
    EXPECT_THROW(subdiv::check_subdivide_options(options), Error);
    options.tolerance = 0.1;
    options.limit = true;
    EXPECT_THROW(subdiv::check_subdivide_options(options), Error);
    options.limit = false;
    options.limit_normals = true;
    EXPECT_NO_THROW(subdiv::check_subdivide_options(options));

    // A tolerance beyond the face budget is reported, not hidden.
    subdiv::SubdivideOptions tight_options;
    tight_options.tolerance = 1e-9;
    tight_options.max_faces = 20000;
    Diagnostics diag;
    subdiv::SubdivideResult tight = subdiv::subdivide(seamed_quad_cube(), tight_options, "test", diag);
    EXPECT_FALSE(tight.tolerance_met);
    EXPECT_TRUE(tight.budget_exceeded);
    EXPECT_LE(tight.mesh.face_count(), 20000u);
    EXPECT_GT(tight.max_distance, 1e-9);
}

// The hard cases: each tessellates within the tolerance or fails
// with an Error, never a crash or a NaN.
TEST(SubdivideToTolerance, HardCasesTessellateOrFailCleanly) {
    Diagnostics diag;
    subdiv::SubdivideOptions options;
    options.tolerance = 0.01;
    Mesh empty;
    EXPECT_THROW(subdiv::subdivide(empty, options, "empty", diag), Error);

    auto expect_within = [&](const Mesh& mesh, const char* what) {
        subdiv::SubdivideResult result = subdiv::subdivide(mesh, options, what, diag);
        EXPECT_EQ(find_mesh_defect(result.mesh), "") << what;
        EXPECT_LE(result.max_distance, options.tolerance) << what;
        bool finite = true;
        for (Vec3 p : result.mesh.positions) finite &= std::isfinite(p.x + p.y + p.z);
        EXPECT_TRUE(finite) << what;
        return result;
    };
    Mesh isolated = seamed_quad_cube();
    isolated.positions.push_back({5, 5, 5});   // used by no face
    EXPECT_EQ(expect_within(isolated, "isolated vertex").mesh.vertex_count(),
              expect_within(seamed_quad_cube(), "cube").mesh.vertex_count());

    Mesh flat = height_grid(2, [](int, int) { return 0.0; });
    flat.positions[4] = flat.positions[1];   // four faces collapse towards a zero-area one
    expect_within(flat, "zero-area faces");

    Mesh repeated = height_grid(2, [](int i, int j) { return 0.1 * i * j; });
    repeated.face_vertices[1] = repeated.face_vertices[0];   // face 0 names vertex 0 twice
    expect_within(repeated, "repeated vertex");

    for (double sharpness : {0.0, 10.0, 1e30}) {
        Mesh cube = seamed_quad_cube();   // the unit cube [0, 1]^3
        for (auto [a, b] : {std::pair{0u, 1u}, {1u, 2u}, {2u, 3u}, {3u, 0u}, {4u, 5u}, {5u, 6u}, {6u, 7u}, {7u, 4u},
                            {0u, 4u}, {1u, 5u}, {2u, 6u}, {3u, 7u}})
            cube.creases.push_back({a, b, sharpness});
        subdiv::SubdivideResult result = expect_within(cube, "creased");
        double off_the_cube = 0;   // infinitely sharp edges keep the cube; sharpness 0 rounds it
        for (Vec3 p : result.mesh.positions)
            off_the_cube = std::max(off_the_cube, std::min({p.x, p.y, p.z, 1 - p.x, 1 - p.y, 1 - p.z}));
        if (sharpness >= 10)
            EXPECT_LT(off_the_cube, 1e-12) << sharpness;
        else
            EXPECT_GT(off_the_cube, 0.05);
    }

    // Tiny and huge scales: a relative tolerance gives the same tessellation.
    options.tolerance = 1e-3;
    options.tolerance_relative = true;
    Mesh unit = subdiv::subdivide(seamed_quad_cube(), options, "unit", diag).mesh;
    for (double scale : {1e-6, 1e6}) {
        Mesh cube = seamed_quad_cube();
        for (Vec3& p : cube.positions) p = p * scale;
        Mesh scaled = subdiv::subdivide(cube, options, "scaled", diag).mesh;
        ASSERT_EQ(scaled.face_vertices, unit.face_vertices) << scale;
        for (size_t v = 0; v < unit.vertex_count(); ++v)
            EXPECT_NEAR(length(scaled.positions[v] * (1 / scale) - unit.positions[v]), 0, 1e-12) << scale;
    }
}

struct ShapeTally {
    size_t tried = 0, met = 0, fewer = 0;
};

// Every regression shape whose name `select` accepts meets a tolerance, or
// says it did not; none crashes.
ShapeTally tolerance_on_shapes(const std::filesystem::path& dir, const std::function<bool(const std::string&)>& select) {
    ShapeTally tally;
    auto& [tried, met, fewer] = tally;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".obj" || !select(entry.path().filename().string())) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        std::string name = entry.path().filename().string();
        Diagnostics diag;
        Mesh mesh;
        try {
            mesh = read_mesh(bytes.str(), MeshFormat::Obj, {name, {}}, diag);
        } catch (const Error&) {
            continue;
        }
        bool loop = name.rfind("loop_", 0) == 0, bilinear = name.rfind("bilinear_", 0) == 0;
        subdiv::SubdivideOptions options;
        options.scheme = loop ? subdiv::Scheme::Loop : bilinear ? subdiv::Scheme::Bilinear : subdiv::Scheme::CatmullClark;
        options.tolerance = 5e-3;
        options.tolerance_relative = true;
        subdiv::SubdivideResult result;
        try {
            result = subdiv::subdivide(mesh, options, name, diag);
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()), "") << name;
            continue;
        }
        ++tried;
        EXPECT_EQ(find_mesh_defect(result.mesh), "") << name;
        if (result.tolerance_met) {
            ++met;
            EXPECT_LE(result.max_distance, result.tolerance) << name;
            fewer += result.mesh.face_count() < result.uniform_faces;
        } else {
            EXPECT_GT(result.max_distance, result.tolerance) << name;
        }
    }
    return tally;
}

bool is_pole360(const std::string& name) { return name.find("pole360") != std::string::npos; }

TEST(SubdivideToTolerance, RegressionShapesMeetTheTolerance) {
    std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "osd-shapes";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (the shared test data)";
    ShapeTally tally = tolerance_on_shapes(dir, [](const std::string& name) { return !is_pole360(name); });
    EXPECT_GT(tally.tried, 90u);
    EXPECT_EQ(tally.met, tally.tried);
    EXPECT_GT(tally.fewer, tally.met / 2);
}

// The valence-360 poles take most of the time (Bfr's patch points there
// grow with valence times level), so they run as a test of their own.
TEST(SubdivideToTolerance, ValenceThreeSixtyPolesMeetTheTolerance) {
    std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "osd-shapes";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (the shared test data)";
    ShapeTally tally = tolerance_on_shapes(dir, is_pole360);
    EXPECT_EQ(tally.tried, 3u);   // catmark_pole360, catmark_nonman_quadpole360, loop_pole360
    EXPECT_EQ(tally.met, 3u);
}

}  // namespace
}  // namespace meshtex
