// An independent subdivider as reference: CGAL's Subdivision_method_3 on
// crease-free closed manifold meshes must give the same points as
// OpenSubdiv through meshtex (CGAL's masks are its own code).
#include <meshtex/adapters/cgal.h>
#include <meshtex/subdiv.h>

#include "fixtures/meshes.h"

#include <CGAL/subdivision_method_3.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace meshtex {
namespace {

// Largest distance from a point of `a` to the nearest point of `b`, both
// ways (the vertex orders of the two libraries differ).
double point_set_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    auto one_way = [](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
        double worst = 0;
        for (Vec3 p : from) {
            double nearest = HUGE_VAL;
            for (Vec3 q : to) nearest = std::min(nearest, length(p - q));
            worst = std::max(worst, nearest);
        }
        return worst;
    };
    return std::max(one_way(a, b), one_way(b, a));
}

std::vector<Vec3> cgal_points(const CgalMesh& sm) {
    std::vector<Vec3> points;
    for (auto v : sm.vertices()) {
        const auto& p = sm.point(v);
        points.push_back({p.x(), p.y(), p.z()});
    }
    return points;
}

Mesh without_attributes(Mesh mesh) {
    mesh.uv = {2, {}, {}};
    mesh.normal = {3, {}, {}};
    return mesh;
}

TEST(SubdivideAgainstCgal, CatmullClarkCubeAgreesToRoundOff) {
    Mesh cube = without_attributes(testing::seamed_quad_cube());
    for (int levels = 1; levels <= 3; ++levels) {
        Diagnostics diag;
        CgalMesh sm = to_cgal(cube, diag);
        CGAL::Subdivision_method_3::CatmullClark_subdivision(sm, CGAL::parameters::number_of_iterations(levels));
        subdiv::SubdivideOptions options;
        options.levels = levels;
        Mesh ours = subdiv::subdivide(cube, options, "cube", diag).mesh;
        ASSERT_EQ(ours.vertex_count(), sm.number_of_vertices());
        EXPECT_LT(point_set_distance(ours.positions, cgal_points(sm)), 1e-12) << "level " << levels;
    }
}

TEST(SubdivideAgainstCgal, LoopOctahedronAgreesToRoundOff) {
    Mesh octahedron;
    octahedron.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const uint32_t faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (auto& f : faces) octahedron.add_face({f[0], f[1], f[2]});
    for (int levels = 1; levels <= 3; ++levels) {
        Diagnostics diag;
        CgalMesh sm = to_cgal(octahedron, diag);
        CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(levels));
        subdiv::SubdivideOptions options;
        options.levels = levels;
        options.scheme = subdiv::Scheme::Loop;
        Mesh ours = subdiv::subdivide(octahedron, options, "octahedron", diag).mesh;
        ASSERT_EQ(ours.vertex_count(), sm.number_of_vertices());
        EXPECT_LT(point_set_distance(ours.positions, cgal_points(sm)), 1e-12) << "level " << levels;
    }
}

}  // namespace
}  // namespace meshtex
