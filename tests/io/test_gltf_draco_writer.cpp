// KHR_draco_mesh_compression written by the glTF writer: the document's
// shape (extension required, accessors counting the points Draco's own
// decoder produces, no bufferView), and the round trip within Draco's
// quantisation bounds.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <draco/compression/decode.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace meshtex {
namespace {

using json = nlohmann::json;

MeshWriteOptions draco_options(bool preserve_order = false) {
    MeshWriteOptions options;
    options.draco.gltf_extension = true;
    options.draco.preserve_order = preserve_order;
    return options;
}

TEST(GltfDracoWriterTest, PrimitiveIsOneDracoMeshThatDracoDecodes) {
    const Mesh mesh = testing::seamed_triangle_cube();
    Diagnostics diag;
    const std::string glb = write_mesh(mesh, MeshFormat::Glb, draco_options(), diag);
    uint32_t json_length, bin_length;
    std::memcpy(&json_length, glb.data() + 12, 4);
    std::memcpy(&bin_length, glb.data() + 20 + json_length, 4);
    const json doc = json::parse(glb.substr(20, json_length));
    const std::string bin = glb.substr(28 + json_length, bin_length);
    EXPECT_EQ(doc["extensionsRequired"], json({"KHR_draco_mesh_compression"}));
    const json& primitive = doc["meshes"][0]["primitives"][0];
    const json& extension = primitive["extensions"]["KHR_draco_mesh_compression"];
    const json& view = doc["bufferViews"][size_t(extension["bufferView"])];
    draco::DecoderBuffer buffer;
    buffer.Init(bin.data() + size_t(view["byteOffset"]), size_t(view["byteLength"]));
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
    const draco::Mesh& draco_mesh = *decoded.value();
    for (auto& [semantic, accessor] : primitive["attributes"].items()) {
        const json& a = doc["accessors"][size_t(accessor)];
        EXPECT_FALSE(a.contains("bufferView")) << semantic;
        EXPECT_EQ(size_t(a["count"]), draco_mesh.num_points()) << semantic;
        EXPECT_NE(draco_mesh.GetAttributeByUniqueId(uint32_t(extension["attributes"][semantic])), nullptr) << semantic;
    }
    EXPECT_EQ(size_t(doc["accessors"][size_t(primitive["indices"])]["count"]), draco_mesh.num_faces() * 3);
    EXPECT_EQ(draco_mesh.num_faces(), mesh.face_count());
}

TEST(GltfDracoWriterTest, RoundTripWithinTheQuantisationBounds) {
    Mesh mesh = testing::seamed_triangle_cube();
    for (Vec3& p : mesh.positions) p = p * 2.0 + Vec3{0.3, -1, 4};
    for (bool preserve : {false, true})
        for (MeshFormat format : {MeshFormat::Glb, MeshFormat::Gltf}) {
            Diagnostics diag;
            const MeshWriteOptions options = draco_options(preserve);
            const std::string bytes = write_mesh(mesh, format, options, diag);
            const Mesh back = read_mesh(bytes, format, {"test", {}}, diag);
            const MeshDifference d = compare_meshes(mesh, back);
            // Draco's grid over the largest bounding-box side, 2 here.
            EXPECT_LE(d.max_position_error, std::sqrt(3.0) / 2 * 2.0 / ((1 << options.draco.position_bits) - 1) + 1e-6);
            EXPECT_LE(d.max_uv_error, std::sqrt(2.0) / 2 / ((1 << options.draco.uv_bits) - 1) + 1e-6);
            EXPECT_LT(d.max_normal_error, 0.03);
            if (preserve) {
                EXPECT_TRUE(d.topology_matches);
            }
            EXPECT_EQ(bytes, write_mesh(mesh, format, options, diag));  // deterministic
        }
}

// A Draco GLB of ours with its one Draco buffer view replaced by `draco`.
std::string glb_with_draco_data(const std::string& glb, std::string draco) {
    uint32_t json_length;
    std::memcpy(&json_length, glb.data() + 12, 4);
    json doc = json::parse(glb.substr(20, json_length));
    EXPECT_EQ(doc["bufferViews"].size(), 1u);
    doc["bufferViews"][0]["byteOffset"] = 0;
    doc["bufferViews"][0]["byteLength"] = draco.size();
    draco.resize((draco.size() + 3) / 4 * 4, '\0');
    doc["buffers"][0]["byteLength"] = draco.size();
    std::string text = doc.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    const uint32_t header[5] = {0x46546C67, 2, uint32_t(12 + 8 + text.size() + 8 + draco.size()),
                                uint32_t(text.size()), 0x4E4F534A};
    const uint32_t bin_header[2] = {uint32_t(draco.size()), 0x004E4942};
    return std::string(reinterpret_cast<const char*>(header), sizeof header) + text +
           std::string(reinterpret_cast<const char*>(bin_header), sizeof bin_header) + draco;
}

// The Draco data of a primitive goes through the same header check and
// decode budget as a .drc file (lib/io/draco_decode.h), located at the
// primitive's extension. The damaged data is issue 21's (see
// test_draco_decode.cpp): box.obj's UV orientation count set to 2^31 - 1.
TEST(GltfDracoWriterTest, DamagedDracoDataIsRefusedWithinTheBudget) {
    Diagnostics diag;
    const std::string glb = write_mesh(testing::seamed_triangle_cube(), MeshFormat::Glb, draco_options(), diag);
    const std::string where = "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression";
    std::string drc = testing::write_bytes(testing::seamed_triangle_cube(), MeshFormat::Drc);
    drc[8] = 5;
    testing::expect_read_error(glb_with_draco_data(glb, drc), MeshFormat::Glb, "Draco: unknown mesh encoding method 5",
                               where);

    std::ifstream in(std::string(MESHTEX_SHARED_DATA) + "/meshes/box.obj", std::ios::binary);
    if (!in) GTEST_SKIP() << MESHTEX_SHARED_DATA "/meshes/box.obj does not exist";
    std::stringstream text;
    text << in.rdbuf();
    std::string box = testing::write_bytes(testing::read_bytes(text.str(), MeshFormat::Obj), MeshFormat::Drc);
    int32_t count;
    std::memcpy(&count, box.data() + 297, 4);
    ASSERT_EQ(count, 42) << "box.drc's layout changed: find the UV orientation count again";
    const int32_t huge = INT32_MAX;
    std::memcpy(box.data() + 297, &huge, 4);
    testing::expect_read_error(glb_with_draco_data(glb, box), MeshFormat::Glb,
                               "Draco: decoding exceeded its budget of 0.5 s of CPU time for Draco data of " +
                                   std::to_string(box.size()) + " bytes: the file is damaged",
                               where);
}

}  // namespace
}  // namespace meshtex
