// Uniform refinement: counts, the exact rules on cases with closed-form
// answers (bilinear midpoints, the regular Catmull-Clark limit mask,
// infinitely sharp cube edges), convergence at the known rates, seams, and
// every OpenSubdiv regression shape either subdividing or failing cleanly.
#include <meshtex/io.h>
#include <meshtex/subdiv.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace meshtex {
namespace {

using testing::height_grid;
using testing::octahedron;
using testing::seamed_quad_cube;

subdiv::SubdivideResult refine(const Mesh& mesh, subdiv::SubdivideOptions options) {
    Diagnostics diag;
    return subdiv::subdivide(mesh, options, "test", diag);
}

subdiv::SubdivideOptions with_levels(int levels, subdiv::Scheme scheme = subdiv::Scheme::CatmullClark) {
    subdiv::SubdivideOptions options;
    options.levels = levels;
    options.scheme = scheme;
    return options;
}


// A torus of quads: every vertex has valence 4, so the mesh is regular.
Mesh torus(int around, int across) {
    Mesh mesh;
    for (int j = 0; j < across; ++j)
        for (int i = 0; i < around; ++i) {
            double a = 2 * std::numbers::pi * i / around, b = 2 * std::numbers::pi * j / across;
            double r = 2 + 0.7 * std::cos(b);
            mesh.positions.push_back({r * std::cos(a), r * std::sin(a), 0.7 * std::sin(b)});
        }
    auto id = [&](int i, int j) { return uint32_t((j % across) * around + i % around); };
    for (int j = 0; j < across; ++j)
        for (int i = 0; i < around; ++i) mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return mesh;
}


// Largest distance of the level-L mesh from the limit surface, measured at
// the parametric midpoints of its edges: the chord midpoint against the
// limit of the level-(L+1) vertex that splits the edge (the one vertex next
// to both ends there; Far numbers the children of vertices first, so vertex
// v of level L is vertex v of level L+1). Vertices alone converge faster
// than the surface near extraordinary vertices, so they would not show the
// 1/lambda rate.
double distance_to_limit(const Mesh& mesh, int levels, subdiv::Scheme scheme) {
    Mesh coarse = refine(mesh, with_levels(levels, scheme)).mesh;
    subdiv::SubdivideOptions limit = with_levels(levels + 1, scheme);
    limit.limit = true;
    Mesh fine = refine(mesh, limit).mesh;
    std::vector<std::set<uint32_t>> neighbours(fine.vertex_count());
    for (size_t f = 0; f < fine.face_count(); ++f)
        for (uint32_t k = 0, n = fine.face_size(f); k < n; ++k) {
            uint32_t a = fine.face_vertices[fine.face_begin(f) + k], b = fine.face_vertices[fine.face_begin(f) + (k + 1) % n];
            neighbours[a].insert(b);
            neighbours[b].insert(a);
        }
    double worst = 0;
    for (size_t f = 0; f < coarse.face_count(); ++f)
        for (uint32_t k = 0, n = coarse.face_size(f); k < n; ++k) {
            uint32_t a = coarse.face_vertices[coarse.face_begin(f) + k], b = coarse.face_vertices[coarse.face_begin(f) + (k + 1) % n];
            std::vector<uint32_t> common;
            std::set_intersection(neighbours[a].begin(), neighbours[a].end(), neighbours[b].begin(), neighbours[b].end(),
                                  std::back_inserter(common));
            EXPECT_EQ(common.size(), 1u);
            if (common.size() != 1) return NAN;
            Vec3 chord_midpoint = (coarse.positions[a] + coarse.positions[b]) * 0.5;
            worst = std::max(worst, length(chord_midpoint - fine.positions[common[0]]));
        }
    return worst;
}

TEST(SubdivideUniform, CatmullClarkCubeCounts) {
    Mesh cube = seamed_quad_cube();
    // V' = V + E + F, F' = 4 F on a closed quad mesh.
    subdiv::SubdivideResult one = refine(cube, with_levels(1));
    EXPECT_EQ(one.mesh.vertex_count(), 8u + 12u + 6u);
    EXPECT_EQ(one.mesh.face_count(), 24u);
    subdiv::SubdivideResult two = refine(cube, with_levels(2));
    EXPECT_EQ(two.mesh.vertex_count(), 26u + 48u + 24u);
    EXPECT_EQ(two.mesh.face_count(), 96u);
    EXPECT_EQ(find_mesh_defect(two.mesh), "");
}

TEST(SubdivideUniform, BilinearIsMidpointsAndCentroids) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 1}};
    quad.add_face({0, 1, 2, 3});
    Mesh out = refine(quad, with_levels(1, subdiv::Scheme::Bilinear)).mesh;
    ASSERT_EQ(out.vertex_count(), 9u);
    std::set<std::tuple<double, double, double>> expected{
        {0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 1}, {1, 0, 0}, {2, 1, 0.5}, {1, 2, 1}, {0, 1, 0.5}, {1, 1, 0.5}};
    std::set<std::tuple<double, double, double>> got;
    for (Vec3 p : out.positions) got.insert({p.x, p.y, p.z});
    EXPECT_EQ(got, expected);
}

