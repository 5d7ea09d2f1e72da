// The glTF writer's EXT_meshopt_compression form: each attribute quantised
// as KHR_mesh_quantization allows (the type table of its README), stored
// in its own stream, compressed with libmeshoptimizer's codecs (vertex codec
// version 0, index codec version 1, as the extension specifies) into buffer
// 0, and decoded by readers into the fallback buffer 1, which holds no data.
// Triangles are reordered for the vertex cache unless
// MeshoptOptions::preserve_order asks to keep them (and pay in size).
#include "gltf_meshopt_writer.h"

#include "gltf_format.h"
#include "gltf_meshopt.h"

#include <fmt/format.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace meshtex::io::gltf {

using ordered_json = nlohmann::ordered_json;

namespace {

// Where the streams go.
struct Output {
    ordered_json& accessors;
    ordered_json& buffer_views;
    std::string& bin;
    uint64_t& fallback_bytes;
};

// One stream's decoded shape.
struct Layout {
    size_t count = 0, stride = 0;
    const char* mode = "ATTRIBUTES";
    const char* filter = "NONE";
    int target = kArrayBuffer;
};

}  // namespace

static void check_bits(int value, int low, const char* field) {
    if (value < low || value > 16) {
        const std::string name = fmt::format("MeshoptOptions::{}", field);
        throw Error(ExitStatus::Usage, "", fmt::format("{} must be {} to 16, got {}", name, low, value)).naming({name});
    }
}

template <class T>
static void store(std::vector<uint8_t>& data, size_t offset, T value) {
    std::memcpy(data.data() + offset, &value, sizeof value);  // little-endian, as glTF
}

// Appends `compressed` to buffer 0 and the view that decodes it into
// buffer 1; returns the view's index.
static size_t add_view(Output& out, const Layout& layout, const std::string& compressed) {
    const size_t offset = out.bin.size();
    out.bin += compressed;
    out.bin.resize((out.bin.size() + 3) / 4 * 4, '\0');
    ordered_json extension = {
        {"buffer", 0},         {"byteOffset", offset}, {"byteLength", compressed.size()}, {"byteStride", layout.stride},
        {"mode", layout.mode}, {"count", layout.count}};
    if (std::strcmp(layout.filter, "NONE") != 0) extension["filter"] = layout.filter;
    const uint64_t length = layout.count * layout.stride;
    ordered_json view = {{"buffer", 1}, {"byteOffset", out.fallback_bytes}, {"byteLength", length}};
    if (layout.target == kArrayBuffer) view["byteStride"] = layout.stride;
    view["target"] = layout.target;
    view["extensions"] = {{"EXT_meshopt_compression", extension}};
    out.fallback_bytes = (out.fallback_bytes + length + 3) / 4 * 4;
    out.buffer_views.push_back(std::move(view));
    return out.buffer_views.size() - 1;
}

static size_t add_accessor(Output& out, size_t view, int component_type, bool normalized, size_t count,
                           const char* type) {
    ordered_json accessor = {{"bufferView", view}, {"componentType", component_type}};
    if (normalized) accessor["normalized"] = true;
    accessor["count"] = count;
    accessor["type"] = type;
    out.accessors.push_back(std::move(accessor));
    return out.accessors.size() - 1;
}

static size_t add_vertex_stream(Output& out, const Layout& layout, const std::vector<uint8_t>& data, int component_type,
                                bool normalized, const char* type) {
    const size_t view = add_view(out, layout, encode_meshopt_attributes(data.data(), layout.count, layout.stride));
    return add_accessor(out, view, component_type, normalized, layout.count, type);
}

