// Several UV sets (Mesh::extra_uvs): every format that can hold them gives
// each set back at every corner, with its own seams; the others drop them
// with a warning; glTF binds textures to the set their texCoord names.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstring>

namespace meshtex {
namespace {

using testing::corner_values;

// The seamed cube with two more UV sets: a lightmap in which every side is
// a chart of its own (seams on every edge, unlike set 0's cross) and a third
// set that is set 0 shifted by a half, so a mix-up of sets shows. Values
// are multiples of 1/64 (exact in float32 and under glTF's v flip).
Mesh cube_with_uv_sets() {
    Mesh mesh = testing::seamed_triangle_cube();
    Channel lightmap{2, {}, {}};
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t side = uint32_t(f / 2);
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            const Vec3 p = mesh.positions[mesh.face_vertices[c]];
            const uint32_t corner = (p.x > -0.25) + 2 * (p.y > 0.35) + 4 * (p.z > 0.25);   // the cube vertex
            lightmap.indices.push_back(side * 8 + corner);
        }
    }
    for (uint32_t side = 0; side < 6; ++side)
        for (uint32_t corner = 0; corner < 8; ++corner)
            lightmap.values.insert(lightmap.values.end(),
                                   {(side % 3) / 3.0 + (corner % 4) / 64.0, (side / 3) / 2.0 + (corner / 4) / 64.0});
    for (double& v : lightmap.values) v = std::round(v * 64) / 64;
    Channel shifted = mesh.uv;
    for (double& v : shifted.values) v += 0.5;
    mesh.extra_uvs = {lightmap, shifted};
    testing::renumber_first_use(mesh);
    EXPECT_EQ(find_mesh_defect(mesh), "");
    return mesh;
}

Mesh round_trip(const Mesh& mesh, MeshFormat format, Diagnostics& diag, const MeshWriteOptions& options = {}) {
    const std::string bytes = write_mesh(mesh, format, options, diag);
    return read_mesh(bytes, format, {testing::test_file_name(format), {}}, diag);
}

TEST(UvSets, CoreCountsSwapsAndChecksThem) {
    Mesh mesh = cube_with_uv_sets();
    EXPECT_EQ(uv_set_count(mesh), 3u);
    EXPECT_EQ(&uv_set(mesh, 0), &mesh.uv);
    EXPECT_EQ(&uv_set(mesh, 2), &mesh.extra_uvs[1]);
    const std::vector<double> set0 = corner_values(mesh, mesh.uv), set2 = corner_values(mesh, mesh.extra_uvs[1]);
    swap_uv_sets(mesh, 2);
    EXPECT_EQ(corner_values(mesh, mesh.uv), set2);
    EXPECT_EQ(corner_values(mesh, mesh.extra_uvs[1]), set0);
    swap_uv_sets(mesh, 2);
    EXPECT_EQ(corner_values(mesh, mesh.uv), set0);
    swap_uv_sets(mesh, 3);   // a new, empty set 3 swapped in for writing
    EXPECT_FALSE(mesh.uv.present());
    EXPECT_EQ(corner_values(mesh, mesh.extra_uvs[2]), set0);

    Mesh broken = cube_with_uv_sets();
    broken.extra_uvs[0].indices.pop_back();
    EXPECT_NE(find_mesh_defect(broken).find("UV set 1"), std::string::npos) << find_mesh_defect(broken);
    broken = cube_with_uv_sets();
    broken.uv = Channel{2, {}, {}};
    EXPECT_EQ(find_mesh_defect(broken), "extra UV sets without UV set 0");
    Mesh no_uvs = testing::seamed_triangle_cube();
    no_uvs.uv = Channel{2, {}, {}};
    EXPECT_EQ(uv_set_count(no_uvs), 0u);
}

