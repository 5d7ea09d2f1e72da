// OBJ materials: mtllib / usemtl read into per-face material indices, the
// .mtl keys mapped to the glTF model, .mtl and images written beside the
// OBJ, glTF -> OBJ + MTL -> glTF keeping every binding, and the errors of
// truncated and garbage .mtl files.
#include <meshtex/io.h>

#include "fixtures/materials.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

namespace meshtex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

using Files = std::map<std::string, std::string>;

// Reads `obj` named dir/model.obj with the files of `files` (paths relative
// to the OBJ) as its resources; a missing one is an Error, as read_file's.
Mesh read_with(const std::string& obj, const Files& files, Diagnostics& diag, std::vector<std::string>* loaded = nullptr) {
    MeshReadOptions options{"dir/model.obj", [&](const std::string& uri) {
                                if (loaded) loaded->push_back(uri);
                                auto it = files.find(uri);
                                if (it == files.end()) throw Error(ExitStatus::InvalidInput, "dir/" + uri, "cannot open");
                                return it->second;
                            }};
    return read_mesh(obj, MeshFormat::Obj, options, diag);
}

const char* kTriangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n";

TEST(Mtl, KeysMapToTheGltfModel) {
    const std::string obj = std::string("mtllib mats/lib.mtl\n") + kTriangles +
                            "f 1/1 2/2 3/3\nusemtl shiny metal\nf 2/2 4/4 3/3\nusemtl plain\nf 1/1 2/2 4/4\n";
    const std::string mtl =
        "# comment\nnewmtl shiny metal\nKd 0.5 0.25 1\nd 0.5\nTr 0.9\nPr 0.25\nNs 900\nPm 0.75\nKe 4 2 1\n"
        "map_Kd -clamp on -o 0.5 0.5 base colour.png\nbump -bm 0.5 ../n.png\nmap_Pr orm.png\nmap_Pm orm.png\n"
        "map_Ke glow.jpg\nmap_ao orm.png\nmap_Ks spec.png\nKa 1 1 1\nillum 2\n"
        "newmtl plain\nKd 0.2\nNs 225\nTr 0.25\nnorm n2.png\n";
    Files files{{"mats/lib.mtl", mtl},
                {"mats/base colour.png", testing::fake_png("base")},
                {"n.png", testing::fake_png("n")},
                {"mats/orm.png", testing::fake_png("orm")},
                {"mats/glow.jpg", testing::fake_jpeg("glow")}};
    Diagnostics diag;
    std::vector<std::string> loaded;
    Mesh mesh = read_with(obj, files, diag, &loaded);
    ASSERT_EQ(mesh.materials.size(), 3u);   // two named, then the default for the first face
    EXPECT_THAT(mesh.face_material, ElementsAre(2, 0, 1));
    const Material& a = mesh.materials[0];
    EXPECT_EQ(a.name, "shiny metal");
    EXPECT_THAT(a.base_color_factor, ElementsAre(0.5, 0.25, 1, 0.5));   // d wins over Tr
    EXPECT_EQ(a.alpha_mode, AlphaMode::Blend);
    EXPECT_EQ(a.roughness_factor, 0.25);                                 // Pr wins over Ns
    EXPECT_EQ(a.metallic_factor, 0.75);
    EXPECT_THAT(a.emissive_factor, ElementsAre(1, 0.5, 0.25));
    EXPECT_EQ(a.emissive_strength, 4);
    ASSERT_TRUE(a.base_color_texture);
    EXPECT_EQ(a.base_color_texture->image.uri, "mats/base colour.png");   // relative to the OBJ
    EXPECT_EQ(a.base_color_texture->image.bytes, testing::fake_png("base"));
    EXPECT_EQ(a.base_color_texture->image.mime_type, "image/png");
    EXPECT_EQ(a.base_color_texture->sampler.wrap_s, TextureWrap::ClampToEdge);
    ASSERT_TRUE(a.normal_texture);
    EXPECT_EQ(a.normal_texture->image.uri, "mats/../n.png");
    EXPECT_EQ(a.normal_scale, 0.5);
    ASSERT_TRUE(a.metallic_roughness_texture && a.occlusion_texture && a.emissive_texture);
    EXPECT_EQ(a.metallic_roughness_texture->image.uri, "mats/orm.png");
    EXPECT_EQ(a.emissive_texture->image.mime_type, "image/jpeg");
    const Material& b = mesh.materials[1];
    EXPECT_THAT(b.base_color_factor, ElementsAre(0.2, 0.2, 0.2, 0.75));   // one Kd value is grey, alpha 1 - Tr
    EXPECT_EQ(b.roughness_factor, 0.5);                                    // 1 - sqrt(225) / 30, Blender's
    EXPECT_EQ(b.normal_texture->image.uri, "mats/n2.png");
    EXPECT_TRUE(b.normal_texture->image.bytes.empty());                    // missing: kept by name
    EXPECT_TRUE(mesh.materials[2] == Material{});
    EXPECT_EQ(loaded.front(), "mats/lib.mtl");
    auto has = [&](const std::string& text) {
        return std::any_of(diag.warnings.begin(), diag.warnings.end(),
                           [&](const std::string& w) { return w.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has("dir/mats/lib.mtl: texture 'mats/n2.png' cannot be read"));
    EXPECT_TRUE(has("1 map_Ks dropped"));
    EXPECT_TRUE(has("1 texture transform option dropped"));
}

TEST(Mtl, MissingLibraryIsAWarning) {
    const std::string obj = std::string("mtllib gone.mtl\n") + kTriangles + "usemtl red\nf 1 2 3\n";
    Diagnostics diag;
    Mesh mesh = read_with(obj, {}, diag);
    EXPECT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "red");
    EXPECT_THAT(diag.warnings.at(0), HasSubstr("material library 'gone.mtl' cannot be read"));
}

TEST(Mtl, WriterPutsMtlAndImagesBesideTheObj) {
    const Mesh mesh = testing::textured_cube();
    MeshWriteOptions options;
    options.file_name = "cube.obj";
    Diagnostics diag;
    MeshFiles files = write_mesh_files(mesh, MeshFormat::Obj, options, diag);
    ASSERT_GE(files.side_files.size(), 1u);
    EXPECT_EQ(files.side_files[0].name, "cube.mtl");
    EXPECT_THAT(files.bytes, HasSubstr("\nmtllib cube.mtl\n"));
    EXPECT_THAT(files.bytes, HasSubstr("\nusemtl painted\nf "));
    EXPECT_THAT(files.bytes, HasSubstr("\nusemtl glowing\nf "));
    const std::string& mtl = files.side_files[0].bytes;
    EXPECT_THAT(mtl, HasSubstr("newmtl painted\nKd 0.5 0.25 1\nd 0.75\n"));
    EXPECT_THAT(mtl, HasSubstr("map_Kd albedo.png\n"));   // -clamp on needs both wraps clamped
    EXPECT_THAT(mtl, HasSubstr("map_Bump -bm 0.5 normal.png\n"));
    EXPECT_THAT(mtl, HasSubstr("map_Pr orm.png\nmap_Pm orm.png\n"));
    EXPECT_THAT(mtl, HasSubstr("Ke 4 2 1\n"));
    EXPECT_THAT(mtl, HasSubstr("map_Ke cube_1_emissive.jpg\n"));
    std::vector<std::string> names;
    for (const SideFile& f : files.side_files) names.push_back(f.name);
    EXPECT_THAT(names, ElementsAre("cube.mtl", "albedo.png", "normal.png", "orm.png", "cube_1_emissive.jpg"));
}

TEST(Mtl, GltfToObjToGltfKeepsEveryBinding) {
    const Mesh original = testing::textured_cube();
    Diagnostics diag;
    const std::string glb = write_mesh(original, MeshFormat::Glb, {}, diag);
    const Mesh from_glb = read_mesh(glb, MeshFormat::Glb, {"a.glb", {}}, diag);
    MeshWriteOptions options;
    options.file_name = "model.obj";
    MeshFiles obj = write_mesh_files(from_glb, MeshFormat::Obj, options, diag);
    Files beside;
    for (const SideFile& f : obj.side_files) beside[f.name] = f.bytes;
    const Mesh from_obj = read_with(obj.bytes, beside, diag);
    const Mesh back = read_mesh(write_mesh(from_obj, MeshFormat::Glb, {}, diag), MeshFormat::Glb, {"b.glb", {}}, diag);
    ASSERT_EQ(back.materials.size(), original.materials.size());
    EXPECT_EQ(back.face_material, original.face_material);
    for (size_t m = 0; m < original.materials.size(); ++m) {
        const Material &want = original.materials[m], &got = back.materials[m];
        EXPECT_EQ(got.name, want.name);
        for (size_t s = 0; s < std::size(kTextureSlots); ++s) {
            const auto &w = want.*kTextureSlots[s], &g = got.*kTextureSlots[s];
            ASSERT_EQ(bool(g), bool(w)) << "material " << m << " " << kTextureSlotNames[s];
            if (w) {
                EXPECT_EQ(g->image.bytes, w->image.bytes) << "material " << m << " " << kTextureSlotNames[s];
            }
        }
        for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(got.base_color_factor[k], want.base_color_factor[k]);
        EXPECT_DOUBLE_EQ(got.metallic_factor, want.metallic_factor);
        EXPECT_DOUBLE_EQ(got.roughness_factor, want.roughness_factor);
        EXPECT_DOUBLE_EQ(got.normal_scale, want.normal_scale);
        for (int k = 0; k < 3; ++k)
            EXPECT_DOUBLE_EQ(got.emissive_factor[k] * got.emissive_strength,
                             want.emissive_factor[k] * want.emissive_strength);
    }
}

TEST(Mtl, StandardOutputKeepsUsemtlNamesOnly) {
    Mesh mesh = testing::seamed_triangle_cube();
    mesh.tangent = Channel{4, {}, {}};   // OBJ cannot hold them (a warning of its own)
    mesh.materials.resize(2);
    mesh.materials[0].name = "a";
    mesh.materials[1].name = "a";   // a duplicate name is made unique
    mesh.face_material.assign(12, 0);
    mesh.face_material[11] = 1;
    Diagnostics diag;
    const std::string obj = write_mesh(mesh, MeshFormat::Obj, {}, diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_THAT(obj, ::testing::Not(HasSubstr("mtllib")));
    EXPECT_THAT(obj, HasSubstr("usemtl a\n"));
    EXPECT_THAT(obj, HasSubstr("usemtl material_1\n"));
    mesh.materials[0].metallic_factor = 0;
    write_mesh(mesh, MeshFormat::Obj, {}, diag);
    EXPECT_THAT(diag.warnings.at(0), HasSubstr("the properties of 2 materials dropped"));
}

TEST(Mtl, TruncatedAndGarbageLibrariesAreErrorsNamingTheMtl) {
    const std::pair<const char*, const char*> cases[] = {
        {"Kd 1 1 1\n", "before any 'newmtl'"},
        {"newmtl\n", "'newmtl' without a name"},
        {"newmtl a\nKd 0.5 0.5", "'Kd' has too few values"},
        {"newmtl a\nKd 0.5 x 1\n", "malformed number"},
        {"newmtl a\nKd 2 0 0\n", "out of range"},
        {"newmtl a\nPm 1.5\n", "outside [0, 1]"},
        {"newmtl a\nd\n", "'d' has too few values"},
        {"newmtl a\nmap_Kd\n", "'map_Kd' without a file name"},
        {"newmtl a\nmap_Kd -bm\n", "'-bm' has too few values"},
        {"newmtl a\nmap_Kd -clamp maybe a.png\n", "-clamp takes on or off"},
        {"newmtl a\nmap_Kd -zz 1 a.png\n", "unknown texture option"},
        {"newmtl a\nKd spectral a.rfl\n", "not supported"},
        {"\x89PNG\r\n\x1a\n\x01\x02\x03", "not an MTL statement"},
        {"newmtl a\n\xff\xfe garbage\n", "not an MTL statement"},
    };
    for (const auto& [mtl, message] : cases) {
        const std::string obj = std::string("mtllib sub/x.mtl\n") + kTriangles + "usemtl a\nf 1 2 3\n";
        try {
            Diagnostics diag;
            read_with(obj, {{"sub/x.mtl", mtl}}, diag);
            ADD_FAILURE() << mtl << ": no error";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << mtl;
            EXPECT_EQ(e.file(), "dir/sub/x.mtl") << mtl;
            EXPECT_THAT(e.what(), HasSubstr(message)) << mtl;
            EXPECT_THAT(e.where(), HasSubstr("line ")) << mtl;
        }
    }
}

TEST(Mtl, EveryPrefixOfALibraryReadsOrFailsCleanly) {
    const std::string mtl = "newmtl a b\nKd 0.5 0.25 1\nd 0.5\nPr 0.25\nmap_Kd -clamp on -bm 2 t.png\nKe 2 1 0\n";
    const std::string obj = std::string("mtllib x.mtl\n") + kTriangles + "usemtl a b\nf 1 2 3\n";
    for (size_t n = 0; n <= mtl.size(); ++n) {
        try {
            Diagnostics diag;
            read_with(obj, {{"x.mtl", mtl.substr(0, n)}}, diag);
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << n;
            EXPECT_EQ(e.file(), "dir/x.mtl") << n;
        }
    }
}

}  // namespace
}  // namespace meshtex
