// The OpenMesh view: round trips keep corners, seams and creases; faces
// OpenMesh cannot add are kept on duplicated vertices and counted.
#include <meshtex/adapters/openmesh.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

using testing::corner_values;
using testing::sorted_creases;

// The shared seamed cube (every vertex has three normals) with two creases
// and a corner.
Mesh seamed_cube() {
    Mesh m = testing::seamed_quad_cube();
    m.creases = {{0, 1, 2.5}, {6, 7, 10}};
    m.corners = {{4, 3}};
    return m;
}

Mesh pentagon() {
    Mesh m;
    for (int i = 0; i < 5; ++i) m.positions.push_back({std::cos(i * 1.2566370614359172), std::sin(i * 1.2566370614359172), 0});
    m.add_face({0, 1, 2, 3, 4});
    return m;
}

TEST(OpenMeshView, CubeWithSeamsRoundTripsCornerByCorner) {
    Mesh cube = seamed_cube();
    Diagnostics diag;
    PolyMesh pm = to_openmesh(cube, diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_EQ(pm.n_vertices(), 8u);
    EXPECT_EQ(pm.n_faces(), 6u);
    EXPECT_EQ(pm.n_edges(), 12u);
    Mesh back = from_openmesh(pm);
    EXPECT_EQ(find_mesh_defect(back), "");
    testing::expect_same_seams(cube, back);
    EXPECT_EQ(back.uv.value_count(), 13u);   // seams kept: not one UV per vertex
    EXPECT_EQ(back.normal.value_count(), 6u);
    EXPECT_EQ(sorted_creases(back), sorted_creases(cube));
    ASSERT_EQ(back.corners.size(), 1u);
    EXPECT_EQ(back.corners[0].vertex, 4u);
    EXPECT_EQ(back.corners[0].sharpness, 3.0);
}

TEST(OpenMeshView, PentagonStaysOneFace) {
    Mesh pent = pentagon();
    Diagnostics diag;
    Mesh back = from_openmesh(to_openmesh(pent, diag));
    EXPECT_EQ(back.positions, pent.positions);
    EXPECT_EQ(back.face_offsets, pent.face_offsets);
    EXPECT_EQ(back.face_vertices, pent.face_vertices);
    EXPECT_FALSE(back.uv.present());
    EXPECT_FALSE(back.normal.present());
}

TEST(OpenMeshView, BowTieVertexIsAcceptedAsIs) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    m.add_face({0, 1, 2});
    m.add_face({0, 3, 4});
    Diagnostics diag;
    PolyMesh pm = to_openmesh(m, diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_EQ(pm.n_vertices(), 5u);
    EXPECT_EQ(from_openmesh(pm).face_vertices, m.face_vertices);
}

TEST(OpenMeshView, NonManifoldFacesGoOnDuplicatedVerticesWithOneWarning) {
    // Three triangles on edge 0-1 (a fin) and one naming vertex 2 twice.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    m.add_face({0, 1, 2});
    m.add_face({1, 0, 3});
    m.add_face({0, 1, 4});   // complex edge
    m.add_face({2, 2, 4});   // repeated vertex
    m.uv.values = {0.25, 0.75};
    m.uv.indices.assign(12, 0);
    Diagnostics diag;
    PolyMesh pm = to_openmesh(m, diag);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("2 non-manifold faces"), std::string::npos) << diag.warnings[0];
    EXPECT_EQ(pm.n_faces(), 4u);
    EXPECT_EQ(pm.n_vertices(), 5u + 3 + 3);
    Mesh back = from_openmesh(pm);
    EXPECT_EQ(find_mesh_defect(back), "");
    ASSERT_EQ(back.face_count(), 4u);
    // Face order and corner positions survive; only the vertex indices change.
    for (size_t c = 0; c < m.corner_count(); ++c)
        EXPECT_EQ(back.positions[back.face_vertices[c]], m.positions[m.face_vertices[c]]) << "corner " << c;
    EXPECT_EQ(std::vector<uint32_t>(back.face_vertices.begin() + 6, back.face_vertices.end()),
              (std::vector<uint32_t>{5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(corner_values(back, back.uv), corner_values(m, m.uv));
}

TEST(OpenMeshView, CreaseOnNoEdgeIsDroppedWithAWarning) {
    Mesh m = pentagon();
    m.creases = {{0, 2, 1.0}, {0, 1, 2.0}};
    Diagnostics diag;
    Mesh back = from_openmesh(to_openmesh(m, diag));
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("1 creases"), std::string::npos);
    ASSERT_EQ(back.creases.size(), 1u);
    EXPECT_EQ(back.creases[0].sharpness, 2.0);
}

TEST(OpenMeshView, MessagesAreCapturedAndStreamsRestored) {
    std::string text;
    {
        OpenMeshMessages messages;
        ::omerr() << "first problem" << std::endl;
        ::omlog() << "a note\n";
        text = messages.text();
    }
    EXPECT_EQ(text, "first problem; a note");
}

}  // namespace
}  // namespace meshtex
