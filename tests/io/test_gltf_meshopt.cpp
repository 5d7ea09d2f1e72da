// EXT_meshopt_compression: the reader on buffer views compressed in the
// test with libmeshoptimizer's own encoders (so the reference is the
// codec's, not our decoding path), its errors on bad data, and the writer's
// output decoded here with libmeshoptimizer's decoders and dequantised by
// the extension's and KHR_mesh_quantization's formulas, not by our reader.
#include <meshtex/io.h>

#include "fixtures/gltf_builder.h"
#include "fixtures/meshes.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace meshtex {
namespace {

using json = nlohmann::json;
using testing::GltfBuilder;

using namespace testing::component_types;

// A compressed view: its bytes in buffer 0, its decoded place in the
// fallback buffer 1 (which holds no data).
struct Compressed {
    std::string bytes;
    size_t count, stride;
    const char* mode;
    const char* filter = "NONE";
};

size_t add_compressed_view(GltfBuilder& b, const Compressed& c, uint64_t& fallback_offset) {
    const size_t offset = b.append(c.bytes.data(), c.bytes.size());
    json extension = {
        {"buffer", 0},    {"byteOffset", offset}, {"byteLength", c.bytes.size()}, {"byteStride", c.stride},
        {"mode", c.mode}, {"count", c.count}};
    if (std::string(c.filter) != "NONE") extension["filter"] = c.filter;
    json view = {{"buffer", 1}, {"byteOffset", fallback_offset}, {"byteLength", c.count * c.stride}};
    if (std::string(c.mode) == "ATTRIBUTES") view["byteStride"] = c.stride;
    view["extensions"] = {{"EXT_meshopt_compression", extension}};
    fallback_offset += (c.count * c.stride + 3) / 4 * 4;
    return b.add_view(view);
}

void finish(GltfBuilder& b, uint64_t fallback_bytes) {
    b.root["buffers"] = {
        {{"byteLength", fallback_bytes}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}};
    b.root["extensionsUsed"] = {"EXT_meshopt_compression"};
    b.root["extensionsRequired"] = {"EXT_meshopt_compression"};
}

template <class T>
std::string encode_vertices(const std::vector<T>& data, size_t count) {
    const size_t stride = data.size() * sizeof(T) / count;
    std::string out(meshopt_encodeVertexBufferBound(count, stride), '\0');
    out.resize(meshopt_encodeVertexBuffer(reinterpret_cast<unsigned char*>(out.data()), out.size(), data.data(), count,
                                          stride));
    return out;
}

std::string encode_triangles(const std::vector<uint32_t>& indices, size_t vertices) {
    std::string out(meshopt_encodeIndexBufferBound(indices.size(), vertices), '\0');
    out.resize(meshopt_encodeIndexBuffer(reinterpret_cast<unsigned char*>(out.data()), out.size(), indices.data(),
                                         indices.size()));
    return out;
}

std::string encode_sequence(const std::vector<uint32_t>& indices, size_t vertices) {
    std::string out(meshopt_encodeIndexSequenceBound(indices.size(), vertices), '\0');
    out.resize(meshopt_encodeIndexSequence(reinterpret_cast<unsigned char*>(out.data()), out.size(), indices.data(),
                                           indices.size()));
    return out;
}

// A 4x4 grid of vertices in z = 0 and its 18 triangles.
const std::vector<float> kGrid = [] {
    std::vector<float> p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p.insert(p.end(), {float(i) * 0.5f, float(j) * 0.25f, float(i * j) * 0.125f});
    return p;
}();
const std::vector<uint32_t> kGridTriangles = [] {
    std::vector<uint32_t> t;
    for (uint32_t j = 0; j < 3; ++j)
        for (uint32_t i = 0; i < 3; ++i) {
            const uint32_t a = j * 4 + i;
            t.insert(t.end(), {a, a + 1, a + 5, a, a + 5, a + 4});
        }
    return t;
}();

// The grid, its positions and indices compressed; `edit` changes the views
// before they are added.
std::string grid_glb(const char* index_mode, std::function<void(std::vector<Compressed>&)> edit = {}) {
    GltfBuilder b;
    std::vector<Compressed> views = {{encode_vertices(kGrid, 16), 16, 12, "ATTRIBUTES"},
                                     {std::string(index_mode) == "TRIANGLES" ? encode_triangles(kGridTriangles, 16)
                                                                             : encode_sequence(kGridTriangles, 16),
                                      kGridTriangles.size(), 4, index_mode}};
    if (edit) edit(views);
    uint64_t fallback = 0;
    const size_t positions = add_compressed_view(b, views[0], fallback),
                 indices = add_compressed_view(b, views[1], fallback);
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(positions, kFloat, 16, "VEC3");
    b.primitive()["indices"] = b.add_accessor(indices, kUnsignedInt, kGridTriangles.size(), "SCALAR");
    finish(b, fallback);
    return b.glb();
}

// The grid vertex at a corner's position (the positions are exact).
size_t grid_vertex(const Mesh& mesh, size_t corner) {
    const Vec3 p = mesh.positions[mesh.face_vertices[corner]];
    for (size_t i = 0; i < 16; ++i)
        if (p == Vec3{kGrid[i * 3], kGrid[i * 3 + 1], kGrid[i * 3 + 2]}) return i;
    ADD_FAILURE() << "corner " << corner << " is at no grid vertex";
    return 0;
}

// The grid's triangles in order; the index codec may rotate a triangle's
// corners (keeping its winding), so each is compared as a cycle.
void expect_grid(const Mesh& mesh) {
    ASSERT_EQ(mesh.positions.size(), 16u);
    ASSERT_EQ(mesh.face_vertices.size(), kGridTriangles.size());
    for (size_t t = 0; t < kGridTriangles.size(); t += 3) {
        const size_t got[3] = {grid_vertex(mesh, t), grid_vertex(mesh, t + 1), grid_vertex(mesh, t + 2)};
        bool rotation = false;
        for (int r = 0; r < 3; ++r)
            rotation |= got[0] == kGridTriangles[t + r] && got[1] == kGridTriangles[t + (r + 1) % 3] &&
                        got[2] == kGridTriangles[t + (r + 2) % 3];
        EXPECT_TRUE(rotation) << "triangle " << t / 3;
    }
}

// ---------------------------------------------------------------------------
// Reading

TEST(GltfMeshoptTest, AttributesAndTrianglesDecodeExactly) { expect_grid(testing::read_glb(grid_glb("TRIANGLES"))); }

TEST(GltfMeshoptTest, IndexSequenceDecodesExactly) { expect_grid(testing::read_glb(grid_glb("INDICES"))); }

TEST(GltfMeshoptTest, ShortIndicesDecode) {
    GltfBuilder b;
    uint64_t fallback = 0;
    const size_t positions = add_compressed_view(b, {encode_vertices(kGrid, 16), 16, 12, "ATTRIBUTES"}, fallback);
    const size_t indices =
        add_compressed_view(b, {encode_triangles(kGridTriangles, 16), kGridTriangles.size(), 2, "TRIANGLES"}, fallback);
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(positions, kFloat, 16, "VEC3");
    b.primitive()["indices"] = b.add_accessor(indices, kUnsignedShort, kGridTriangles.size(), "SCALAR");
    finish(b, fallback);
    expect_grid(testing::read_glb(b.glb()));
}

// The grid's positions with one extra stream, the primitive's normals or
// texture coordinates, filtered as given.
Mesh read_with_stream(const char* semantic, const Compressed& stream, int type, const char* accessor_type) {
    GltfBuilder b;
    uint64_t fallback = 0;
    const size_t positions = add_compressed_view(b, {encode_vertices(kGrid, 16), 16, 12, "ATTRIBUTES"}, fallback);
    const size_t extra = add_compressed_view(b, stream, fallback);
    const size_t indices =
        add_compressed_view(b, {encode_triangles(kGridTriangles, 16), kGridTriangles.size(), 4, "TRIANGLES"}, fallback);
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(positions, kFloat, 16, "VEC3");
    b.primitive()["attributes"][semantic] = b.add_accessor(extra, type, 16, accessor_type, type != kFloat);
    b.primitive()["indices"] = b.add_accessor(indices, kUnsignedInt, kGridTriangles.size(), "SCALAR");
    finish(b, fallback);
    return testing::read_glb(b.glb());
}

// Unit normals of a sphere, one per grid vertex.
std::vector<float> sphere_normals() {
    std::vector<float> n;
    for (int i = 0; i < 16; ++i) {
        const double theta = 0.3 + i * 0.37, phi = -1.2 + i * 0.15;
        n.insert(n.end(), {float(std::cos(phi) * std::cos(theta)), float(std::cos(phi) * std::sin(theta)),
                           float(std::sin(phi)), 0.0f});
    }
    return n;
}

TEST(GltfMeshoptTest, OctahedralFilterDecodesNormalsWithinItsPrecision) {
    const std::vector<float> normals = sphere_normals();
    for (int bits : {8, 12}) {
        const size_t stride = bits <= 8 ? 4 : 8;
        std::vector<uint8_t> encoded(16 * stride);
        meshopt_encodeFilterOct(encoded.data(), 16, stride, bits, normals.data());
        const Mesh mesh =
            read_with_stream("NORMAL", {encode_vertices(encoded, 16), 16, stride, "ATTRIBUTES", "OCTAHEDRAL"},
                             stride == 4 ? kByte : kShort, "VEC3");
        ASSERT_TRUE(mesh.normal.present());
        // Octahedral step 1 / (2^(bits-1) - 1), stretched at most sqrt(3) onto the sphere, plus the output's rounding.
        const double bound = 2.0 / ((1 << (bits - 1)) - 1);
        for (size_t c = 0; c < kGridTriangles.size(); ++c) {
            const double* n = mesh.normal.value(mesh.normal.indices[c]);
            const float* e = &normals[grid_vertex(mesh, c) * 4];
            EXPECT_LT(std::hypot(n[0] - e[0], n[1] - e[1], n[2] - e[2]), bound) << bits << " bits, corner " << c;
        }
    }
}

TEST(GltfMeshoptTest, QuaternionFilterDecodes) {
    // Unit quaternions; TEXCOORD_0 reads the first two components of each.
    std::vector<float> quaternions;
    for (int i = 0; i < 16; ++i) {
        const double a = 0.1 + 0.2 * i, b = 0.7 - 0.05 * i;
        quaternions.insert(quaternions.end(), {float(std::cos(a) * std::cos(b)), float(std::sin(a) * std::cos(b)),
                                               float(std::cos(a) * std::sin(b)), float(std::sin(a) * std::sin(b))});
    }
    std::vector<uint8_t> encoded(16 * 8);
    meshopt_encodeFilterQuat(encoded.data(), 16, 8, 12, quaternions.data());
    const Mesh mesh = read_with_stream("TEXCOORD_0", {encode_vertices(encoded, 16), 16, 8, "ATTRIBUTES", "QUATERNION"},
                                       kShort, "VEC2");
    ASSERT_TRUE(mesh.uv.present());
    for (size_t c = 0; c < kGridTriangles.size(); ++c) {
        const double* uv = mesh.uv.value(mesh.uv.indices[c]);
        const float* q = &quaternions[grid_vertex(mesh, c) * 4];
        // The sign of a quaternion is free: the decoder may return -q.
        const double s = (uv[0] * q[0] + (1 - uv[1]) * q[1]) < 0 ? -1 : 1;
        EXPECT_NEAR(s * uv[0], q[0], 2e-3) << c;
        EXPECT_NEAR(s * (1 - uv[1]), q[1], 2e-3) << c;
    }
}

TEST(GltfMeshoptTest, ExponentialFilterDecodesFloats) {
    std::vector<float> uvs;
    for (int i = 0; i < 16; ++i) uvs.insert(uvs.end(), {float(i) / 7.0f - 1.0f, 1000.0f / float(i + 1)});
    std::vector<uint32_t> encoded(32);
    meshopt_encodeFilterExp(encoded.data(), 32, 4, 16, uvs.data());
    const Mesh mesh = read_with_stream("TEXCOORD_0", {encode_vertices(encoded, 16), 16, 8, "ATTRIBUTES", "EXPONENTIAL"},
                                       kFloat, "VEC2");
    for (size_t c = 0; c < kGridTriangles.size(); ++c) {
        const double* uv = mesh.uv.value(mesh.uv.indices[c]);
        const float* e = &uvs[grid_vertex(mesh, c) * 2];
        EXPECT_NEAR(uv[0], e[0], std::abs(e[0]) * 1e-4 + 1e-6) << c;  // a 16-bit mantissa
        EXPECT_NEAR(1 - uv[1], e[1], std::abs(e[1]) * 1e-4) << c;
    }
}

TEST(GltfMeshoptTest, BadCompressedDataIsInvalidInputNamingTheFile) {
    using Edit = std::function<void(std::vector<Compressed>&)>;
    const std::pair<const char*, Edit> cases[] = {
        {"truncated vertices", [](auto& v) { v[0].bytes.resize(v[0].bytes.size() - 5); }},
        {"truncated indices", [](auto& v) { v[1].bytes.resize(v[1].bytes.size() / 2); }},
        {"trailing bytes", [](auto& v) { v[0].bytes += "garbage!"; }},
        {"garbage vertices", [](auto& v) { v[0].bytes.assign(v[0].bytes.size(), '\xA0'); }},
        {"bad header", [](auto& v) { v[1].bytes[0] = 0x7F; }},
        {"empty", [](auto& v) { v[0].bytes.clear(); }},
        {"count beyond the data", [](auto& v) { v[0].count = 1000000; }},
        {"odd stride", [](auto& v) { v[0].stride = 6; }},
        {"index stride 3", [](auto& v) { v[1].stride = 3; }},
        {"partial triangles", [](auto& v) { v[1].count = 7; }},
        {"filter on indices", [](auto& v) { v[1].filter = "OCTAHEDRAL"; }},
        {"octahedral stride 12", [](auto& v) { v[0].filter = "OCTAHEDRAL"; }},
    };
    for (const auto& [name, edit] : cases) {
        const Error e = testing::glb_read_error(grid_glb("TRIANGLES", edit));
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << name << ": " << e.what();
        EXPECT_EQ(e.file(), "test.glb") << name;
        EXPECT_EQ(e.where().rfind("/bufferViews/", 0), 0u) << name << ": " << e.where();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << name;
    }
}

TEST(GltfMeshoptTest, UnknownModeOrFilterIsUnsupported) {
    for (auto edit : {std::function<void(std::vector<Compressed>&)>([](auto& v) { v[0].mode = "SPARSE"; }),
                      std::function<void(std::vector<Compressed>&)>([](auto& v) { v[0].filter = "WAVELET"; })}) {
        const Error e = testing::glb_read_error(grid_glb("TRIANGLES", edit));
        EXPECT_EQ(e.status(), ExitStatus::Unsupported) << e.what();
    }
}

TEST(GltfMeshoptTest, ReadingTheEmptyFallbackWithoutTheExtensionIsInvalidInput) {
    std::string glb = grid_glb("TRIANGLES");
    // Strip the extension from the first view by renaming its key in place (same length).
    const size_t at = glb.find("\"EXT_meshopt_compression\":{\"buffer\"");
    ASSERT_NE(at, std::string::npos);
    glb.replace(at + 1, 23, "EXT_meshopt_compressioX");
    const Error e = testing::glb_read_error(glb);
    EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
    EXPECT_NE(std::string(e.what()).find("fallback"), std::string::npos) << e.what();
}

TEST(GltfMeshoptTest, CorruptedCompressedBytesNeverCrash) {
    const std::string glb = grid_glb("TRIANGLES");
    const size_t bin =
        glb.size() - (encode_vertices(kGrid, 16).size() + encode_triangles(kGridTriangles, 16).size() + 8);
    std::mt19937 random(15);
    for (int trial = 0; trial < 400; ++trial) {
        std::string bytes = glb;
        for (int k = 0; k < 3; ++k) bytes[bin + random() % (bytes.size() - bin)] ^= char(1 + random() % 255);
        const Error e = testing::glb_read_error(bytes);
        EXPECT_TRUE(e.status() == ExitStatus::Success || e.status() == ExitStatus::InvalidInput) << e.what();
    }
}

// ---------------------------------------------------------------------------
// Writing

struct Glb {
    json doc;
    std::string bin;
};
Glb split(const std::string& glb) {
    uint32_t json_length, bin_length;
    std::memcpy(&json_length, glb.data() + 12, 4);
    std::memcpy(&bin_length, glb.data() + 20 + json_length, 4);
    return {json::parse(glb.substr(20, json_length)), glb.substr(28 + json_length, bin_length)};
}

// A view of our output decoded by libmeshoptimizer, filter applied.
std::vector<uint8_t> decode_view(const Glb& g, size_t index) {
    const json& e = g.doc["bufferViews"][index]["extensions"]["EXT_meshopt_compression"];
    const size_t count = e["count"], stride = e["byteStride"];
    std::vector<uint8_t> out(count * stride);
    const auto* src = reinterpret_cast<const unsigned char*>(g.bin.data()) + size_t(e["byteOffset"]);
    const size_t size = e["byteLength"];
    if (e["mode"] == "ATTRIBUTES") {
        EXPECT_EQ(meshopt_decodeVertexBuffer(out.data(), count, stride, src, size), 0);
        if (e.value("filter", "NONE") == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
    } else {
        EXPECT_EQ(e["mode"], "TRIANGLES");
        EXPECT_EQ(meshopt_decodeIndexBuffer(out.data(), count, stride, src, size), 0);
    }
    return out;
}

MeshWriteOptions meshopt_options(int position_bits = 14, int uv_bits = 12, int normal_bits = 8,
                                 bool preserve_order = false) {
    MeshWriteOptions options;
    options.meshopt = {true, position_bits, uv_bits, normal_bits, preserve_order};
    return options;
}

TEST(GltfMeshoptTest, WriterOutputDecodedByLibmeshoptimizerMatchesTheMesh) {
    Mesh mesh = testing::seamed_triangle_cube();  // UVs in [0, 1], normals per corner
    for (Vec3& p : mesh.positions) p = p * 3.0 + Vec3{1, -2, 0.5};
    for (int bits : {8, 14}) {
        Diagnostics diag;
        const std::string glb = write_mesh(mesh, MeshFormat::Glb, meshopt_options(bits, bits, 8), diag);
        const Glb g = split(glb);
        EXPECT_EQ(g.doc["extensionsRequired"], json({"EXT_meshopt_compression", "KHR_mesh_quantization"}));
        EXPECT_EQ(g.doc["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"], true);
        const json& primitive = g.doc["meshes"][0]["primitives"][0];
        const json& node = g.doc["nodes"][0];
        auto accessor = [&](const char* semantic) {
            return g.doc["accessors"][size_t(primitive["attributes"][semantic])];
        };
        // Positions: unsigned integers, p = translation + scale * q (KHR_mesh_quantization through the node).
        const json pa = accessor("POSITION");
        EXPECT_EQ(pa["componentType"], bits <= 8 ? 5121 : kUnsignedShort);
        const std::vector<uint8_t> q = decode_view(g, pa["bufferView"]);
        const size_t stride = g.doc["bufferViews"][size_t(pa["bufferView"])]["byteStride"];
        const json ia = g.doc["accessors"][size_t(primitive["indices"])];
        const std::vector<uint8_t> ib = decode_view(g, ia["bufferView"]);
        // The grid step at `bits` bits over the largest extent.
        double extent = 0;
        for (int k = 0; k < 3; ++k) {
            auto [lo, hi] = std::minmax_element(mesh.positions.begin(), mesh.positions.end(),
                                                [k](Vec3 a, Vec3 b) { return (&a.x)[k] < (&b.x)[k]; });
            extent = std::max(extent, (&hi->x)[k] - (&lo->x)[k]);
        }
        const double step = extent / ((1 << bits) - 1);
        EXPECT_NEAR(double(node["scale"][0]), step, 1e-12);
        const json na = accessor("NORMAL");
        EXPECT_EQ(na["componentType"], kByte);  // octahedral, normalized signed bytes
        EXPECT_EQ(na["normalized"], true);
        const std::vector<uint8_t> n = decode_view(g, na["bufferView"]);
        // Corner c as decoded: position error per axis and normal error.
        auto errors = [&](size_t c, size_t expected_corner) {
            uint16_t index;
            std::memcpy(&index, &ib[c * 2], 2);  // fewer than 65535 vertices: unsigned short
            double position = 0, normal = 0;
            const Vec3 e = mesh.positions[mesh.face_vertices[expected_corner]];
            for (int k = 0; k < 3; ++k) {
                const uint8_t* at = &q[index * stride];
                const double qk = bits <= 8 ? at[k] : double(uint16_t(at[2 * k] | at[2 * k + 1] << 8));
                const double p = double(node["translation"][k]) + double(node["scale"][k]) * qk;
                position = std::max(position, std::abs(p - (&e.x)[k]));
                const double v = std::max(int8_t(n[index * 4 + k]) / 127.0, -1.0);
                normal += std::pow(v - mesh.normal.value(mesh.normal.indices[expected_corner])[k], 2);
            }
            return std::pair{position, std::sqrt(normal)};
        };
        // The index codec may rotate a triangle's corners: one rotation must fit.
        for (size_t t = 0; t < mesh.corner_count(); t += 3) {
            bool fits = false;
            for (size_t r = 0; r < 3 && !fits; ++r) {
                fits = true;
                for (size_t k = 0; k < 3; ++k) {
                    auto [position, normal] = errors(t + k, t + (k + r) % 3);
                    fits &= position <= step / 2 + 1e-12 && normal < 0.03;
                }
            }
            EXPECT_TRUE(fits) << "triangle " << t / 3 << " at " << bits << " bits";
        }
        // And our reader agrees within the same bounds.
        Diagnostics ignored;
        const MeshDifference d = compare_meshes(mesh, read_mesh(glb, MeshFormat::Glb, {"test.glb", {}}, ignored));
        EXPECT_LE(d.max_position_error, std::sqrt(3.0) * step / 2 + 1e-12);
        EXPECT_LE(d.max_uv_error, std::sqrt(2.0) * (0.5 / ((1 << bits) - 1) + 0.5 / (bits <= 8 ? 255 : 65535)));
        EXPECT_LT(d.max_normal_error, 0.03);
    }
}

TEST(GltfMeshoptTest, WriterIsDeterministicForGlbAndGltf) {
    const Mesh mesh = testing::seamed_triangle_cube();
    Diagnostics diag;
    const std::string a = write_mesh(mesh, MeshFormat::Glb, meshopt_options(), diag);
    EXPECT_EQ(a, write_mesh(mesh, MeshFormat::Glb, meshopt_options(), diag));
    const std::string gltf = write_mesh(mesh, MeshFormat::Gltf, meshopt_options(), diag);
    const MeshDifference d = compare_meshes(mesh, read_mesh(gltf, MeshFormat::Gltf, {"test.gltf", {}}, diag));
    EXPECT_LT(d.max_position_error, 1e-3);
}

TEST(GltfMeshoptTest, PreserveOrderKeepsEveryCornerInPlace) {
    const Mesh mesh = testing::seamed_triangle_cube();
    Diagnostics diag;
    const std::string glb = write_mesh(mesh, MeshFormat::Glb, meshopt_options(14, 12, 8, true), diag);
    const Glb g = split(glb);
    const size_t indices = g.doc["meshes"][0]["primitives"][0]["indices"];
    const size_t view = g.doc["accessors"][indices]["bufferView"];
    EXPECT_EQ(g.doc["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]["mode"], "INDICES");
    const MeshDifference d = compare_meshes(mesh, read_mesh(glb, MeshFormat::Glb, {"test.glb", {}}, diag));
    EXPECT_TRUE(d.topology_matches);
    EXPECT_LT(d.max_position_error, 1e-3);
}

TEST(GltfMeshoptTest, UvsOutsideTheUnitSquareStayFloatWithAWarning) {
    Mesh mesh = testing::seamed_triangle_cube();
    for (double& u : mesh.uv.values) u = u * 4 - 2.5;  // outside [-1, 1]
    Diagnostics diag;
    const std::string glb = write_mesh(mesh, MeshFormat::Glb, meshopt_options(), diag);
    bool warned = false;
    for (const std::string& w : diag.warnings) warned |= w.find("MeshoptOptions::uv_bits") != std::string::npos;
    EXPECT_TRUE(warned);
    const MeshDifference d = compare_meshes(mesh, read_mesh(glb, MeshFormat::Glb, {"test.glb", {}}, diag));
    EXPECT_LT(d.max_uv_error, 1e-6);  // float32
}

TEST(GltfMeshoptTest, BitsOutOfRangeAreUsageErrorsNamingTheField) {
    const Mesh mesh = testing::seamed_triangle_cube();
    for (auto [options, field] : {std::pair{meshopt_options(0), "MeshoptOptions::position_bits"},
                                  std::pair{meshopt_options(14, 17), "MeshoptOptions::uv_bits"},
                                  std::pair{meshopt_options(14, 12, 1), "MeshoptOptions::normal_bits"}}) {
        try {
            Diagnostics diag;
            write_mesh(mesh, MeshFormat::Glb, options, diag);
            ADD_FAILURE() << field;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage);
            ASSERT_EQ(e.parameters().size(), 1u);
            EXPECT_EQ(e.parameters()[0], field);
        }
    }
}

}  // namespace
}  // namespace meshtex