// The limit of a regular interior Catmull-Clark vertex is
// (16 v + 4 sum(edge neighbours) + sum(diagonal neighbours)) / 36.
TEST(SubdivideUniform, LimitOfARegularVertexMatchesTheClosedFormMask) {
    auto bump = [](int i, int j) { return 0.1 * i * i - 0.3 * j + 0.05 * i * j * j; };
    Mesh grid = height_grid(3, bump);
    subdiv::SubdivideOptions options = with_levels(0);
    options.limit = true;
    Mesh limit = refine(grid, options).mesh;
    for (auto [i, j] : {std::pair{1, 1}, {2, 1}, {1, 2}, {2, 2}}) {
        auto p = [&](int a, int b) { return grid.positions[size_t(b * 4 + a)]; };
        Vec3 mask = p(i, j) * 16 + (p(i - 1, j) + p(i + 1, j) + p(i, j - 1) + p(i, j + 1)) * 4 +
                    p(i - 1, j - 1) + p(i + 1, j - 1) + p(i - 1, j + 1) + p(i + 1, j + 1);
        Vec3 got = limit.positions[size_t(j * 4 + i)];
        EXPECT_NEAR(length(got - mask * (1.0 / 36)), 0, 1e-12) << i << "," << j;
    }
}

// Regular regions converge by 4 per level; next to the cube's valence-3
// corners by 1/lambda(3) = 2.44 (docs/subdivision.md, "Convergence").
TEST(SubdivideUniform, ConvergesAtTheKnownRates) {
    Mesh ring = torus(12, 8);
    double d2 = distance_to_limit(ring, 2, subdiv::Scheme::CatmullClark);
    double d3 = distance_to_limit(ring, 3, subdiv::Scheme::CatmullClark);
    EXPECT_NEAR(d2 / d3, 4.0, 0.3);

    Mesh cube = seamed_quad_cube();
    double c3 = distance_to_limit(cube, 3, subdiv::Scheme::CatmullClark);
    double c4 = distance_to_limit(cube, 4, subdiv::Scheme::CatmullClark);
    double lambda3 = (5 + std::cos(2 * std::numbers::pi / 3) +
                      std::sqrt((9 + std::cos(2 * std::numbers::pi / 3)) * (1 + std::cos(2 * std::numbers::pi / 3)))) / 16;
    EXPECT_NEAR(c3 / c4, 1 / lambda3, 0.15);

    // Loop near valence-4 vertices: 1/lambda = 1/(3/8 + cos(pi/2)/4) = 2.67.
    double o3 = distance_to_limit(octahedron(), 3, subdiv::Scheme::Loop);
    double o4 = distance_to_limit(octahedron(), 4, subdiv::Scheme::Loop);
    EXPECT_NEAR(o3 / o4, 8.0 / 3.0, 0.15);
}

