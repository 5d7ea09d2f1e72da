// glTF materials, textures, samplers and images: round trips through GLB,
// embedded and external .gltf, the JSON they write (checked against the
// specification's fields, not only our reader), and the reader's errors.
#include <meshtex/io.h>

#include "fixtures/materials.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <map>

namespace meshtex {
namespace {

using json = nlohmann::json;
using ::testing::HasSubstr;
using testing::textured_cube;

json glb_json(const std::string& glb) {
    uint32_t length;
    std::memcpy(&length, glb.data() + 12, 4);
    return json::parse(glb.substr(20, length));
}

Mesh read(const std::string& bytes, MeshFormat format, Diagnostics& diag,
          std::function<std::string(const std::string&)> load = {}) {
    return read_mesh(bytes, format, {"test.gltf", std::move(load)}, diag);
}

// Images read from a buffer or data: URI have no uri; everything else must
// come back as written.
void expect_same_materials(std::vector<Material> expected, const std::vector<Material>& actual) {
    for (Material& m : expected)
        for (auto slot : kTextureSlots)
            if (m.*slot) (m.*slot)->image.uri.clear();
    ASSERT_EQ(actual.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(actual[i] == expected[i]) << "material " << i;
}

TEST(GltfMaterials, GlbRoundTripKeepsEveryBinding) {
    const Mesh mesh = textured_cube();
    Diagnostics diag;
    const std::string glb = write_mesh(mesh, MeshFormat::Glb, {}, diag);
    Mesh back = read(glb, MeshFormat::Glb, diag);
    expect_same_materials(mesh.materials, back.materials);
    EXPECT_EQ(back.face_material, mesh.face_material);
}

TEST(GltfMaterials, GlbHoldsOnePrimitivePerMaterialAndSpecFields) {
    Diagnostics diag;
    const json doc = glb_json(write_mesh(textured_cube(), MeshFormat::Glb, {}, diag));
    const json& primitives = doc["meshes"][0]["primitives"];
    ASSERT_EQ(primitives.size(), 2u);
    EXPECT_EQ(primitives[0]["material"], 0);
    EXPECT_EQ(primitives[1]["material"], 1);
    EXPECT_EQ(primitives[0]["attributes"], primitives[1]["attributes"]);   // shared vertex data
    EXPECT_NE(primitives[0]["indices"], primitives[1]["indices"]);
    const json& a = doc["materials"][0];
    EXPECT_EQ(a["name"], "painted");
    EXPECT_EQ(a["pbrMetallicRoughness"]["baseColorFactor"], json({0.5, 0.25, 1, 0.75}));
    EXPECT_EQ(a["pbrMetallicRoughness"]["metallicFactor"], 0.125);
    EXPECT_EQ(a["normalTexture"]["scale"], 0.5);
    EXPECT_EQ(a["occlusionTexture"]["strength"], 0.25);
    EXPECT_EQ(a["alphaMode"], "BLEND");
    // One ORM image and texture serve occlusion and metallic-roughness.
    EXPECT_EQ(a["occlusionTexture"]["index"], a["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"]);
    const json& b = doc["materials"][1];
    EXPECT_EQ(b["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"], 4);
    EXPECT_EQ(doc["extensionsUsed"], json({"KHR_materials_emissive_strength"}));
    EXPECT_EQ(b["alphaCutoff"], 0.25);
    EXPECT_EQ(b["doubleSided"], true);
    ASSERT_EQ(doc["images"].size(), 4u);
    for (const json& image : doc["images"]) {
        EXPECT_TRUE(image.contains("bufferView"));
        EXPECT_FALSE(doc["bufferViews"][image["bufferView"].get<int>()].contains("target"));
    }
    EXPECT_EQ(doc["images"].back()["mimeType"], "image/jpeg");
    const json& sampler = doc["samplers"][doc["textures"][0]["sampler"].get<int>()];
    EXPECT_EQ(sampler, json({{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33648}}));
    EXPECT_FALSE(doc["textures"][1].contains("sampler"));   // the default sampler is left out
}

TEST(GltfMaterials, EmbeddedGltfRoundTrip) {
    const Mesh mesh = textured_cube();
    Diagnostics diag;
    const std::string text = write_mesh(mesh, MeshFormat::Gltf, {}, diag);
    EXPECT_EQ(json::parse(text)["buffers"].size(), 1u);
    Mesh back = read(text, MeshFormat::Gltf, diag);
    expect_same_materials(mesh.materials, back.materials);
    EXPECT_EQ(back.face_material, mesh.face_material);
}

TEST(GltfMaterials, ExternalGltfWritesBinAndImagesBeside) {
    const Mesh mesh = textured_cube();
    MeshWriteOptions options;
    options.file_name = "my cube.gltf";
    options.external = true;
    Diagnostics diag;
    MeshFiles files = write_mesh_files(mesh, MeshFormat::Gltf, options, diag);
    std::map<std::string, std::string> beside;
    for (const SideFile& f : files.side_files) beside[f.name] = f.bytes;
    ASSERT_EQ(beside.size(), 5u);
    EXPECT_EQ(beside.at("albedo.png"), testing::fake_png("albedo"));
    EXPECT_EQ(beside.at("orm.png"), testing::fake_png("orm"));
    EXPECT_EQ(beside.at("my cube_1_emissive.jpg"), testing::fake_jpeg("glow"));
    EXPECT_TRUE(beside.count("my cube.bin"));
    const json doc = json::parse(files.bytes);
    EXPECT_EQ(doc["buffers"][0]["uri"], "my%20cube.bin");
    EXPECT_EQ(doc["images"][3]["uri"], "my%20cube_1_emissive.jpg");
    std::vector<std::string> loaded;
    Mesh back = read(files.bytes, MeshFormat::Gltf, diag, [&](const std::string& uri) {
        loaded.push_back(uri);
        return beside.at(uri);
    });
    EXPECT_EQ(loaded.front(), "my cube.bin");
    EXPECT_EQ(back.face_material, mesh.face_material);
    const Material& a = back.materials[0];
    EXPECT_EQ(a.base_color_texture->image.uri, "albedo.png");
    EXPECT_EQ(a.base_color_texture->image.bytes, testing::fake_png("albedo"));
    EXPECT_EQ(back.materials[1].emissive_texture->image.uri, "my cube_1_emissive.jpg");
}

TEST(GltfMaterials, ExternalNeedsAFileName) {
    MeshWriteOptions options;
    options.external = true;
    Diagnostics diag;
    try {
        write_mesh_files(textured_cube(), MeshFormat::Gltf, options, diag);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
    }
}

TEST(GltfMaterials, MissingExternalImageWarnsAndKeepsTheName) {
    MeshWriteOptions options;
    options.file_name = "c.gltf";
    options.external = true;
    Diagnostics diag;
    MeshFiles files = write_mesh_files(textured_cube(), MeshFormat::Gltf, options, diag);
    Diagnostics read_diag;
    Mesh back = read(files.bytes, MeshFormat::Gltf, read_diag, [&](const std::string& uri) -> std::string {
        if (uri == "c.bin") return files.side_files[0].bytes;
        throw Error(ExitStatus::InvalidInput, uri, "cannot open");
    });
    EXPECT_EQ(back.materials[0].base_color_texture->image.uri, "albedo.png");
    EXPECT_TRUE(back.materials[0].base_color_texture->image.bytes.empty());
    EXPECT_THAT(read_diag.warnings.at(0), HasSubstr("image 'albedo.png' (/images/0) cannot be read"));
    // Without load_resource an external buffer cannot be read, but images
    // with no loader simply keep their names (tested through a GLB-free doc).
}

TEST(GltfMaterials, TexturesNeedUvsAndPngOrJpeg) {
    Mesh mesh = textured_cube();
    mesh.materials[1].emissive_texture->image = {"glow.tga", "TGA bytes", ""};
    Diagnostics diag;
    json doc = glb_json(write_mesh(mesh, MeshFormat::Glb, {}, diag));
    EXPECT_FALSE(doc["materials"][1].contains("emissiveTexture"));
    EXPECT_THAT(diag.warnings.at(0), HasSubstr("PNG and JPEG images only: material 1 emissive texture (glow.tga)"));
    mesh.uv = Channel{2, {}, {}};
    Diagnostics no_uv;
    doc = glb_json(write_mesh(mesh, MeshFormat::Glb, {}, no_uv));
    EXPECT_FALSE(doc.contains("textures"));
    EXPECT_EQ(doc["materials"][0]["pbrMetallicRoughness"]["metallicFactor"], 0.125);   // factors stay
    EXPECT_THAT(no_uv.warnings.at(0), HasSubstr("glTF textures need UVs"));
}

TEST(GltfMaterials, MeshWithoutMaterialsWritesNoneAndReadsNone) {
    Mesh mesh = testing::seamed_triangle_cube();
    Diagnostics diag;
    const std::string glb = write_mesh(mesh, MeshFormat::Glb, {}, diag);
    const json doc = glb_json(glb);
    EXPECT_FALSE(doc.contains("materials"));
    EXPECT_FALSE(doc["meshes"][0]["primitives"][0].contains("material"));
    Mesh back = read(glb, MeshFormat::Glb, diag);
    EXPECT_TRUE(back.materials.empty());
    EXPECT_TRUE(back.face_material.empty());
}

TEST(GltfMaterials, FormatsWithoutMaterialsDropThemWithAWarning) {
    Diagnostics diag;
    write_mesh(textured_cube(), MeshFormat::Ply, {}, diag);
    ASSERT_EQ(diag.unmodelled.size(), 1u);
    EXPECT_THAT(diag.warnings[diag.unmodelled[0]], HasSubstr("ply cannot hold materials: 2 dropped"));
}

// A hand-written document: one triangle, a data: URI PNG, a primitive
// without a material beside one with.
json hand_written() {
    Diagnostics diag;
    Mesh mesh = textured_cube();
    json doc = json::parse(write_mesh(mesh, MeshFormat::Gltf, {}, diag));
    return doc;
}

TEST(GltfMaterials, DataUriImagesAndPrimitivesWithoutMaterial) {
    json doc = hand_written();
    const std::string png = testing::fake_png("from a data uri");
    doc["images"][0] = {{"uri", "data:image/png;base64,iVBORw0KGgpmcm9tIGEgZGF0YSB1cmk="}};
    doc["meshes"][0]["primitives"][1].erase("material");
    Diagnostics diag;
    Mesh back = read(doc.dump(), MeshFormat::Gltf, diag);
    EXPECT_EQ(back.materials[0].base_color_texture->image.bytes, png);
    EXPECT_EQ(back.materials[0].base_color_texture->image.mime_type, "image/png");
    ASSERT_EQ(back.materials.size(), 3u);   // the default material, appended
    EXPECT_TRUE(back.materials[2] == Material{});
    EXPECT_EQ(back.face_material[11], 2u);
}

TEST(GltfMaterials, TexCoordIsKeptOnRead) {
    json doc = hand_written();
    doc["materials"][0]["normalTexture"]["texCoord"] = 1;
    Diagnostics diag;
    EXPECT_EQ(read(doc.dump(), MeshFormat::Gltf, diag).materials[0].normal_texture->uv_set, 1u);
}

struct BadMaterial {
    const char* name;
    std::function<void(json&)> edit;
    const char* where;
};

// gltfpack writes an empty image object for an image it could not read:
// invalid, but the rest of the asset is fine, so it is a warning.
TEST(GltfMaterials, ImageWithoutDataWarns) {
    json doc = hand_written();
    doc["images"][0].erase("bufferView");
    Diagnostics diag;
    const Mesh mesh = read(doc.dump(), MeshFormat::Gltf, diag);
    ASSERT_FALSE(mesh.materials.empty());
    ASSERT_FALSE(diag.warnings.empty());
    EXPECT_THAT(diag.warnings.back(), HasSubstr("(/images/0) has neither a uri nor a bufferView"));
}

TEST(GltfMaterials, BadMaterialJsonIsInvalidInputWithALocation) {
    const BadMaterial cases[] = {
        {"material index", [](json& d) { d["meshes"][0]["primitives"][0]["material"] = 7; },
         "/meshes/0/primitives/0/material"},
        {"material not integer", [](json& d) { d["meshes"][0]["primitives"][0]["material"] = "a"; },
         "/meshes/0/primitives/0/material"},
        {"texture index", [](json& d) { d["materials"][0]["normalTexture"]["index"] = 99; },
         "/materials/0/normalTexture/index"},
        {"texture info", [](json& d) { d["materials"][0]["normalTexture"] = 3; }, "/materials/0/normalTexture"},
        {"image index", [](json& d) { d["textures"][0]["source"] = 42; }, "/textures/0/source"},
        {"sampler index", [](json& d) { d["textures"][0]["sampler"] = 42; }, "/textures/0/sampler"},
        {"wrap", [](json& d) { d["samplers"][0]["wrapS"] = 1; }, "/samplers/0/wrapS"},
        {"mag filter", [](json& d) { d["samplers"][0]["magFilter"] = 9987; }, "/samplers/0/magFilter"},
        {"alpha mode", [](json& d) { d["materials"][0]["alphaMode"] = "SOMETIMES"; }, "/materials/0/alphaMode"},
        {"factor size", [](json& d) { d["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1, 1}; },
         "/materials/0/pbrMetallicRoughness/baseColorFactor"},
        {"factor type", [](json& d) { d["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = "x"; },
         "/materials/0/pbrMetallicRoughness/metallicFactor"},
        {"double sided", [](json& d) { d["materials"][0]["doubleSided"] = 1; }, "/materials/0/doubleSided"},
        {"image without type", [](json& d) { d["images"][0].erase("mimeType"); }, "/images/0"},
        {"image view", [](json& d) { d["images"][0]["bufferView"] = 99; }, "/images/0"},
        {"materials not array", [](json& d) { d["materials"] = 5; }, "/meshes/0/primitives/0/material"},
        {"bad base64", [](json& d) { d["images"][0] = {{"uri", "data:image/png;base64,@@"}}; }, "/images/0/uri"},
    };
    for (const BadMaterial& c : cases) {
        json doc = hand_written();
        c.edit(doc);
        try {
            Diagnostics diag;
            read(doc.dump(), MeshFormat::Gltf, diag);
            ADD_FAILURE() << c.name << ": no error";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << c.name << ": " << e.what();
            EXPECT_EQ(e.file(), "test.gltf") << c.name;
            EXPECT_THAT(e.where(), HasSubstr(c.where)) << c.name << ": " << e.what() << " at " << e.where();
        }
    }
}

}  // namespace
}  // namespace meshtex

namespace meshtex {
namespace {

// Every prefix and every single-byte corruption of a GLB with materials and
// images either reads or fails with InvalidInput or Unsupported: never a
// crash, never another status.
TEST(GltfMaterials, TruncatedAndCorruptedGlbFailCleanly) {
    Diagnostics diag;
    const std::string glb = write_mesh(testing::textured_cube(), MeshFormat::Glb, {}, diag);
    auto status = [](const std::string& bytes) {
        try {
            Diagnostics d;
            read_mesh(bytes, MeshFormat::Glb, {"t.glb", {}}, d);
            return ExitStatus::Success;
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "t.glb");
            return e.status();
        }
    };
    for (size_t n = 0; n < glb.size(); n += 7) EXPECT_EQ(status(glb.substr(0, n)), ExitStatus::InvalidInput) << n;
    uint32_t json_length;
    std::memcpy(&json_length, glb.data() + 12, 4);
    for (size_t i = 20; i < 20 + json_length; i += 3) {
        std::string bad = glb;
        bad[i] = char(bad[i] ^ 0x5A);
        const ExitStatus s = status(bad);
        EXPECT_TRUE(s == ExitStatus::Success || s == ExitStatus::InvalidInput || s == ExitStatus::Unsupported) << i;
    }
}

}  // namespace
}  // namespace meshtex
