// Mesh invariants (find_mesh_defect), triangulate, bounding_box, add_face.
#include <meshtex/core.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace meshtex {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

// Two faces over four vertices, with a UV per corner.
Mesh make_valid_mesh() {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({0, 2, 3});
    mesh.uv.values = {0, 0, 1, 0, 1, 1, 0, 1};
    mesh.uv.indices = {0, 1, 2, 0, 2, 3};
    mesh.creases = {{0, 2, 1.5}};
    mesh.corners = {{1, 10}};
    return mesh;
}

TEST(MeshAddFace, AppendsCornersAndAnOffset) {
    Mesh mesh;
    mesh.add_face({4, 5, 6});
    mesh.add_face({1, 2, 3, 0});
    EXPECT_THAT(mesh.face_vertices, ElementsAre(4, 5, 6, 1, 2, 3, 0));
    EXPECT_THAT(mesh.face_offsets, ElementsAre(0, 3, 7));
    EXPECT_EQ(mesh.face_count(), 2u);
    EXPECT_EQ(mesh.face_size(1), 4u);
    EXPECT_EQ(mesh.face_begin(1), 3u);
    EXPECT_FALSE(mesh.is_triangle_mesh());
}

TEST(MeshAddFace, TriangleMeshIsRecognised) {
    EXPECT_TRUE(make_valid_mesh().is_triangle_mesh());
    EXPECT_TRUE(Mesh{}.is_triangle_mesh());
}

TEST(FindMeshDefect, ValidMeshHasNone) {
    EXPECT_EQ(find_mesh_defect(make_valid_mesh()), "");
    EXPECT_EQ(find_mesh_defect(Mesh{}), "");
}

TEST(FindMeshDefect, BrokenOffsets) {
    Mesh mesh = make_valid_mesh();
    mesh.face_offsets[0] = 1;
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("start at 0"));
    mesh = make_valid_mesh();
    mesh.face_offsets.back() = 5;
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("corner count"));
    mesh = make_valid_mesh();
    mesh.face_offsets.clear();
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("start at 0"));
}

TEST(FindMeshDefect, FaceOfTwoCornersNamesTheFace) {
    Mesh mesh = make_valid_mesh();
    mesh.face_offsets[1] = 4;   // faces of 4 and 2 corners
    EXPECT_EQ(find_mesh_defect(mesh), "face 1 has fewer than 3 corners");
}

TEST(FindMeshDefect, VertexIndexOutOfRangeNamesTheCorner) {
    Mesh mesh = make_valid_mesh();
    mesh.face_vertices[4] = 4;
    EXPECT_EQ(find_mesh_defect(mesh), "vertex index 4 out of range at corner 4");
}

TEST(FindMeshDefect, NonFinitePosition) {
    Mesh mesh = make_valid_mesh();
    mesh.positions[2].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(find_mesh_defect(mesh), "non-finite position at vertex 2");
    mesh.positions[2].y = HUGE_VAL;
    EXPECT_EQ(find_mesh_defect(mesh), "non-finite position at vertex 2");
}

TEST(FindMeshDefect, ChannelDefects) {
    Mesh mesh = make_valid_mesh();
    mesh.uv.indices.pop_back();
    EXPECT_EQ(find_mesh_defect(mesh), "uv has 5 corner indices for 6 corners");

    mesh = make_valid_mesh();
    mesh.uv.indices[3] = 4;
    EXPECT_EQ(find_mesh_defect(mesh), "uv index 4 out of range at corner 3");

    mesh = make_valid_mesh();
    mesh.uv.values.push_back(0.5);
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("multiple of dimension 2"));

    mesh = make_valid_mesh();
    mesh.uv.values[5] = -HUGE_VAL;
    EXPECT_EQ(find_mesh_defect(mesh), "non-finite uv value 2");

    mesh = make_valid_mesh();
    mesh.normal.values = {0, 0, 1};
    mesh.normal.indices = {0, 0, 0, 0, 0, 1};
    EXPECT_EQ(find_mesh_defect(mesh), "normal index 1 out of range at corner 5");
}

TEST(FindMeshDefect, AbsentChannelValuesAreNotChecked) {
    Mesh mesh = make_valid_mesh();
    mesh.tangent.values = {std::numeric_limits<double>::quiet_NaN()};
    EXPECT_EQ(find_mesh_defect(mesh), "");
}

