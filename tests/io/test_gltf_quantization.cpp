// KHR_mesh_quantization, KHR_texture_transform and the extension policy of
// the glTF reader, on hand-built documents whose expected values follow
// from the specifications' formulas (glTF 2.0 section 3.11 for normalized
// integers).
#include <meshtex/io.h>

#include "fixtures/gltf_builder.h"
#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meshtex {
namespace {

using json = nlohmann::json;
using testing::GltfBuilder;

using namespace testing::component_types;

bool has_warning(const Diagnostics& diag, const std::string& text) {
    for (const std::string& w : diag.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

// Three VEC3 elements of type T, each padded to a 4-byte multiple as
// vertex attributes must be.
template <class T>
size_t add_vec3(GltfBuilder& b, const T (&c)[9], int component_type, bool normalized, const char* semantic) {
    const size_t stride = (3 * sizeof(T) + 3) / 4 * 4;
    std::vector<uint8_t> bytes(3 * stride, 0);
    for (int i = 0; i < 3; ++i) std::memcpy(&bytes[i * stride], &c[3 * i], 3 * sizeof(T));
    const size_t accessor = b.add_accessor(b.add_plain_view(bytes, stride), component_type, 3, "VEC3", normalized);
    b.primitive()["attributes"][semantic] = accessor;
    return accessor;
}

void add_float_positions(GltfBuilder& b) {
    const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    add_vec3(b, p, kFloat, false, "POSITION");
}

// Reads a triangle whose POSITION has the given components; returns the
// nine coordinates in corner order.
template <class T>
std::vector<double> positions_of(const T (&c)[9], int component_type, bool normalized) {
    GltfBuilder b;
    add_vec3(b, c, component_type, normalized, "POSITION");
    const Mesh mesh = testing::read_glb(b.glb());
    std::vector<double> out;
    for (uint32_t v : mesh.face_vertices)
        out.insert(out.end(), {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z});
    return out;
}

// ---------------------------------------------------------------------------
// Dequantisation

TEST(GltfQuantizationTest, SignedBytePositionsNormalizedAndNot) {
    const int8_t c[9] = {-128, -127, -1, 0, 1, 64, 127, 5, -5};
    const std::vector<double> normalized = positions_of(c, kByte, true);
    const double expected[9] = {-1, -1, -1 / 127.0, 0, 1 / 127.0, 64 / 127.0, 1, 5 / 127.0, -5 / 127.0};
    const std::vector<double> plain = positions_of(c, kByte, false);
    for (int i = 0; i < 9; ++i) {
        EXPECT_DOUBLE_EQ(normalized[i], expected[i]) << i;  // max(c / 127, -1)
        EXPECT_EQ(plain[i], c[i]) << i;
    }
}

TEST(GltfQuantizationTest, UnsignedBytePositionsNormalizedAndNot) {
    const uint8_t c[9] = {0, 1, 128, 255, 7, 9, 200, 3, 4};
    const std::vector<double> normalized = positions_of(c, kUnsignedByte, true),
                              plain = positions_of(c, kUnsignedByte, false);
    for (int i = 0; i < 9; ++i) {
        EXPECT_DOUBLE_EQ(normalized[i], c[i] / 255.0) << i;
        EXPECT_EQ(plain[i], c[i]) << i;
    }
}

TEST(GltfQuantizationTest, SignedShortPositionsNormalizedAndNot) {
    const int16_t c[9] = {-32768, -32767, -1, 0, 1, 16384, 32767, 5, -5};
    const std::vector<double> normalized = positions_of(c, kShort, true), plain = positions_of(c, kShort, false);
    for (int i = 0; i < 9; ++i) {
        EXPECT_DOUBLE_EQ(normalized[i], std::max(c[i] / 32767.0, -1.0)) << i;
        EXPECT_EQ(plain[i], c[i]) << i;
    }
    EXPECT_EQ(normalized[0], -1.0);  // -32768 clamps
}

TEST(GltfQuantizationTest, UnsignedShortPositionsNormalizedAndNot) {
    const uint16_t c[9] = {0, 1, 32768, 65535, 7, 9, 40000, 3, 4};
    const std::vector<double> normalized = positions_of(c, kUnsignedShort, true),
                              plain = positions_of(c, kUnsignedShort, false);
    for (int i = 0; i < 9; ++i) {
        EXPECT_DOUBLE_EQ(normalized[i], c[i] / 65535.0) << i;
        EXPECT_EQ(plain[i], c[i]) << i;
    }
}

// gltfpack's form: integer positions, the grid's offset and step in the node.
TEST(GltfQuantizationTest, NodeTranslationAndScaleDequantisePositions) {
    GltfBuilder b(json{{"translation", {-1.5, 2, 0.25}}, {"scale", {0.5, 0.5, 0.5}}});
    const uint16_t q[9] = {0, 0, 0, 16383, 0, 0, 0, 16383, 3};
    add_vec3(b, q, kUnsignedShort, false, "POSITION");
    Diagnostics diag;
    const Mesh mesh = testing::read_glb(b.glb(), &diag);
    ASSERT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.positions[0], (Vec3{-1.5, 2, 0.25}));
    EXPECT_EQ(mesh.positions[1], (Vec3{-1.5 + 0.5 * 16383, 2, 0.25}));
    EXPECT_EQ(mesh.positions[2], (Vec3{-1.5, 2 + 0.5 * 16383, 0.25 + 1.5}));
}

TEST(GltfQuantizationTest, NormalizedSignedNormalsAreDequantisedAndMadeUnit) {
    for (int type : {kByte, kShort}) {
        GltfBuilder b;
        add_float_positions(b);
        if (type == kByte) {
            const int8_t n[9] = {127, 0, 0, -128, 0, 0, 0, 90, 90};
            add_vec3(b, n, kByte, true, "NORMAL");
        } else {
            const int16_t n[9] = {32767, 0, 0, -32768, 0, 0, 0, 9000, 9000};
            add_vec3(b, n, kShort, true, "NORMAL");
        }
        const Mesh mesh = testing::read_glb(b.glb());
        ASSERT_TRUE(mesh.normal.present());
        const Vec3 expected[3] = {{1, 0, 0}, {-1, 0, 0}, {0, std::sqrt(0.5), std::sqrt(0.5)}};
        for (int c = 0; c < 3; ++c) {
            const double* n = mesh.normal.value(mesh.normal.indices[c]);
            EXPECT_NEAR(n[0], expected[c].x, 1e-12) << type << " corner " << c;
            EXPECT_NEAR(n[1], expected[c].y, 1e-12) << type << " corner " << c;
            EXPECT_NEAR(n[2], expected[c].z, 1e-12) << type << " corner " << c;
        }
    }
}

TEST(GltfQuantizationTest, TexcoordsOfEveryIntegerType) {
    struct Case {
        int type;
        bool normalized;
        double scale;                // u = c * scale
        std::vector<uint8_t> bytes;  // three VEC2, 4 bytes each
    };
    auto shorts = [](std::initializer_list<int> v) {
        std::vector<uint8_t> out;
        for (int x : v) {  // little-endian 16-bit two's complement
            out.push_back(uint8_t(x & 0xFF));
            out.push_back(uint8_t((x >> 8) & 0xFF));
        }
        return out;
    };
    const Case cases[] = {
        {kUnsignedByte, true, 1 / 255.0, {0, 51, 0, 0, 255, 102, 0, 0, 17, 255, 0, 0}},
        {kUnsignedByte, false, 1, {0, 1, 0, 0, 2, 3, 0, 0, 4, 5, 0, 0}},
        {kByte, true, 1 / 127.0, {0, 127, 0, 0, 127, 0x81, 0, 0, 0x81, 0, 0, 0}},
        {kUnsignedShort, true, 1 / 65535.0, shorts({0, 13107, 65535, 26214, 21845, -1})},
        {kShort, true, 1 / 32767.0, shorts({0, 32767, -32767, 16384, 100, -100})},
        {kShort, false, 1, shorts({0, 1, -2, 3, 4, -5})},
    };
    for (const Case& c : cases) {
        GltfBuilder b;
        add_float_positions(b);
        b.primitive()["attributes"]["TEXCOORD_0"] =
            b.add_accessor(b.add_plain_view(c.bytes, 4), c.type, 3, "VEC2", c.normalized);
        const Mesh mesh = testing::read_glb(b.glb());
        ASSERT_TRUE(mesh.uv.present());
        const int size = c.type == kByte || c.type == kUnsignedByte ? 1 : 2;
        for (int corner = 0; corner < 3; ++corner) {
            double raw[2];
            for (int k = 0; k < 2; ++k) {
                const uint8_t* p = &c.bytes[corner * 4 + k * size];
                raw[k] = c.type == kUnsignedByte ? *p
                         : c.type == kByte       ? int8_t(*p)
                         : c.type == kShort      ? double(int16_t(p[0] | p[1] << 8))
                                                 : double(uint16_t(p[0] | p[1] << 8));
                if (c.normalized) raw[k] = std::max(raw[k] * c.scale, -1.0);
            }
            const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
            EXPECT_DOUBLE_EQ(uv[0], raw[0]) << c.type << " corner " << corner;
            EXPECT_DOUBLE_EQ(uv[1], 1 - raw[1]) << c.type << " corner " << corner;  // glTF's v points down
        }
    }
}

TEST(GltfQuantizationTest, TypesTheExtensionDoesNotAllowAreUnsupported) {
    struct Case {
        const char* semantic;
        int type;
        bool normalized;
    };
    const Case cases[] = {{"NORMAL", kByte, false},  {"NORMAL", kUnsignedByte, true}, {"TANGENT", kUnsignedShort, true},
                          {"POSITION", 5125, false}, {"POSITION", kFloat, true},      {"TEXCOORD_0", 5125, false}};
    for (const Case& c : cases) {
        GltfBuilder b;
        add_float_positions(b);
        const bool vec4 = std::string(c.semantic) == "TANGENT", vec2 = std::string(c.semantic) == "TEXCOORD_0";
        std::vector<uint8_t> bytes(3 * 16, 0);
        b.primitive()["attributes"][c.semantic] = b.add_accessor(b.add_plain_view(bytes, 16), c.type, 3,
                                                                 vec4   ? "VEC4"
                                                                 : vec2 ? "VEC2"
                                                                        : "VEC3",
                                                                 c.normalized);
        const Error e = testing::glb_read_error(b.glb());
        EXPECT_EQ(e.status(), ExitStatus::Unsupported) << c.semantic << " " << c.type << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(c.semantic), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------
// KHR_texture_transform

GltfBuilder textured_triangle(json transform) {
    GltfBuilder b;
    add_float_positions(b);
    const std::vector<float> uv = {0, 0, 1, 0, 0.5f, 0.25f};
    b.primitive()["attributes"]["TEXCOORD_0"] = b.add_accessor(b.add_plain_view(uv), kFloat, 3, "VEC2");
    b.primitive()["material"] = 0;
    json info = {{"index", 0}};
    if (!transform.is_null()) info["extensions"]["KHR_texture_transform"] = transform;
    b.root["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", info}}}}};
    b.root["textures"] = {{{"source", 0}}};
    b.root["images"] = {{{"uri", "albedo.png"}}};
    b.root["extensionsUsed"] = {"KHR_texture_transform"};
    return b;
}

