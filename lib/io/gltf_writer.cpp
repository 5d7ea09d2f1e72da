// glTF 2.0 writers: .gltf (JSON with the buffer embedded as one base64
// data: URI, so the output is one file) and .glb (spec 4.4). One scene, one
// node, one mesh with one triangle primitive. Each distinct (position, uv,
// normal, tangent) corner tuple becomes one glTF vertex, numbered in order
// of first use (split_vertices), so the output is deterministic.
#include "draco_mesh.h"
#include "gltf_draco_writer.h"
#include "gltf_format.h"
#include "gltf_meshopt_writer.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace meshtex::io {

namespace {

using ordered_json = nlohmann::ordered_json;

using namespace gltf;

// The document being built and its one binary buffer.
struct Gltf {
    ordered_json accessors = ordered_json::array();
    ordered_json buffer_views = ordered_json::array();
    std::string bin;
};

}  // namespace

// Appends `bytes` as a new buffer view, 4-byte aligned (spec 3.6.2.4);
// returns its index.
static size_t add_buffer_view(Gltf& gltf, const void* bytes, size_t size, int target) {
    const size_t offset = gltf.bin.size();
    gltf.bin.append(static_cast<const char*>(bytes), size);
    gltf.bin.resize((gltf.bin.size() + 3) / 4 * 4, '\0');
    gltf.buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}, {"target", target}});
    return gltf.buffer_views.size() - 1;
}

static std::vector<float> to_float32(const std::vector<double>& values, const char* name) {
    std::vector<float> out(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        out[i] = float(values[i]);
        if (!std::isfinite(out[i]))
            throw Error(ExitStatus::Unsupported, "",
                        fmt::format("glTF stores float32: {} component {} ({}) is out of range", name, i, values[i]));
    }
    return out;
}

// A FLOAT vertex attribute accessor; POSITION carries min and max, which
// the spec requires (3.7.2.1). Returns the accessor index.
static size_t add_attribute(Gltf& gltf, const std::vector<double>& values, int components, const char* name,
                            bool bounds) {
    const std::vector<float> data = to_float32(values, name);
    const size_t count = data.size() / components;
    static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    ordered_json accessor = {{"bufferView", add_buffer_view(gltf, data.data(), data.size() * 4, kArrayBuffer)},
                             {"componentType", kFloat},
                             {"count", count},
                             {"type", types[components]}};
    if (bounds) {
        std::vector<double> min(components, HUGE_VAL), max(components, -HUGE_VAL);
        for (size_t i = 0; i < data.size(); ++i) {
            min[i % components] = std::min(min[i % components], double(data[i]));
            max[i % components] = std::max(max[i % components], double(data[i]));
        }
        accessor["min"] = min;
        accessor["max"] = max;
    }
    gltf.accessors.push_back(std::move(accessor));
    return gltf.accessors.size() - 1;
}

// UNSIGNED_SHORT when every index fits below 65535, which the spec reserves
// (3.7.2.1: the maximum value of the component type must not be used).
static size_t add_indices(Gltf& gltf, const std::vector<uint32_t>& indices, size_t vertex_count) {
    size_t view;
    int type;
    if (vertex_count <= 65535) {
        std::vector<uint16_t> shorts(indices.begin(), indices.end());
        view = add_buffer_view(gltf, shorts.data(), shorts.size() * 2, kElementArrayBuffer);
        type = kUnsignedShort;
    } else {
        view = add_buffer_view(gltf, indices.data(), indices.size() * 4, kElementArrayBuffer);
        type = kUnsignedInt;
    }
    gltf.accessors.push_back(
        {{"bufferView", view}, {"componentType", type}, {"count", indices.size()}, {"type", "SCALAR"}});
    return gltf.accessors.size() - 1;
}

// glTF requires unit normals and tangents, tangent w = +-1 (spec 3.7.2.1).
// Vectors off by more than the validator's tolerance are normalised (zero
// vectors cannot be and stay); returns how many values changed.
static size_t make_unit(std::vector<double>& values, int stride) {
    size_t changed = 0;
    for (size_t i = 0; i < values.size(); i += stride) {
        double* v = &values[i];
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        bool fix = n > 0 && std::abs(n - 1) > 5e-4;
        if (fix)
            for (int k = 0; k < 3; ++k) v[k] /= n;
        if (stride == 4 && v[3] != 1 && v[3] != -1) {
            v[3] = v[3] < 0 ? -1 : 1;
            fix = true;
        }
        changed += fix;
    }
    return changed;
}

