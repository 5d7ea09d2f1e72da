// glTF 2.0 (.gltf and .glb) reading and writing through read_mesh / write_mesh.
#include <meshtex/io.h>

#include "fixtures/gltf_builder.h"
#include "fixtures/meshes.h"

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <functional>

namespace meshtex {
namespace {

using json = nlohmann::json;

// ---------------------------------------------------------------------------
// Fixtures

using testing::rounded_to_float;
using testing::seamed_triangle_cube;
using testing::split_glb;

std::string write(const Mesh& mesh, MeshFormat format, Diagnostics* diag_out = nullptr) {
    Diagnostics diag;
    std::string bytes = write_mesh(mesh, format, {}, diag);
    if (diag_out) *diag_out = diag;
    return bytes;
}

Mesh read(const std::string& bytes, Diagnostics* diag_out = nullptr, MeshReadOptions options = {"test.gltf", {}}) {
    Diagnostics diag;
    Mesh mesh = read_mesh(bytes, MeshFormat::Gltf, options, diag);
    if (diag_out) *diag_out = diag;
    return mesh;
}

// The error read() throws, or Error(Success) if it reads.
Error read_error(const std::string& bytes, MeshReadOptions options = {"test.gltf", {}}) {
    return testing::read_error(bytes, MeshFormat::Gltf, options);
}

std::string base64(const std::string& bytes) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t n = std::min<size_t>(3, bytes.size() - i), g = 0;
        for (size_t k = 0; k < 3; ++k) g = g << 8 | (k < n ? uint8_t(bytes[i + k]) : 0);
        for (size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[g >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

template <class T>
void append(std::string& bin, std::initializer_list<T> values) {
    for (T v : values) bin.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A hand-built document: one triangle (0,0,0) (1,0,0) (0,1,0) with normals
// +z, UVs and ushort indices, in one buffer; tests edit it to make errors.
struct Doc {
    json root;
    std::string bin;

    Doc() {
        append<float>(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0});  // 0: positions, 36 bytes
        append<float>(bin, {0, 0, 1, 0, 0, 1, 0, 0, 1});  // 36: normals
        append<float>(bin, {0, 0.25f, 1, 0.25f, 0, 1});   // 72: uvs
        append<uint16_t>(bin, {0, 1, 2, 0});              // 96: indices + padding
        root = json::parse(R"({
          "asset": {"version": "2.0"},
          "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3}]}],
          "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}],
          "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 24},
            {"buffer": 0, "byteOffset": 96, "byteLength": 6}]})");
    }

    std::string gltf() const {
        json doc = root;
        doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
        return doc.dump();
    }

    std::string glb() const {
        json doc = root;
        doc["buffers"] = {{{"byteLength", bin.size()}}};
        std::string text = doc.dump();
        text.resize((text.size() + 3) / 4 * 4, ' ');
        std::string out;
        append<uint32_t>(
            out, {0x46546C67, 2, uint32_t(12 + 8 + text.size() + 8 + bin.size()), uint32_t(text.size()), 0x4E4F534A});
        out += text;
        append<uint32_t>(out, {uint32_t(bin.size()), 0x004E4942});
        return out + bin;
    }
};


// ---------------------------------------------------------------------------
// Round trips

TEST(GltfTest, GltfRoundTripKeepsEveryValueAndSeam) {
    const Mesh cube = seamed_triangle_cube();
    const Mesh back = read(write(cube, MeshFormat::Gltf));
    EXPECT_EQ(back.vertex_count(), 8u);
    EXPECT_EQ(back.uv.value_count(), 14u);
    EXPECT_EQ(back.normal.value_count(), 6u);
    EXPECT_EQ(back.tangent.value_count(), 6u);
    testing::expect_same_arrays(rounded_to_float(cube), back);
    EXPECT_TRUE(compare_meshes(cube, back).topology_matches);
}

TEST(GltfTest, GlbRoundTripKeepsEveryValueAndSeam) {
    const Mesh cube = seamed_triangle_cube();
    const std::string glb = write(cube, MeshFormat::Glb);
    Diagnostics diag;
    const Mesh back = read_mesh(glb, MeshFormat::Glb, {"test.glb", {}}, diag);
    testing::expect_same_arrays(rounded_to_float(cube), back);
    EXPECT_TRUE(diag.warnings.empty());
}

TEST(GltfTest, WriterSplitsSeamsIntoGltfVertices) {
    const auto [doc, bin] = split_glb(write(seamed_triangle_cube(), MeshFormat::Glb));
    const json& attributes = doc["meshes"][0]["primitives"][0]["attributes"];
    // 24 distinct (position, uv, normal, tangent) corners: 4 per side.
    EXPECT_EQ(doc["accessors"][attributes["POSITION"].get<int>()]["count"], 24);
    EXPECT_EQ(doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()]["count"], 36);
}

TEST(GltfTest, VIsFlippedOnWriteAndOnRead) {
    Mesh tri;
    tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri.add_face({0, 1, 2});
    tri.uv.values = {0.25, 0.125, 0.5, 0.75, 1, 1};
    tri.uv.indices = {0, 1, 2};
    const auto [doc, bin] = split_glb(write(tri, MeshFormat::Glb));
    const json& accessor = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"].get<int>()];
    const json& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
    float stored[6];
    std::memcpy(stored, bin.data() + view["byteOffset"].get<size_t>(), sizeof stored);
    EXPECT_EQ(std::vector<float>(stored, stored + 6), (std::vector<float>{0.25f, 0.875f, 0.5f, 0.25f, 1, 0}));
    Diagnostics diag;
    EXPECT_EQ(read_mesh(write(tri, MeshFormat::Glb), MeshFormat::Glb, {}, diag).uv.values, tri.uv.values);
}

TEST(GltfTest, ReadsTheHandBuiltTriangle) {
    for (const std::string& bytes : {Doc().gltf(), Doc().glb()}) {
        Diagnostics diag;
        const Mesh mesh = read(bytes, &diag);
        EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
        EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2}));
        EXPECT_EQ(mesh.uv.values, (std::vector<double>{0, 0.75, 1, 0.75, 0, 0}));
        EXPECT_EQ(mesh.normal.values, (std::vector<double>{0, 0, 1}));  // welded: one value
        EXPECT_TRUE(diag.warnings.empty());
    }
}

