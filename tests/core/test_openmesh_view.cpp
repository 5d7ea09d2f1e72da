// The OpenMesh view: round trips keep corners, seams and creases; faces
// OpenMesh cannot add are kept on duplicated vertices and counted.
#include <meshtex/adapters/openmesh.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace meshtex {
namespace {

// A unit cube of 6 quads with 13 distinct UVs (seams where two faces give a
// vertex different UVs) and one normal per face, so every vertex has three
// normals.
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

std::vector<double> corner_values(const Mesh& m, const Channel& ch) {
    std::vector<double> out;
    for (size_t c = 0; c < m.corner_count(); ++c)
        out.insert(out.end(), ch.value(ch.indices[c]), ch.value(ch.indices[c]) + ch.dimension);
    return out;
}

std::vector<std::tuple<uint32_t, uint32_t, double>> sorted_creases(const Mesh& m) {
    std::vector<std::tuple<uint32_t, uint32_t, double>> out;
    for (const auto& c : m.creases) out.emplace_back(std::min(c.v0, c.v1), std::max(c.v0, c.v1), c.sharpness);
    std::sort(out.begin(), out.end());
    return out;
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
    EXPECT_EQ(back.positions, cube.positions);
    EXPECT_EQ(back.face_offsets, cube.face_offsets);
    EXPECT_EQ(back.face_vertices, cube.face_vertices);
    EXPECT_EQ(corner_values(back, back.uv), corner_values(cube, cube.uv));
    EXPECT_EQ(back.uv.value_count(), 13u);   // seams kept: not one UV per vertex
    EXPECT_EQ(corner_values(back, back.normal), corner_values(cube, cube.normal));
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
