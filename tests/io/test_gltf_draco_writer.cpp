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

}  // namespace
}  // namespace meshtex