// Unsigned integers on one uniform grid for all three axes, so the node's
// scale is uniform and normals need no correction.
static size_t add_positions(Output& out, const std::vector<double>& p, int bits, MeshoptPrimitive& primitive) {
    const size_t count = p.size() / 3;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, extent = 0;
    for (size_t i = 0; i < p.size(); ++i) lo[i % 3] = std::min(lo[i % 3], p[i]);
    for (size_t i = 0; i < p.size(); ++i) extent = std::max(extent, p[i] - lo[i % 3]);
    const double levels = double((1 << bits) - 1);
    const double step = extent > 0 ? extent / levels : 1;
    const bool bytes = bits <= 8;
    const Layout layout{count, size_t(bytes ? 4 : 8)};
    std::vector<uint8_t> data(count * layout.stride);
    double qmin[3] = {levels, levels, levels}, qmax[3] = {0, 0, 0};
    for (size_t i = 0; i < count; ++i)
        for (int k = 0; k < 3; ++k) {
            const double q = std::clamp(std::round((p[i * 3 + k] - lo[k]) / step), 0.0, levels);
            qmin[k] = std::min(qmin[k], q);
            qmax[k] = std::max(qmax[k], q);
            if (bytes)
                store(data, i * layout.stride + k, uint8_t(q));
            else
                store(data, i * layout.stride + 2 * k, uint16_t(q));
        }
    primitive.translation = {lo[0], lo[1], lo[2]};
    primitive.scale = step;
    const size_t accessor = add_vertex_stream(out, layout, data, bytes ? kUnsignedByte : kUnsignedShort, false, "VEC3");
    // Required for POSITION (spec 3.7.2.1), integers like the components.
    out.accessors[accessor]["min"] = {uint32_t(qmin[0]), uint32_t(qmin[1]), uint32_t(qmin[2])};
    out.accessors[accessor]["max"] = {uint32_t(qmax[0]), uint32_t(qmax[1]), uint32_t(qmax[2])};
    return accessor;
}

// Unit vectors (tangents with their sign as w) through the OCTAHEDRAL
// filter, as gltfpack -cc stores normals: `bits` per octahedral coordinate.
static size_t add_unit_vectors(Output& out, const std::vector<double>& values, int components, int bits) {
    const size_t count = values.size() / components;
    std::vector<float> vectors(count * 4, 0.0f);
    for (size_t i = 0; i < count; ++i)
        for (int k = 0; k < components; ++k) vectors[i * 4 + k] = float(values[i * components + k]);
    const Layout layout{count, size_t(bits <= 8 ? 4 : 8), "ATTRIBUTES", "OCTAHEDRAL"};
    std::vector<uint8_t> data(count * layout.stride);
    meshopt_encodeFilterOct(data.data(), count, layout.stride, bits, vectors.data());
    return add_vertex_stream(out, layout, data, layout.stride == 4 ? kByte : kShort, true,
                             components == 4 ? "VEC4" : "VEC3");
}

// UVs on a grid of step 1 / (2^bits - 1), held in normalized integers:
// unsigned when every UV lies in [0, 1], signed when in [-1, 1] (a grid
// finer than the container's own step is rounded to it); float otherwise,
// since the dequantisation of a wider range would need a material's
// KHR_texture_transform.
static size_t add_uvs(Output& out, const std::vector<double>& uvs, size_t set, int bits, Diagnostics& diag) {
    const size_t count = uvs.size() / 2;
    const auto [lo, hi] = std::minmax_element(uvs.begin(), uvs.end());
    const bool is_signed = *lo < 0;
    if (*lo < -1 || *hi > 1) {
        diag.warn(fmt::format("UVs outside [-1, 1]: {} is written as float, not quantised to "
                              "MeshoptOptions::uv_bits (that would need a material's KHR_texture_transform)",
                              texcoord_name(set)),
                  {"MeshoptOptions::uv_bits"});
        std::vector<uint8_t> data(count * 8);
        for (size_t i = 0; i < uvs.size(); ++i) store(data, i * 4, float(uvs[i]));
        return add_vertex_stream(out, {count, 8}, data, kFloat, false, "VEC2");
    }
    const bool bytes = bits <= (is_signed ? 7 : 8);  // u, v padded to the 4-byte element attributes need
    const double full = is_signed ? (bytes ? 127 : 32767) : (bytes ? 255 : 65535);
    const double levels = std::min(double((1 << bits) - 1), full);
    std::vector<uint8_t> data(count * 4);
    for (size_t i = 0; i < uvs.size(); ++i) {
        const double q = std::round(std::round(uvs[i] * levels) * full / levels);
        const size_t at = bytes ? i / 2 * 4 + i % 2 : i * 2;
        if (bytes)
            is_signed ? store(data, at, int8_t(q)) : store(data, at, uint8_t(q));
        else
            is_signed ? store(data, at, int16_t(q)) : store(data, at, uint16_t(q));
    }
    const int type = is_signed ? (bytes ? kByte : kShort) : (bytes ? kUnsignedByte : kUnsignedShort);
    return add_vertex_stream(out, {count, 4}, data, type, true, "VEC2");
}