TEST(GltfQuantizationTest, TextureTransformIsAppliedToTexcoord0WithAWarning) {
    const double ox = 0.5, oy = 0.25, sx = 2, sy = 3, r = std::numbers::pi / 2;
    GltfBuilder b = textured_triangle({{"offset", {ox, oy}}, {"scale", {sx, sy}}, {"rotation", r}});
    Diagnostics diag;
    const Mesh mesh = testing::read_glb(b.glb(), &diag);
    const double uv[3][2] = {{0, 0}, {1, 0}, {0.5, 0.25}};
    for (int c = 0; c < 3; ++c) {
        // The extension's T * R * S with R = [[cos, sin], [-sin, cos]], in glTF's v-down space.
        const double u = uv[c][0] * sx, v = uv[c][1] * sy;
        const double tu = std::cos(r) * u + std::sin(r) * v + ox, tv = -std::sin(r) * u + std::cos(r) * v + oy;
        const double* got = mesh.uv.value(mesh.uv.indices[c]);
        EXPECT_NEAR(got[0], tu, 1e-12) << c;
        EXPECT_NEAR(got[1], 1 - tv, 1e-12) << c;
    }
    EXPECT_TRUE(has_warning(diag, "KHR_texture_transform of /materials/0/pbrMetallicRoughness/baseColorTexture"));
}