TEST(GltfTest, NormalizedUnsignedTexcoordsAreRead) {
    Doc d;
    d.bin.resize(96);
    append<uint8_t>(d.bin, {0, 255, 0, 0, 255, 255, 0, 0, 0, 0, 0, 0});  // 96: uvs, stride 4 (2 + padding)
    append<uint16_t>(d.bin, {0, 1, 2, 0});                               // 108: indices
    d.root["bufferViews"][2] = {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 12}, {"byteStride", 4}};
    d.root["bufferViews"][3]["byteOffset"] = 108;
    d.root["accessors"][2] = {
        {"bufferView", 2}, {"componentType", 5121}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}};
    const Mesh mesh = read(d.gltf());
    EXPECT_EQ(mesh.uv.values, (std::vector<double>{0, 0, 1, 0, 0, 1}));
}

TEST(GltfTest, NonIndexedPrimitiveWeldsItsPositions) {
    Doc d;
    // Two triangles sharing an edge, written without indices: 6 vertices.
    d.bin.clear();
    append<float>(d.bin, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    d.root["bufferViews"] = {{{"buffer", 0}, {"byteLength", 72}}};
    d.root["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}}};
    d.root["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}}}};
    const Mesh mesh = read(d.gltf());
    EXPECT_EQ(mesh.vertex_count(), 4u);
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

// ---------------------------------------------------------------------------
// Scenes

TEST(GltfTest, NodeTransformsApplyToPositionsAndNormals) {
    Doc d;
    // Parent rotates 90 degrees about z, child translates by (1, 2, 3) and scales x by 2.
    const double s = std::sqrt(0.5);
    d.root["nodes"] = {{{"children", {1}}, {"rotation", {0, 0, s, s}}},
                       {{"mesh", 0}, {"translation", {1, 2, 3}}, {"scale", {2, 1, 1}}}};
    Diagnostics diag;
    const Mesh mesh = read(d.gltf(), &diag);
    // (x, y, z) -> scale (2x, y, z) -> translate (2x+1, y+2, z+3) -> rotate (-(y+2), 2x+1, z+3)
    const std::vector<Vec3> expected = {{-2, 1, 3}, {-2, 3, 3}, {-3, 1, 3}};
    ASSERT_EQ(mesh.vertex_count(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_LT(length(mesh.positions[i] - expected[i]), 1e-12) << i;
    ASSERT_EQ(mesh.normal.value_count(), 1u);
    EXPECT_LT(length(Vec3{mesh.normal.values[0], mesh.normal.values[1], mesh.normal.values[2] - 1}), 1e-12);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("transforms applied"), std::string::npos);
}

TEST(GltfTest, MatrixTransformAndNonUniformScaleUseInverseTranspose) {
    Doc d;
    // A sheared triangle plane: normals must stay perpendicular to it.
    d.root["nodes"][0]["matrix"] = {1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1};  // columns
    float n[9] = {0.6f, 0, 0.8f, 0.6f, 0, 0.8f, 0.6f, 0, 0.8f};
    std::memcpy(d.bin.data() + 36, n, 36);
    const Mesh mesh = read(d.gltf());
    ASSERT_EQ(mesh.normal.value_count(), 1u);
    const Vec3 normal{mesh.normal.values[0], mesh.normal.values[1], mesh.normal.values[2]};
    EXPECT_NEAR(length(normal), 1, 1e-12);
    // n = (0.6, 0, 0.8) is perpendicular to (0.8, 0, -0.6) and (0, 1, 0); the
    // transformed normal must be perpendicular to their images under M.
    EXPECT_NEAR(dot(normal, Vec3{0.8, 0, -1.8}), 0, 1e-7);
    EXPECT_NEAR(dot(normal, Vec3{1, 1, 0}), 0, 1e-7);
    EXPECT_EQ(mesh.positions[2], (Vec3{1, 1, 0}));
}

TEST(GltfTest, MirroringTransformReversesWinding) {
    Doc d;
    d.root["nodes"][0]["scale"] = {-1, 1, 1};
    const Mesh mesh = read(d.gltf());
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2}));  // welded in corner order
    EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}}));
    EXPECT_EQ(mesh.normal.values, (std::vector<double>{0, 0, 1}));
}