TEST(UvSets, TriangulateCarriesEverySet) {
    Mesh quads = testing::seamed_quad_cube();
    Channel second = quads.uv;
    for (double& v : second.values) v = 1 - v;
    quads.extra_uvs = {second};
    const std::vector<double> before = corner_values(quads, quads.extra_uvs[0]);
    triangulate(quads);
    ASSERT_EQ(quads.extra_uvs.size(), 1u);
    EXPECT_EQ(find_mesh_defect(quads), "");
    // Each quad a, b, c, d became (a, b, c), (a, c, d).
    const std::vector<double> after = corner_values(quads, quads.extra_uvs[0]);
    ASSERT_EQ(after.size(), before.size() / 4 * 6);
    const int fan[6] = {0, 1, 2, 0, 2, 3};
    for (size_t q = 0; q < before.size() / 8; ++q)
        for (int i = 0; i < 6; ++i)
            for (int d = 0; d < 2; ++d) EXPECT_EQ(after[(q * 6 + i) * 2 + d], before[(q * 4 + fan[i]) * 2 + d]);
}

TEST(UvSets, LosslessFormatsKeepEverySetAtEveryCorner) {
    const Mesh mesh = cube_with_uv_sets();
    for (MeshFormat format : {MeshFormat::Ply, MeshFormat::Om}) {
        for (bool ascii : {false, true}) {
            if (ascii && format != MeshFormat::Ply) continue;
            SCOPED_TRACE(mesh_format_name(format) + std::string(ascii ? " ascii" : ""));
            MeshWriteOptions options;
            options.ascii = ascii;
            Diagnostics diag;
            const Mesh back = round_trip(mesh, format, diag, options);
            testing::expect_same_seams(mesh, back);
        }
    }
}

TEST(UvSets, PlyFaceTexcoordsKeepFurtherSetsPerVertex) {
    const Mesh mesh = cube_with_uv_sets();
    MeshWriteOptions options;
    options.ply_face_uvs = true;
    Diagnostics diag;
    testing::expect_same_seams(mesh, round_trip(mesh, MeshFormat::Ply, diag, options));
}

TEST(UvSets, PlyNamesFurtherSetsSnTnAndSplitsOnTheirSeams) {
    const Mesh mesh = cube_with_uv_sets();
    Diagnostics diag;
    const std::string ply = write_mesh(mesh, MeshFormat::Ply, {}, diag);
    const std::string header = ply.substr(0, ply.find("end_header"));
    EXPECT_NE(header.find("property double s\nproperty double t\nproperty double s1\nproperty double t1\n"
                          "property double s2\nproperty double t2\n"),
              std::string::npos)
        << header;
    // The lightmap cuts every side apart: each of the 8 cube vertices is on 3
    // sides, so 24 vertices are written.
    EXPECT_NE(header.find("element vertex 24\n"), std::string::npos) << header;
}

TEST(UvSets, GltfWritesTexcoordNAndReadsThemBack) {
    const Mesh mesh = cube_with_uv_sets();
    for (MeshFormat format : {MeshFormat::Gltf, MeshFormat::Glb}) {
        SCOPED_TRACE(mesh_format_name(format));
        Diagnostics diag;
        const std::string bytes = write_mesh(mesh, format, {}, diag);
        EXPECT_NE(bytes.find("\"TEXCOORD_1\""), std::string::npos);
        EXPECT_NE(bytes.find("\"TEXCOORD_2\""), std::string::npos);
        const Mesh back = read_mesh(bytes, format, {testing::test_file_name(format), {}}, diag);
        testing::expect_same_seams(testing::rounded_to_float(mesh), back);
    }
}