TEST(FindMeshDefect, CreasesAndCorners) {
    Mesh mesh = make_valid_mesh();
    mesh.creases[0].v1 = 4;
    EXPECT_EQ(find_mesh_defect(mesh), "invalid crease 0 4");
    mesh = make_valid_mesh();
    mesh.creases[0].sharpness = -1;
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("invalid crease"));
    mesh.creases[0].sharpness = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("invalid crease"));
    mesh = make_valid_mesh();
    mesh.corners[0].vertex = 9;
    EXPECT_EQ(find_mesh_defect(mesh), "invalid vertex corner 9");
    mesh = make_valid_mesh();
    mesh.corners[0].sharpness = -0.5;
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("invalid vertex corner"));
}

TEST(Triangulate, SplitsPolygonsIntoFansInFaceOrder) {
    Mesh mesh;
    mesh.positions.resize(9);
    mesh.add_face({0, 1, 2, 3});      // quad: 2 triangles
    mesh.add_face({4, 5, 6});         // triangle: kept
    mesh.add_face({0, 4, 5, 7, 8});   // pentagon: 3 triangles
    // UV index = 10 * face + corner in face, so every carried index is traceable.
    mesh.uv.values.assign(2 * 25, 0.0);
    mesh.uv.indices = {0, 1, 2, 3, 10, 11, 12, 20, 21, 22, 23, 24};
    mesh.normal.values = {0, 0, 1};
    mesh.normal.indices.assign(12, 0);

    EXPECT_EQ(triangulate(mesh), 2u);
    EXPECT_THAT(mesh.face_offsets, ElementsAre(0, 3, 6, 9, 12, 15, 18));
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 0, 2, 3, 4, 5, 6, 0, 4, 5, 0, 5, 7, 0, 7, 8));
    EXPECT_THAT(mesh.uv.indices, ElementsAre(0, 1, 2, 0, 2, 3, 10, 11, 12, 20, 21, 22, 20, 22, 23, 20, 23, 24));
    EXPECT_EQ(mesh.normal.indices.size(), 18u);
    EXPECT_FALSE(mesh.tangent.present());
    EXPECT_TRUE(mesh.is_triangle_mesh());
    EXPECT_EQ(find_mesh_defect(mesh), "");
}

TEST(Triangulate, TriangleMeshIsUntouched) {
    Mesh mesh = make_valid_mesh();
    EXPECT_EQ(triangulate(mesh), 0u);
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 0, 2, 3));
    EXPECT_THAT(mesh.uv.indices, ElementsAre(0, 1, 2, 0, 2, 3));
}

TEST(BoundingBox, EmptyPointSetIsEmpty) {
    Box3 box = bounding_box(std::vector<Vec3>{});
    EXPECT_TRUE(box.empty());
}

TEST(BoundingBox, CoversEveryPoint) {
    Box3 box = bounding_box({{1, -2, 3}, {-4, 5, 0.5}, {0, 0, 7}});
    EXPECT_FALSE(box.empty());
    EXPECT_EQ(box.min, (Vec3{-4, -2, 0.5}));
    EXPECT_EQ(box.max, (Vec3{1, 5, 7}));
    EXPECT_EQ(box.size(), (Vec3{5, 7, 6.5}));
}

TEST(BoundingBox, SinglePointIsNotEmpty) {
    Box3 box = bounding_box(std::vector<Vec3>{Vec3{2, 3, 4}});
    EXPECT_FALSE(box.empty());
    EXPECT_EQ(box.size(), (Vec3{0, 0, 0}));
}

TEST(BoundingBox, DiagonalLengthWithoutOverflow) {
    EXPECT_EQ(diagonal_length(bounding_box({{0, 0, 0}, {3, 4, 12}})), 13);
    // Squares overflow near 1e200, the length does not.
    const double d = diagonal_length(bounding_box({{0, 0, 0}, {3e200, 4e200, 12e200}}));
    EXPECT_NEAR(d / 13e200, 1, 1e-15);
    // A side beyond double's range is +inf (libstdc++'s hypot would say NaN).
    EXPECT_EQ(diagonal_length(bounding_box({{-1e308, 0, 0}, {1e308, 1e308, 1}})), HUGE_VAL);
}

}  // namespace
}  // namespace meshtex