static ordered_json make_document(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag,
                                  std::string& bin) {
    ordered_json asset = {{"version", "2.0"}};
    if (!options.generator.empty()) asset["generator"] = options.generator;
    ordered_json doc = {{"asset", asset}, {"scene", 0}};
    if (mesh.face_count() == 0) {
        doc["scenes"] = ordered_json::array({ordered_json::object()});
        return doc;
    }
    if (size_t isolated = count_isolated_vertices(mesh))
        diag.warn(fmt::format("glTF keeps only vertices of faces: {} isolated vertices dropped", isolated));
    VertexArrays v = split_vertices(mesh);
    if (size_t changed = make_unit(v.normals, 3) + make_unit(v.tangents, 4))
        diag.warn(
            fmt::format("glTF requires unit normals and tangents: {} vertex normals/tangents normalised", changed));
    for (size_t i = 1; i < v.uvs.size(); i += 2) v.uvs[i] = 1.0 - v.uvs[i];  // glTF's v points down
    Gltf gltf;
    ordered_json attributes, node = {{"mesh", 0}}, primitive;
    size_t indices = 0;
    uint64_t fallback_bytes = 0;  // EXT_meshopt_compression's decoded views
    if (options.draco.gltf_extension) {
        primitive = add_draco_primitive(gltf.accessors, gltf.buffer_views, gltf.bin, v, options.draco);
        diag.note("Draco stores positions as float32");
    } else if (options.meshopt.enabled) {
        MeshoptPrimitive quantised = add_meshopt_primitive(gltf.accessors, gltf.buffer_views, gltf.bin,
                                                           fallback_bytes, v, options.meshopt, diag);
        attributes = std::move(quantised.attributes);
        indices = quantised.indices;
        node["translation"] = quantised.translation;
        node["scale"] = {quantised.scale, quantised.scale, quantised.scale};
    } else {
        attributes = {{"POSITION", add_attribute(gltf, v.positions, 3, "position", true)}};
        if (!v.normals.empty()) attributes["NORMAL"] = add_attribute(gltf, v.normals, 3, "normal", false);
        if (!v.tangents.empty()) attributes["TANGENT"] = add_attribute(gltf, v.tangents, 4, "tangent", false);
        if (!v.uvs.empty()) attributes["TEXCOORD_0"] = add_attribute(gltf, v.uvs, 2, "uv", false);
        indices = add_indices(gltf, v.triangles, v.vertex_count());
        diag.note("glTF stores float32: values rounded");
    }
    if (primitive.is_null()) primitive = {{"attributes", attributes}, {"indices", indices}, {"mode", 4}};
    doc["scenes"] = ordered_json::array({{{"nodes", ordered_json::array({0})}}});
    doc["nodes"] = ordered_json::array({node});
    doc["meshes"] = ordered_json::array({{{"primitives", ordered_json::array({primitive})}}});
    doc["accessors"] = std::move(gltf.accessors);
    doc["bufferViews"] = std::move(gltf.buffer_views);
    doc["buffers"] = ordered_json::array({{{"byteLength", gltf.bin.size()}}});
    if (options.draco.gltf_extension)
        finish_draco_document(doc);
    else if (options.meshopt.enabled)
        finish_meshopt_document(doc, fallback_bytes);
    bin = std::move(gltf.bin);
    return doc;
}

static std::string encode_base64(std::string_view bytes) {
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t group = 0;
        for (size_t k = 0; k < 3; ++k) group = (group << 8) | (k < n ? uint8_t(bytes[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out.push_back(k <= n ? alphabet[(group >> (18 - 6 * k)) & 63] : '=');
    }
    return out;
}

std::string write_gltf(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    std::string bin;
    ordered_json doc = make_document(mesh, options, diag, bin);
    if (doc.contains("buffers"))
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(bin);
    return doc.dump(1) + "\n";
}

static void append_u32(std::string& out, uint32_t value) {
    char bytes[4];
    std::memcpy(bytes, &value, 4);  // GLB is little-endian, as our hosts
    out.append(bytes, 4);
}

std::string write_glb(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    std::string bin;
    std::string text = make_document(mesh, options, diag, bin).dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');  // JSON chunk padded with spaces (4.4.3.1)
    const uint64_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
    if (total > UINT32_MAX)
        throw Error(ExitStatus::Unsupported, "", fmt::format("GLB limited to 4 GiB, this mesh needs {} bytes", total));
    std::string out;
    out.reserve(total);
    append_u32(out, kGlbMagic);
    append_u32(out, 2);
    append_u32(out, uint32_t(total));
    append_u32(out, uint32_t(text.size()));
    append_u32(out, kChunkJson);
    out += text;
    if (!bin.empty()) {  // already zero-padded to 4 bytes by add_buffer_view
        append_u32(out, uint32_t(bin.size()));
        append_u32(out, kChunkBin);
        out += bin;
    }
    return out;
}

}  // namespace meshtex::io
