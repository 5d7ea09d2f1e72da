// The CGAL view: round trips keep corners and seams; faces Surface_mesh
// rejects are left out, counted, and the source face map says which is which.
#include <meshtex/adapters/cgal.h>

#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

// A unit cube of 6 quads with 13 distinct UVs (seams where two faces give a
// vertex different UVs) and one normal per face.
Mesh seamed_cube() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const uint32_t faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    const uint32_t uvs[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {3, 8, 5, 4}, {8, 9, 6, 5}, {9, 10, 7, 6}, {11, 12, 4, 7}};
    for (int u = 0; u < 13; ++u) m.uv.values.insert(m.uv.values.end(), {u * 0.0625, 1 - u * 0.03125});
    const double normals[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    for (int f = 0; f < 6; ++f) {
        m.add_face({faces[f][0], faces[f][1], faces[f][2], faces[f][3]});
        m.normal.values.insert(m.normal.values.end(), normals[f], normals[f] + 3);
        for (int k = 0; k < 4; ++k) {
            m.uv.indices.push_back(uvs[f][k]);
            m.normal.indices.push_back(uint32_t(f));
        }
    }
    return m;
}

std::vector<double> corner_values(const Mesh& m, const Channel& ch) {
    std::vector<double> out;
    for (size_t c = 0; c < m.corner_count(); ++c)
        out.insert(out.end(), ch.value(ch.indices[c]), ch.value(ch.indices[c]) + ch.dimension);
    return out;
}

TEST(CgalView, CubeWithSeamsRoundTripsCornerByCorner) {
    Mesh cube = seamed_cube();
    Diagnostics diag;
    CgalMesh sm = to_cgal(cube, diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_EQ(sm.number_of_vertices(), 8u);
    EXPECT_EQ(sm.number_of_faces(), 6u);
    EXPECT_TRUE(CGAL::is_closed(sm));
    Mesh back = from_cgal(sm);
    EXPECT_EQ(find_mesh_defect(back), "");
    EXPECT_EQ(back.positions, cube.positions);
    EXPECT_EQ(back.face_offsets, cube.face_offsets);
    EXPECT_EQ(back.face_vertices, cube.face_vertices);
    EXPECT_EQ(corner_values(back, back.uv), corner_values(cube, cube.uv));
    EXPECT_EQ(back.uv.value_count(), 13u);
    EXPECT_EQ(corner_values(back, back.normal), corner_values(cube, cube.normal));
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
    Mesh m = seamed_cube();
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