static size_t add_indices(Output& out, const std::vector<uint32_t>& indices, size_t vertex_count, bool preserve_order) {
    const bool shorts = vertex_count <= 65535;  // 65535 itself is reserved (spec 3.7.2.1)
    const Layout layout{indices.size(), size_t(shorts ? 2 : 4), preserve_order ? "INDICES" : "TRIANGLES", "NONE",
                        kElementArrayBuffer};
    const size_t view = add_view(out, layout,
                                 preserve_order ? encode_meshopt_sequence(indices, vertex_count)
                                                : encode_meshopt_triangles(indices, vertex_count));
    return add_accessor(out, view, shorts ? kUnsignedShort : kUnsignedInt, false, indices.size(), "SCALAR");
}

// Triangles reordered for the vertex cache and vertices for first use
// (meshoptimizer's optimizeVertexCache and optimizeVertexFetchRemap), the
// order the codecs compress best, as gltfpack writes it. Deterministic.
static VertexArrays reordered_for_compression(const VertexArrays& v) {
    const size_t vertices = v.vertex_count();
    VertexArrays r;
    r.triangles.resize(v.triangles.size());
    meshopt_optimizeVertexCache(r.triangles.data(), v.triangles.data(), v.triangles.size(), vertices);
    std::vector<uint32_t> remap(vertices);
    const size_t used =
        meshopt_optimizeVertexFetchRemap(remap.data(), r.triangles.data(), r.triangles.size(), vertices);
    for (uint32_t& index : r.triangles) index = remap[index];
    auto move_channel = [&](const std::vector<double>& from, std::vector<double>& to, size_t dimension) {
        if (from.empty()) return;
        to.resize(used * dimension);
        for (size_t i = 0; i < vertices; ++i)
            if (remap[i] != ~0u) std::copy_n(&from[i * dimension], dimension, &to[remap[i] * dimension]);
    };
    move_channel(v.positions, r.positions, 3);
    move_channel(v.uvs, r.uvs, 2);
    move_channel(v.normals, r.normals, 3);
    move_channel(v.tangents, r.tangents, 4);
    r.extra_uvs.resize(v.extra_uvs.size());
    for (size_t n = 0; n < v.extra_uvs.size(); ++n) move_channel(v.extra_uvs[n], r.extra_uvs[n], 2);
    return r;
}

MeshoptPrimitive add_meshopt_primitive(ordered_json& accessors, ordered_json& buffer_views, std::string& bin,
                                       uint64_t& fallback_bytes, const VertexArrays& in, const MeshoptOptions& options,
                                       Diagnostics& diag) {
    check_bits(options.position_bits, 1, "position_bits");
    check_bits(options.uv_bits, 1, "uv_bits");
    check_bits(options.normal_bits, 2, "normal_bits");
    Output out{accessors, buffer_views, bin, fallback_bytes};
    const VertexArrays reordered = options.preserve_order ? VertexArrays{} : reordered_for_compression(in);
    const VertexArrays& v = options.preserve_order ? in : reordered;
    MeshoptPrimitive primitive;
    primitive.attributes["POSITION"] = add_positions(out, v.positions, options.position_bits, primitive);
    if (!v.normals.empty()) primitive.attributes["NORMAL"] = add_unit_vectors(out, v.normals, 3, options.normal_bits);
    if (!v.tangents.empty())
        primitive.attributes["TANGENT"] = add_unit_vectors(out, v.tangents, 4, options.normal_bits);
    if (!v.uvs.empty()) primitive.attributes["TEXCOORD_0"] = add_uvs(out, v.uvs, 0, options.uv_bits, diag);
    for (size_t n = 1; n <= v.extra_uvs.size(); ++n)
        primitive.attributes[texcoord_name(n)] = add_uvs(out, v.extra_uvs[n - 1], n, options.uv_bits, diag);
    primitive.indices = add_indices(out, v.triangles, v.vertex_count(), options.preserve_order);
    diag.note(fmt::format("EXT_meshopt_compression: positions quantised to {} bits, UVs {}, normals and tangents {}",
                          options.position_bits, options.uv_bits, options.normal_bits));
    return primitive;
}

void finish_meshopt_document(ordered_json& doc, uint64_t fallback_bytes) {
    doc["buffers"].push_back(
        {{"byteLength", fallback_bytes}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    // Added to what the materials use (KHR_materials_emissive_strength).
    for (const char* name : {"EXT_meshopt_compression", "KHR_mesh_quantization"}) {
        doc["extensionsUsed"].push_back(name);
        doc["extensionsRequired"].push_back(name);
    }
}

}  // namespace meshtex::io::gltf