TEST(GltfQuantizationTest, TextureTransformOfAnotherUvSetLeavesTexcoord0) {
    GltfBuilder b = textured_triangle({{"offset", {0.5, 0.5}}, {"texCoord", 1}});
    Diagnostics diag;
    const Mesh mesh = testing::read_glb(b.glb(), &diag);
    EXPECT_DOUBLE_EQ(mesh.uv.value(mesh.uv.indices[1])[0], 1.0);
    EXPECT_FALSE(has_warning(diag, "KHR_texture_transform of"));
}

TEST(GltfQuantizationTest, MalformedTextureTransformIsInvalidInput) {
    for (json bad :
         {json{{"offset", {1}}}, json{{"scale", "big"}}, json{{"rotation", {1, 2}}}, json{{"texCoord", -1}}}) {
        const Error e = testing::glb_read_error(textured_triangle(bad).glb());
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << bad.dump() << ": " << e.what();
        EXPECT_EQ(
            e.where().rfind("/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform", 0),
            0u)
            << e.where();
    }
}

// ---------------------------------------------------------------------------
// Extension policy

TEST(GltfQuantizationTest, UnsupportedRequiredExtensionExitsFiveNamingIt) {
    GltfBuilder b;
    add_float_positions(b);
    b.root["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    b.root["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
    const Error e = testing::glb_read_error(b.glb());
    EXPECT_EQ(e.status(), ExitStatus::Unsupported);
    EXPECT_NE(std::string(e.what()).find("EXT_mesh_gpu_instancing"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), "/extensionsRequired");
    EXPECT_EQ(e.file(), "test.glb");
}

TEST(GltfQuantizationTest, UnsupportedOptionalExtensionWarns) {
    GltfBuilder b;
    add_float_positions(b);
    b.root["extensionsUsed"] = {"EXT_mesh_gpu_instancing", "KHR_lights_punctual", "KHR_mesh_quantization"};
    Diagnostics diag;
    EXPECT_EQ(testing::read_glb(b.glb(), &diag).face_count(), 1u);
    EXPECT_TRUE(has_warning(diag, "EXT_mesh_gpu_instancing"));
    EXPECT_TRUE(has_warning(diag, "KHR_lights_punctual"));
    EXPECT_FALSE(has_warning(diag, "KHR_mesh_quantization"));
}

TEST(GltfQuantizationTest, ExtensionsTheReaderReadsMayBeRequired) {
    GltfBuilder b;
    add_float_positions(b);
    const json names = {"KHR_mesh_quantization", "EXT_meshopt_compression",         "KHR_draco_mesh_compression",
                        "KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_texture_basisu"};
    b.root["extensionsUsed"] = names;
    b.root["extensionsRequired"] = names;
    Diagnostics diag;
    EXPECT_EQ(testing::read_glb(b.glb(), &diag).face_count(), 1u);
}

TEST(GltfQuantizationTest, MalformedExtensionListsAreInvalidInput) {
    for (json bad : {json("KHR_mesh_quantization"), json{1, 2}}) {
        for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
            GltfBuilder b;
            add_float_positions(b);
            b.root[key] = bad;
            const Error e = testing::glb_read_error(b.glb());
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << key << " " << bad.dump();
            EXPECT_EQ(e.where(), std::string("/") + key);
        }
    }
}

}  // namespace
}  // namespace meshtex