TEST(SubdivideUniform, InfinitelySharpCubeEdgesKeepTheCube) {
    Mesh cube = seamed_quad_cube();   // the unit cube [0, 1]^3
    for (auto [a, b] : {std::pair{0u, 1u}, {1u, 2u}, {2u, 3u}, {3u, 0u}, {4u, 5u}, {5u, 6u}, {6u, 7u}, {7u, 4u},
                        {0u, 4u}, {1u, 5u}, {2u, 6u}, {3u, 7u}})
        cube.creases.push_back({a, b, 10.0});
    Mesh out = refine(cube, with_levels(3)).mesh;
    for (Vec3 p : out.positions) {
        double inside = std::min({p.x, p.y, p.z, 1 - p.x, 1 - p.y, 1 - p.z});
        EXPECT_NEAR(inside, 0, 1e-12);   // on a face of the cube
    }
    EXPECT_FALSE(out.creases.empty());   // still sharp, so refining again keeps it
}

TEST(SubdivideUniform, LimitRefinesPastSemiSharpCreases) {
    Mesh cube = seamed_quad_cube();
    cube.creases.push_back({0, 1, 2.5});
    subdiv::SubdivideOptions options = with_levels(1);
    options.limit = true;
    subdiv::SubdivideResult result = refine(cube, options);
    EXPECT_EQ(result.levels, 1);
    EXPECT_EQ(result.limit_levels, 3);
    EXPECT_EQ(result.max_sharpness, 2.5);
    EXPECT_EQ(result.mesh.face_count(), 24u);
}

// Catmull-Clark's limit masks hold only around quads: the limit of a
// triangle mesh's vertices must not depend on how many levels come first.
TEST(SubdivideUniform, LimitOfTrianglesUnderCatmullClarkRefinesOnceFirst) {
    subdiv::SubdivideOptions none = with_levels(0), one = with_levels(1);
    none.limit = one.limit = true;
    subdiv::SubdivideResult direct = refine(octahedron(), none);
    Mesh refined = refine(octahedron(), one).mesh;
    EXPECT_EQ(direct.limit_levels, 1);
    for (size_t v = 0; v < 6; ++v)   // vertex children come first in Far's order
        EXPECT_NEAR(length(direct.mesh.positions[v] - refined.positions[v]), 0, 1e-14);
}

TEST(SubdivideUniform, LimitNormalsOfAPlaneAreItsNormal) {
    Mesh plane = height_grid(4, [](int, int) { return 0.0; });
    subdiv::SubdivideOptions options = with_levels(2);
    options.limit = true;
    options.limit_normals = true;
    Mesh out = refine(plane, options).mesh;
    ASSERT_TRUE(out.normal.present());
    for (size_t v = 0; v < out.normal.value_count(); ++v) {
        const double* n = out.normal.value(v);
        EXPECT_NEAR(n[2], 1.0, 1e-12);
    }
}

// Every base vertex keeps as many distinct UV values as it had: a seam
// stays a seam. With linear UV interpolation the corner UVs are kept exactly.
TEST(SubdivideUniform, UvSeamsStaySeams) {
    Mesh cube = seamed_quad_cube();
    auto uv_count_per_vertex = [](const Mesh& m, size_t vertices) {
        std::vector<std::set<uint32_t>> seen(vertices);
        for (size_t c = 0; c < m.corner_count(); ++c)
            if (m.face_vertices[c] < vertices) seen[m.face_vertices[c]].insert(m.uv.indices[c]);
        std::vector<size_t> counts;
        for (auto& s : seen) counts.push_back(s.size());
        return counts;
    };
    subdiv::SubdivideOptions options = with_levels(2);
    options.uv_interpolation = subdiv::UvInterpolation::All;
    Mesh out = refine(cube, options).mesh;
    // Child vertices of base vertices come first (Far's default ordering).
    EXPECT_EQ(uv_count_per_vertex(out, 8), uv_count_per_vertex(cube, 8));
    std::set<std::pair<double, double>> base_uv, corner_uv;
    for (size_t c = 0; c < cube.corner_count(); ++c) base_uv.insert({cube.uv.value(cube.uv.indices[c])[0], cube.uv.value(cube.uv.indices[c])[1]});
    for (size_t c = 0; c < out.corner_count(); ++c)
        if (out.face_vertices[c] < 8) corner_uv.insert({out.uv.value(out.uv.indices[c])[0], out.uv.value(out.uv.indices[c])[1]});
    EXPECT_EQ(corner_uv, base_uv);
}