TEST(GltfTest, PrimitivesOfAllInstancesAreMergedWithAWarning) {
    Doc d;
    d.root["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}};
    d.root["scenes"][0]["nodes"] = {0, 1};
    Diagnostics diag;
    const Mesh mesh = read(d.gltf(), &diag);
    EXPECT_EQ(mesh.face_count(), 2u);
    EXPECT_EQ(mesh.vertex_count(), 6u);
    EXPECT_EQ(mesh.positions[3], (Vec3{5, 0, 0}));
    ASSERT_EQ(diag.warnings.size(), 2u);
    EXPECT_NE(diag.warnings[0].find("2 mesh instances merged"), std::string::npos);
}

TEST(GltfTest, WithoutScenesEveryMeshIsReadUntransformed) {
    Doc d;
    d.root.erase("scene");
    d.root.erase("scenes");
    d.root["nodes"][0]["translation"] = {9, 9, 9};
    const Mesh mesh = read(d.gltf());
    EXPECT_EQ(mesh.positions[1], (Vec3{1, 0, 0}));
}

TEST(GltfTest, PrimitivesMissingAChannelDropItWithAWarning) {
    Doc d;
    json second = d.root["meshes"][0]["primitives"][0];
    second["attributes"].erase("TEXCOORD_0");
    d.root["meshes"][0]["primitives"].push_back(second);
    Diagnostics diag;
    const Mesh mesh = read(d.gltf(), &diag);
    EXPECT_FALSE(mesh.uv.present());
    EXPECT_TRUE(mesh.normal.present());
    EXPECT_EQ(mesh.face_count(), 2u);
    EXPECT_EQ(mesh.vertex_count(), 3u);  // the same positions weld across primitives
    EXPECT_TRUE(std::any_of(diag.warnings.begin(), diag.warnings.end(),
                            [](const std::string& w) { return w.find("TEXCOORD_0") != std::string::npos; }));
}

// ---------------------------------------------------------------------------
// Draco-compressed primitives (KHR_draco_mesh_compression)

TEST(GltfTest, ReadsDracoCompressedPrimitive) {
    const Mesh cube = seamed_triangle_cube();
    // glTF semantics inside the Draco data: v pointing down.
    draco::Mesh dm;
    std::vector<uint32_t> point_corner;
    dm.set_num_points(uint32_t(cube.corner_count()));
    draco::GeometryAttribute pos, uv;
    pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
    uv.Init(draco::GeometryAttribute::TEX_COORD, nullptr, 2, draco::DT_FLOAT32, false, 8, 0);
    const int p = dm.AddAttribute(pos, true, uint32_t(cube.corner_count()));
    const int t = dm.AddAttribute(uv, true, uint32_t(cube.corner_count()));
    for (uint32_t c = 0; c < cube.corner_count(); ++c) {
        const Vec3& x = cube.positions[cube.face_vertices[c]];
        const float xyz[3] = {float(x.x), float(x.y), float(x.z)};
        const double* u = cube.uv.value(cube.uv.indices[c]);
        const float st[2] = {float(u[0]), float(1 - u[1])};
        dm.attribute(p)->SetAttributeValue(draco::AttributeValueIndex(c), xyz);
        dm.attribute(t)->SetAttributeValue(draco::AttributeValueIndex(c), st);
    }
    for (uint32_t f = 0; f < cube.face_count(); ++f)
        dm.AddFace({draco::PointIndex(3 * f), draco::PointIndex(3 * f + 1), draco::PointIndex(3 * f + 2)});
    dm.DeduplicateAttributeValues();
    dm.DeduplicatePointIds();
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    draco::EncoderBuffer encoded;
    ASSERT_TRUE(encoder.EncodeMeshToBuffer(dm, &encoded).ok());

    Doc d;
    d.bin.assign(encoded.data(), encoded.size());
    d.bin.resize((d.bin.size() + 3) / 4 * 4, '\0');
    d.root["bufferViews"] = {{{"buffer", 0}, {"byteLength", encoded.size()}}};
    d.root["accessors"] = {{{"componentType", 5126}, {"count", 14}, {"type", "VEC3"}},
                           {{"componentType", 5126}, {"count", 14}, {"type", "VEC2"}},
                           {{"componentType", 5125}, {"count", 36}, {"type", "SCALAR"}}};
    d.root["meshes"][0]["primitives"][0] = {
        {"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
        {"indices", 2},
        {"extensions",
         {{"KHR_draco_mesh_compression",
           {{"bufferView", 0},
            {"attributes",
             {{"POSITION", dm.attribute(p)->unique_id()}, {"TEXCOORD_0", dm.attribute(t)->unique_id()}}}}}}}};
    d.root["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    d.root["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    for (const std::string& bytes : {d.gltf(), d.glb()}) {
        const Mesh back = read(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        EXPECT_EQ(back.face_count(), 12u);
        EXPECT_EQ(back.uv.value_count(), 14u);
        const MeshDifference diff = compare_meshes(cube, back);
        EXPECT_LE(diff.max_position_error, 0.7 / (1 << 14));  // 14-bit positions over the 0.7 extent
        EXPECT_LE(diff.max_uv_error, 1e-7);
    }
    // A wrong attribute id is an error naming the extension.
    d.root["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 77;
    const Error e = read_error(d.gltf());
    EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
    EXPECT_EQ(e.where(), "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression");
}

// ---------------------------------------------------------------------------
// The writer's output

TEST(GltfTest, OutputIsDeterministicAndValid) {
    const Mesh cube = seamed_triangle_cube();
    MeshWriteOptions options;
    options.generator = "meshtex test";
    Diagnostics diag;
    const std::string glb = write_mesh(cube, MeshFormat::Glb, options, diag);
    EXPECT_EQ(glb, write_mesh(cube, MeshFormat::Glb, options, diag));
    EXPECT_EQ(write(cube, MeshFormat::Gltf), write(cube, MeshFormat::Gltf));
    EXPECT_EQ(glb.size() % 4, 0u);
    uint32_t header[5];
    std::memcpy(header, glb.data(), sizeof header);
    EXPECT_EQ(header[0], 0x46546C67u);
    EXPECT_EQ(header[1], 2u);
    EXPECT_EQ(header[2], glb.size());
    EXPECT_EQ(header[3] % 4, 0u);
    const auto [doc, bin] = split_glb(glb);
    EXPECT_EQ(doc["asset"], (json{{"version", "2.0"}, {"generator", "meshtex test"}}));
    EXPECT_EQ(doc["buffers"][0]["byteLength"], bin.size());
    for (const json& view : doc["bufferViews"]) {
        EXPECT_EQ(view["byteOffset"].get<size_t>() % 4, 0u);
        EXPECT_LE(view["byteOffset"].get<size_t>() + view["byteLength"].get<size_t>(), bin.size());
        EXPECT_TRUE(view["target"] == 34962 || view["target"] == 34963);
    }
    const json& position = doc["accessors"][0];
    EXPECT_EQ(position["min"], (json{float(-0.3), 0.0, float(0.1)}));
    EXPECT_EQ(position["max"], (json{float(0.1 * 1 - 0.3), float(0.7 * 1), float(0.3 * 1 + 0.1)}));
    const json& indices = doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()];
    EXPECT_EQ(indices["componentType"], 5123);  // unsigned short below 65535 vertices
}

TEST(GltfTest, LargeMeshesUseUnsignedIntIndices) {
    Mesh strip;
    for (uint32_t i = 0; i < 70000; ++i) strip.positions.push_back({double(i / 2), double(i % 2), 0});
    for (uint32_t i = 0; i + 2 < 70000; ++i) strip.add_face({i, i + 1, i + 2});
    const std::string glb = write(strip, MeshFormat::Glb);
    const auto [doc, bin] = split_glb(glb);
    EXPECT_EQ(doc["accessors"][1]["componentType"], 5125);
    Diagnostics diag;
    const Mesh back = read_mesh(glb, MeshFormat::Glb, {}, diag);
    EXPECT_EQ(back.face_vertices, strip.face_vertices);
}

TEST(GltfTest, NonUnitNormalsAreNormalisedWithAWarning) {
    Mesh tri;
    tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri.add_face({0, 1, 2});
    tri.normal.values = {0, 0, 2};
    tri.normal.indices = {0, 0, 0};
    Diagnostics diag;
    const Mesh back = read(write(tri, MeshFormat::Gltf, &diag));
    EXPECT_EQ(back.normal.values, (std::vector<double>{0, 0, 1}));
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("3 vertex normals/tangents normalised"), std::string::npos);
}

TEST(GltfTest, IsolatedVerticesAreDroppedWithAWarning) {
    Mesh cube = seamed_triangle_cube();
    cube.positions.push_back({5, 5, 5});
    Diagnostics diag;
    EXPECT_EQ(read(write(cube, MeshFormat::Gltf, &diag)).vertex_count(), 8u);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("1 isolated"), std::string::npos);
}

TEST(GltfTest, EmptyMeshWritesAValidDocumentThatReadsAsNoFaces) {
    const std::string gltf = write(Mesh{}, MeshFormat::Gltf);
    EXPECT_EQ(json::parse(gltf)["scenes"], json::parse("[{}]"));
    EXPECT_EQ(read_error(gltf).status(), ExitStatus::InvalidInput);
    EXPECT_EQ(read_error(write(Mesh{}, MeshFormat::Glb)).status(), ExitStatus::InvalidInput);
}

// ---------------------------------------------------------------------------
// External buffers

TEST(GltfTest, ExternalBuffersGoThroughLoadResource) {
    Doc d;
    json doc = d.root;
    doc["buffers"] = {{{"byteLength", d.bin.size()}, {"uri", "my%20mesh.bin"}}};
    EXPECT_EQ(read_error(doc.dump()).status(), ExitStatus::Unsupported);
    std::string requested;
    MeshReadOptions options{"test.gltf", [&](const std::string& uri) {
                                requested = uri;
                                return d.bin;
                            }};
    EXPECT_EQ(read(doc.dump(), nullptr, options).face_count(), 1u);
    EXPECT_EQ(requested, "my mesh.bin");
    doc["buffers"][0]["uri"] = "https://example.com/mesh.bin";
    EXPECT_EQ(read_error(doc.dump(), options).status(), ExitStatus::Unsupported);
}

// ---------------------------------------------------------------------------
// Errors: each names the JSON location

struct BadCase {
    const char* name;
    std::function<void(Doc&)> edit;
    ExitStatus status;
    const char* where;
};

TEST(GltfTest, EveryErrorPathReportsStatusAndLocation) {
    const BadCase cases[] = {
        {"lines", [](Doc& d) { d.root["meshes"][0]["primitives"][0]["mode"] = 1; }, ExitStatus::Unsupported,
         "/meshes/0/primitives/0/mode"},
        {"sparse", [](Doc& d) { d.root["accessors"][0]["sparse"] = json::object(); }, ExitStatus::Unsupported,
         "/accessors/0/sparse"},
        {"no buffer view", [](Doc& d) { d.root["accessors"][1].erase("bufferView"); }, ExitStatus::Unsupported,
         "/accessors/1"},
        {"accessor past view", [](Doc& d) { d.root["accessors"][0]["count"] = 4; }, ExitStatus::InvalidInput,
         "/accessors/0"},
        {"absurd count", [](Doc& d) { d.root["accessors"][2]["count"] = 4000000000000ull; }, ExitStatus::InvalidInput,
         "/accessors/2"},
        {"offset past view", [](Doc& d) { d.root["accessors"][3]["byteOffset"] = 8; }, ExitStatus::InvalidInput,
         "/accessors/3"},
        {"misaligned", [](Doc& d) { d.root["accessors"][0]["byteOffset"] = 1; }, ExitStatus::InvalidInput,
         "/accessors/0/byteOffset"},
        {"view past buffer", [](Doc& d) { d.root["bufferViews"][3]["byteLength"] = 600; }, ExitStatus::InvalidInput,
         "/bufferViews/3"},
        {"bad stride", [](Doc& d) { d.root["bufferViews"][0]["byteStride"] = 6; }, ExitStatus::InvalidInput,
         "/bufferViews/0/byteStride"},
        {"stride below element", [](Doc& d) { d.root["bufferViews"][0]["byteStride"] = 8; }, ExitStatus::InvalidInput,
         "/accessors/0"},
        {"index out of range", [](Doc& d) { d.bin[98] = 9; }, ExitStatus::InvalidInput,
         "/meshes/0/primitives/0/indices"},
        {"missing accessor", [](Doc& d) { d.root["meshes"][0]["primitives"][0]["indices"] = 9; },
         ExitStatus::InvalidInput, "/meshes/0/primitives/0"},
        {"wrong type", [](Doc& d) { d.root["accessors"][1]["type"] = "VEC2"; }, ExitStatus::InvalidInput,
         "/accessors/1/type"},
        {"int positions", [](Doc& d) { d.root["accessors"][0]["componentType"] = 5125; }, ExitStatus::Unsupported,
         "/accessors/0"},
        {"float indices", [](Doc& d) { d.root["accessors"][3]["componentType"] = 5126; }, ExitStatus::InvalidInput,
         "/accessors/3"},
        {"count mismatch", [](Doc& d) { d.root["accessors"][1]["count"] = 2; }, ExitStatus::InvalidInput,
         "/meshes/0/primitives/0/attributes/NORMAL"},
        {"partial triangle", [](Doc& d) { d.root["accessors"][3]["count"] = 2; }, ExitStatus::InvalidInput,
         "/meshes/0/primitives/0"},
        {"negative index", [](Doc& d) { d.root["accessors"][0]["bufferView"] = -1; }, ExitStatus::InvalidInput,
         "/accessors/0/bufferView"},
        {"no position", [](Doc& d) { d.root["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
         ExitStatus::InvalidInput, "/meshes/0/primitives/0/attributes"},
        {"node cycle", [](Doc& d) { d.root["nodes"][0]["children"] = {0}; }, ExitStatus::InvalidInput, "/nodes/0"},
        {"missing scene", [](Doc& d) { d.root["scene"] = 3; }, ExitStatus::InvalidInput, "/scene"},
        {"bad matrix",
         [](Doc& d) {
             d.root["nodes"][0]["matrix"] = {1, 2};
         },
         ExitStatus::InvalidInput, "/nodes/0/matrix"},
        {"required extension", [](Doc& d) { d.root["extensionsRequired"] = {"EXT_mesh_gpu_instancing"}; },
         ExitStatus::Unsupported, "/extensionsRequired"},
        {"version 1", [](Doc& d) { d.root["asset"]["version"] = "1.0"; }, ExitStatus::Unsupported, "/asset/version"},
        {"no asset", [](Doc& d) { d.root.erase("asset"); }, ExitStatus::InvalidInput, "/asset"},
    };
    for (const BadCase& c : cases) {
        Doc d;
        c.edit(d);
        for (const std::string& bytes : {d.gltf(), d.glb()}) {
            const Error e = read_error(bytes);
            EXPECT_EQ(e.status(), c.status) << c.name << ": " << e.what();
            EXPECT_EQ(e.where(), c.where) << c.name << ": " << e.what();
            EXPECT_EQ(e.file(), "test.gltf") << c.name;
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << c.name;
        }
    }
}

TEST(GltfTest, ModeErrorNamesTheMode) {
    Doc d;
    d.root["meshes"][0]["primitives"][0]["mode"] = 5;
    EXPECT_NE(std::string(read_error(d.gltf()).what()).find("TRIANGLE_STRIP"), std::string::npos);
}

TEST(GltfTest, BadDataUrisAreErrors) {
    Doc d;
    json doc = d.root;
    doc["buffers"] = {{{"byteLength", 4}, {"uri", "data:application/octet-stream;base64,AAA*"}}};
    EXPECT_EQ(read_error(doc.dump()).where(), "/buffers/0/uri");
    doc["buffers"][0]["uri"] = "data:application/octet-stream,plain";
    EXPECT_EQ(read_error(doc.dump()).status(), ExitStatus::Unsupported);
    doc["buffers"][0]["uri"] = "data:,";
    EXPECT_EQ(read_error(doc.dump()).status(), ExitStatus::Unsupported);
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA";  // 3 bytes, byteLength 4
    EXPECT_EQ(read_error(doc.dump()).where(), "/buffers/0");
}

TEST(GltfTest, GlbContainerErrors) {
    const std::string good = Doc().glb();
    auto with_u32 = [&](size_t offset, uint32_t value) {
        std::string bytes = good;
        std::memcpy(bytes.data() + offset, &value, 4);
        return bytes;
    };
    EXPECT_EQ(read_error(with_u32(8, uint32_t(good.size() + 4))).where(), "byte 8");  // total length
    EXPECT_EQ(read_error(with_u32(8, uint32_t(good.size() - 4))).where(), "byte 8");
    EXPECT_EQ(read_error(with_u32(4, 1)).status(), ExitStatus::Unsupported);  // version 1
    EXPECT_EQ(read_error(with_u32(12, 0x7FFFFFF0)).where(), "byte 12");       // JSON chunk too long
    EXPECT_EQ(read_error(with_u32(12, 5)).where(), "byte 12");                // not aligned
    EXPECT_EQ(read_error(with_u32(16, 0x12345678)).where(), "byte 16");       // not JSON
    std::string extra = good + std::string(4, '\0');
    const uint32_t extra_size = uint32_t(extra.size());
    std::memcpy(extra.data() + 8, &extra_size, 4);
    EXPECT_EQ(read_error(extra).where(), fmt::format("byte {}", good.size()));  // truncated chunk header
    std::string no_bin = Doc().glb();
    no_bin.resize(no_bin.size() - Doc().bin.size() - 8);
    const uint32_t length = uint32_t(no_bin.size());
    std::memcpy(no_bin.data() + 8, &length, 4);
    EXPECT_EQ(read_error(no_bin).where(), "/buffers/0");
}

// ---------------------------------------------------------------------------
// Bad input corpus: never a crash, hang or huge allocation

bool acceptable(const Error& e) {
    return e.status() == ExitStatus::Success || e.status() == ExitStatus::InvalidInput ||
           e.status() == ExitStatus::Unsupported;
}

TEST(GltfTest, TruncationsAndGarbageFailCleanly) {
    const std::string inputs[] = {Doc().gltf(), Doc().glb(), write(seamed_triangle_cube(), MeshFormat::Glb),
                                  write(seamed_triangle_cube(), MeshFormat::Gltf)};
    for (const std::string& bytes : inputs)
        for (size_t n = 0; n < bytes.size(); n += 1 + n / 64) {
            const Error e = read_error(bytes.substr(0, n));
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << "prefix " << n << ": " << e.what();
        }
    for (const std::string& junk : {std::string("garbage"), std::string("{}"), std::string("[]"), std::string("null"),
                                    std::string("{\"asset\":{\"version\":\"2.0\"}}"), std::string(1000, '\0'),
                                    std::string("glTF"), std::string(200000, '[') + std::string(200000, ']')}) {
        const Error e = read_error(junk);
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
    }
}

TEST(GltfTest, CorruptedBytesNeverCrash) {
    const std::string glb = write(seamed_triangle_cube(), MeshFormat::Glb);
    uint32_t seed = 99;
    for (int i = 0; i < 3000; ++i) {
        seed = seed * 1664525u + 1013904223u;
        std::string corrupt = glb;
        corrupt[(seed >> 8) % glb.size()] = char(seed >> 24);
        const Error e = read_error(corrupt);
        EXPECT_TRUE(acceptable(e)) << i << ": " << e.what();
    }
}

TEST(GltfTest, InstancingCannotMultiplyBeyondTheInputSize) {
    Mesh strip;
    for (uint32_t i = 0; i < 20000; ++i) strip.positions.push_back({double(i / 2), double(i % 2), 0});
    for (uint32_t i = 0; i + 2 < 20000; ++i) strip.add_face({i, i + 1, i + 2});
    auto [doc, bin] = split_glb(write(strip, MeshFormat::Glb));
    Doc d;
    d.bin = bin;
    d.root = doc;
    d.root.erase("buffers");
    auto instances = [&](int count) {
        json nodes = json::array(), roots = json::array();
        for (int i = 0; i < count; ++i) {
            nodes.push_back({{"mesh", 0}, {"translation", {0, 0, i}}});
            roots.push_back(i);
        }
        d.root["nodes"] = nodes;
        d.root["scenes"][0]["nodes"] = roots;
        return d.glb();
    };
    EXPECT_EQ(read(instances(3)).face_count(), 3 * strip.face_count());
    const Error e = read_error(instances(2000));
    EXPECT_EQ(e.status(), ExitStatus::Unsupported) << e.what();
}

}  // namespace
}  // namespace meshtex