TEST(UvSets, CompressedGltfAndDracoKeepTheSets) {
    const Mesh mesh = cube_with_uv_sets();
    struct Case {
        const char* name;
        MeshFormat format;
        MeshWriteOptions options;
    };
    std::vector<Case> cases(3);
    cases[0] = {"drc", MeshFormat::Drc, {}};
    cases[0].options.draco = {0, 0, 0, 0, 7, true};   // lossless and in order
    cases[1] = {"glb draco", MeshFormat::Glb, {}};
    cases[1].options.draco = {0, 0, 0, 0, 7, true};
    cases[1].options.draco.gltf_extension = true;
    cases[2] = {"glb meshopt", MeshFormat::Glb, {}};
    cases[2].options.meshopt.enabled = true;
    cases[2].options.meshopt.preserve_order = true;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Diagnostics diag;
        const Mesh back = round_trip(mesh, c.format, diag, c.options);
        ASSERT_EQ(back.extra_uvs.size(), 2u);
        ASSERT_EQ(back.corner_count(), mesh.corner_count());
        for (size_t n = 0; n < 2; ++n) {
            const std::vector<double> want = corner_values(mesh, mesh.extra_uvs[n]);
            const std::vector<double> got = corner_values(back, back.extra_uvs[n]);
            ASSERT_EQ(got.size(), want.size());
            for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1.0 / 1024) << "set " << n + 1;
        }
    }
}

TEST(UvSets, FormatsWithOneSetDropTheOthersWithAWarning) {
    const Mesh mesh = cube_with_uv_sets();
    Diagnostics diag;
    const Mesh back = round_trip(mesh, MeshFormat::Obj, diag);
    EXPECT_TRUE(back.extra_uvs.empty());
    EXPECT_EQ(corner_values(back, back.uv), corner_values(mesh, mesh.uv));
    bool warned = false;
    for (const std::string& w : diag.warnings) warned |= w == "obj holds one UV set: UV sets 1 to 2 dropped";
    EXPECT_TRUE(warned) << (diag.warnings.empty() ? "" : diag.warnings[0]);
    EXPECT_FALSE(mesh_format_capabilities(MeshFormat::Obj).uv_sets);
    EXPECT_TRUE(mesh_format_capabilities(MeshFormat::Glb).uv_sets);
}

TEST(UvSets, GltfTexturesKeepTheirTexCoord) {
    Mesh mesh = cube_with_uv_sets();
    Material material;
    material.name = "baked";
    TextureRef lightmap;
    lightmap.image.uri = "lightmap.png";
    lightmap.uv_set = 1;
    material.occlusion_texture = lightmap;
    mesh.materials = {material};
    mesh.face_material.assign(mesh.face_count(), 0);
    Diagnostics diag;
    const std::string gltf = write_mesh(mesh, MeshFormat::Gltf, {}, diag);
    const nlohmann::json doc = nlohmann::json::parse(gltf);
    EXPECT_EQ(doc["materials"][0]["occlusionTexture"]["texCoord"], 1) << doc["materials"].dump();
    for (const std::string& w : diag.warnings) EXPECT_EQ(w.find("moved from TEXCOORD_1"), std::string::npos) << w;
    // A set the mesh lacks falls back to TEXCOORD_0 with a warning.
    mesh.extra_uvs.clear();
    diag = {};
    const nlohmann::json fallback = nlohmann::json::parse(write_mesh(mesh, MeshFormat::Gltf, {}, diag));
    EXPECT_FALSE(fallback["materials"][0]["occlusionTexture"].contains("texCoord"));
    bool warned = false;
    for (const std::string& w : diag.warnings) warned |= w.find("moved from TEXCOORD_1 to TEXCOORD_0") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(UvSets, GltfReaderStopsAtTheFirstMissingSet) {
    Mesh mesh = cube_with_uv_sets();
    Diagnostics diag;
    std::string gltf = write_mesh(mesh, MeshFormat::Gltf, {}, diag);
    // TEXCOORD_1 renamed away: TEXCOORD_2 follows no set 1, so it is not read.
    const size_t at = gltf.find("\"TEXCOORD_1\"");
    ASSERT_NE(at, std::string::npos);
    gltf.replace(at, 12, "\"_LIGHTMAP_1\"");
    diag = {};
    const Mesh back = read_mesh(gltf, MeshFormat::Gltf, {"test.gltf", {}}, diag);
    EXPECT_TRUE(back.extra_uvs.empty());
    bool warned = false;
    for (const std::string& w : diag.warnings) warned |= w.find("TEXCOORD_2") != std::string::npos;
    EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace meshtex