TEST(SubdivideUniform, LoopNeedsTrianglesAndNamesTheFace) {
    Mesh cube = seamed_quad_cube();
    try {
        refine(cube, with_levels(1, subdiv::Scheme::Loop));
        FAIL() << "quads were accepted by Loop";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.where(), "face 0");
    }
    Mesh out = refine(octahedron(), with_levels(2, subdiv::Scheme::Loop)).mesh;
    EXPECT_EQ(out.face_count(), 8u * 16u);
    EXPECT_TRUE(out.is_triangle_mesh());
}

TEST(SubdivideUniform, AngleCreasesMarkTheCubeEdges) {
    subdiv::SubdivideOptions options = with_levels(1);
    options.crease_angle_degrees = 30;
    EXPECT_EQ(refine(seamed_quad_cube(), options).angle_creases, 12u);
}

TEST(SubdivideUniform, HardCasesFailCleanlyOrSubdivide) {
    Diagnostics diag;
    Mesh empty;
    EXPECT_THROW(subdiv::subdivide(empty, with_levels(1), "empty", diag), Error);
    EXPECT_THROW(subdiv::subdivide(seamed_quad_cube(), with_levels(11), "x", diag), Error);

    Mesh tangents = seamed_quad_cube();
    tangents.tangent.values = {1, 0, 0, 1};
    tangents.tangent.indices.assign(tangents.corner_count(), 0);
    Diagnostics warned;
    Mesh out = subdiv::subdivide(tangents, with_levels(1), "t", warned).mesh;
    EXPECT_FALSE(out.tangent.present());
    EXPECT_EQ(warned.warnings.size(), 1u);

    // A zero-area face and tiny and huge scales still subdivide.
    Mesh flat = height_grid(2, [](int, int) { return 0.0; });
    flat.positions[4] = flat.positions[1];
    EXPECT_NO_THROW(refine(flat, with_levels(2)));
    for (double scale : {1e-6, 1e6}) {
        Mesh cube = seamed_quad_cube();
        for (Vec3& p : cube.positions) p = p * scale;
        Mesh a = refine(cube, with_levels(2)).mesh;
        Mesh b = refine(seamed_quad_cube(), with_levels(2)).mesh;
        for (size_t v = 0; v < a.vertex_count(); ++v)
            EXPECT_NEAR(length(a.positions[v] * (1 / scale) - b.positions[v]), 0, 1e-12);
    }
}

TEST(SubdivideUniform, RegressionShapesSubdivideOrFailCleanly) {
    std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "osd-shapes";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (the shared test data)";
    size_t subdivided = 0, rejected = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".obj") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        std::string name = entry.path().filename().string();
        Diagnostics diag;
        Mesh mesh;
        try {
            mesh = read_mesh(bytes.str(), MeshFormat::Obj, {name, {}}, diag);
        } catch (const Error&) {
            continue;   // the reader's business, tested in io
        }
        bool loop = name.rfind("loop_", 0) == 0, bilinear = name.rfind("bilinear_", 0) == 0;
        subdiv::SubdivideOptions options = with_levels(2, loop ? subdiv::Scheme::Loop
                                                           : bilinear ? subdiv::Scheme::Bilinear
                                                                      : subdiv::Scheme::CatmullClark);
        // --limit refines past every semi-sharp crease; keep the suite quick
        // by evaluating the limit only where that is at most 3 levels.
        double sharpness = 0;
        for (const EdgeCrease& c : mesh.creases) sharpness = std::max(sharpness, c.sharpness < 10 ? c.sharpness : 0);
        for (const VertexCorner& c : mesh.corners) sharpness = std::max(sharpness, c.sharpness < 10 ? c.sharpness : 0);
        options.limit = sharpness <= 3;
        try {
            Mesh out = subdiv::subdivide(mesh, options, name, diag).mesh;
            EXPECT_EQ(find_mesh_defect(out), "") << name;
            for (Vec3 p : out.positions) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z)) << name;
            ++subdivided;
        } catch (const Error& e) {
            // Rejected topology, or --limit past what OpenSubdiv 3.5 can evaluate.
            EXPECT_TRUE(e.status() == ExitStatus::InvalidInput || e.status() == ExitStatus::Unsupported)
                << name << ": " << e.what();
            ++rejected;
        }
    }
    EXPECT_GT(subdivided, 100u);
    std::cout << subdivided << " shapes subdivided, " << rejected << " rejected\n";
}

}  // namespace
}  // namespace meshtex

