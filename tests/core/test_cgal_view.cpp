// The CGAL view: round trips keep corners and seams; faces Surface_mesh
// rejects are left out, counted, and the source face map says which is which.
#include <meshtex/adapters/cgal.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

using testing::seamed_quad_cube;

TEST(CgalView, CubeWithSeamsRoundTripsCornerByCorner) {
    Mesh cube = seamed_quad_cube();
    Diagnostics diag;
    CgalMesh sm = to_cgal(cube, diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_EQ(sm.number_of_vertices(), 8u);
    EXPECT_EQ(sm.number_of_faces(), 6u);
    EXPECT_TRUE(CGAL::is_closed(sm));
    Mesh back = from_cgal(sm);
    EXPECT_EQ(find_mesh_defect(back), "");
    testing::expect_same_seams(cube, back);
    EXPECT_EQ(back.uv.value_count(), 13u);
    EXPECT_EQ(back.normal.value_count(), 6u);
}

TEST(CgalView, PentagonStaysOneFace) {
    Mesh pent;
    for (int i = 0; i < 5; ++i) pent.positions.push_back({std::cos(i * 1.25), std::sin(i * 1.25), 0.5});
    pent.add_face({0, 1, 2, 3, 4});
    Diagnostics diag;
    CgalMesh sm = to_cgal(pent, diag);
    EXPECT_EQ(sm.degree(*sm.faces().begin()), 5u);
    Mesh back = from_cgal(sm);
    EXPECT_EQ(back.positions, pent.positions);
    EXPECT_EQ(back.face_vertices, pent.face_vertices);
    EXPECT_FALSE(back.uv.present());
    EXPECT_FALSE(back.normal.present());
}

TEST(CgalView, NonManifoldFacesAreLeftOutAndCounted) {
    // A bow tie at vertex 0 is fine; a third face on edge 0-1 and a face
    // naming vertex 2 twice are not.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {-1, 0, 0}, {-1, 1, 0}};
    m.add_face({0, 1, 2});
    m.add_face({1, 0, 3});
    m.add_face({0, 1, 4});   // complex edge
    m.add_face({0, 5, 6});   // bow tie at vertex 0
    m.add_face({2, 2, 4});   // repeated vertex
    Diagnostics diag;
    CgalMesh sm = to_cgal(m, diag);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("2 non-manifold faces"), std::string::npos) << diag.warnings[0];
    ASSERT_EQ(sm.number_of_faces(), 3u);
    auto [source, found] = sm.property_map<CgalMesh::Face_index, uint32_t>(kCgalSourceFaceMap);
    ASSERT_TRUE(found);
    std::vector<uint32_t> sources;
    for (auto f : sm.faces()) sources.push_back(source[f]);
    EXPECT_EQ(sources, (std::vector<uint32_t>{0, 1, 3}));
    Mesh back = from_cgal(sm);
    EXPECT_EQ(back.positions, m.positions);
    EXPECT_EQ(back.face_vertices, (std::vector<uint32_t>{0, 1, 2, 1, 0, 3, 0, 5, 6}));
}

TEST(CgalView, RemovedElementsAreSkippedAndRenumbered) {
    Mesh m = seamed_quad_cube();
    Diagnostics diag;
    CgalMesh sm = to_cgal(m, diag);
    sm.remove_vertex(sm.add_vertex({9, 9, 9}));
    CGAL::Euler::remove_face(sm.halfedge(*sm.faces().begin()), sm);
    Mesh back = from_cgal(sm);
    EXPECT_EQ(find_mesh_defect(back), "");
    EXPECT_EQ(back.face_count(), 5u);
    EXPECT_EQ(back.vertex_count(), 8u);
}

}  // namespace
}  // namespace meshtex
