// The material model: glTF's defaults, per-face material invariants, their
// survival through triangulate, image types and bound-texture queries.
#include <meshtex/core.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace meshtex {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

Mesh quad_and_triangle() {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    mesh.add_face({0, 1, 2, 3});
    mesh.add_face({1, 4, 2});
    mesh.materials.resize(2);
    mesh.face_material = {1, 0};
    return mesh;
}

TEST(Material, DefaultsAreGltfs) {
    // glTF 2.0 spec 5.19-5.22: the default material and texture info.
    Material m;
    EXPECT_THAT(m.base_color_factor, ElementsAre(1, 1, 1, 1));
    EXPECT_EQ(m.metallic_factor, 1);
    EXPECT_EQ(m.roughness_factor, 1);
    EXPECT_THAT(m.emissive_factor, ElementsAre(0, 0, 0));
    EXPECT_EQ(m.alpha_mode, AlphaMode::Opaque);
    EXPECT_EQ(m.alpha_cutoff, 0.5);
    EXPECT_FALSE(m.double_sided);
    EXPECT_FALSE(has_textures(m));
    TextureSampler s;
    EXPECT_EQ(int(s.wrap_s), 10497);   // REPEAT
    EXPECT_EQ(int(TextureWrap::ClampToEdge), 33071);
    EXPECT_EQ(int(TextureFilter::LinearMipmapLinear), 9987);
}

TEST(Material, FaceMaterialIndicesAreChecked) {
    Mesh mesh = quad_and_triangle();
    EXPECT_EQ(find_mesh_defect(mesh), "");
    mesh.face_material = {0};
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("1 face material indices for 2 faces"));
    mesh.face_material = {0, 2};
    EXPECT_THAT(find_mesh_defect(mesh), HasSubstr("material index 2 out of range at face 1"));
    mesh.face_material.clear();
    EXPECT_EQ(find_mesh_defect(mesh), "");
}

TEST(Material, TriangulateCarriesTheFaceMaterial) {
    Mesh mesh = quad_and_triangle();
    triangulate(mesh);
    EXPECT_THAT(mesh.face_material, ElementsAre(1, 1, 0));
    EXPECT_EQ(find_mesh_defect(mesh), "");
}

TEST(Material, ImageTypesByMagic) {
    EXPECT_EQ(image_mime_type(std::string_view("\x89PNG\r\n\x1a\n\0\0", 10)), "image/png");
    EXPECT_EQ(image_mime_type("\xFF\xD8\xFF\xE0"), "image/jpeg");
    EXPECT_EQ(image_mime_type("v/0.3"), "");
    EXPECT_EQ(image_mime_type(""), "");
}

TEST(Material, BoundTexturesCountOnlyUsedMaterials) {
    Mesh mesh = quad_and_triangle();
    EXPECT_FALSE(has_bound_textures(mesh));
    mesh.materials[0].normal_texture = TextureRef{{"n.png", "", "image/png"}, {}, 0};
    EXPECT_TRUE(has_bound_textures(mesh));
    mesh.face_material = {1, 1};
    EXPECT_FALSE(has_bound_textures(mesh));
}

}  // namespace
}  // namespace meshtex