namespace meshtex {
namespace {

// Two quads side by side with materials 0 and 1: every child face lies on
// its parent's side of x = 1 and must carry its parent's material, uniform
// and adaptive (which refines non-quads once first: the triangle strip).
Mesh two_materials() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {2, 1, 0}};
    m.add_face({0, 1, 4, 3});
    m.add_face({1, 2, 5});
    m.add_face({1, 5, 4});
    m.materials.resize(2);
    m.materials[1].name = "right";
    m.face_material = {0, 1, 1};
    return m;
}

void expect_materials_by_side(const Mesh& out) {
    ASSERT_EQ(out.face_material.size(), out.face_count());
    ASSERT_EQ(out.materials.size(), 2u);
    EXPECT_EQ(out.materials[1].name, "right");
    for (size_t f = 0; f < out.face_count(); ++f) {
        double x = 0;
        for (uint32_t c = out.face_begin(f); c < out.face_offsets[f + 1]; ++c) x += out.positions[out.face_vertices[c]].x;
        EXPECT_EQ(out.face_material[f], uint32_t(x / out.face_size(f) > 1)) << "face " << f;
    }
}

TEST(Uniform, ChildFacesInheritTheirParentsMaterial) {
    subdiv::SubdivideOptions options = with_levels(2, subdiv::Scheme::Bilinear);
    expect_materials_by_side(refine(two_materials(), options).mesh);
}

TEST(Uniform, AdaptiveFacetsInheritTheirFacesMaterial) {
    subdiv::SubdivideOptions options;
    options.scheme = subdiv::Scheme::Bilinear;
    options.tolerance = 0.01;
    expect_materials_by_side(refine(two_materials(), options).mesh);
}

// A second UV set refines by the same face-varying rules as the first: a
// copy of set 0 shifted by a constant and with its values numbered in
// reverse (other indices, the same seams) comes out as set 0 shifted, at
// every corner of every level.
TEST(SubdivideUniform, FurtherUvSetsRefineLikeTheFirst) {
    Mesh cube = seamed_quad_cube();
    Channel shifted = cube.uv;
    const size_t n = shifted.value_count();
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k) shifted.values[2 * (n - 1 - i) + k] = cube.uv.values[2 * i + k] + 0.25;
    for (uint32_t& index : shifted.indices) index = uint32_t(n - 1 - index);
    cube.extra_uvs = {shifted};
    for (int levels : {1, 3}) {
        const Mesh out = refine(cube, with_levels(levels)).mesh;
        ASSERT_EQ(out.extra_uvs.size(), 1u);
        EXPECT_EQ(find_mesh_defect(out), "");
        const std::vector<double> set0 = testing::corner_values(out, out.uv);
        const std::vector<double> set1 = testing::corner_values(out, out.extra_uvs[0]);
        ASSERT_EQ(set1.size(), set0.size());
        for (size_t i = 0; i < set0.size(); ++i) EXPECT_NEAR(set1[i], set0[i] + 0.25, 1e-12) << "level " << levels;
        EXPECT_EQ(out.extra_uvs[0].value_count(), out.uv.value_count());
    }
}

// The adaptive tessellation keeps UV set 0 only, and says so.
TEST(SubdivideUniform, ToleranceDropsFurtherUvSetsWithAWarning) {
    Mesh cube = seamed_quad_cube();
    cube.extra_uvs = {cube.uv};
    subdiv::SubdivideOptions options;
    options.tolerance = 0.01;
    Diagnostics diag;
    const Mesh out = subdiv::subdivide(cube, options, "cube.obj", diag).mesh;
    EXPECT_TRUE(out.extra_uvs.empty());
    EXPECT_TRUE(out.uv.present());
    bool warned = false;
    for (const std::string& w : diag.warnings) warned |= w.find("UV sets 1 to 1 dropped") != std::string::npos;
    EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace meshtex
