// glTF 2.0 writers: .gltf (JSON with the buffer embedded as one base64
// data: URI, so the output is one file, or with MeshWriteOptions::external
// a .bin and image files beside it) and .glb (spec 4.4, images in the BIN
// chunk). One scene, one node, one mesh with one triangle primitive per
// material (faces grouped by material, in material order), all sharing one
// set of vertex attributes. Each distinct (position, uv, normal, tangent)
// corner tuple becomes one glTF vertex, numbered in order of first use
// (split_vertices), so the output is deterministic.
#include "draco_mesh.h"
#include "gltf_draco_writer.h"
#include "gltf_format.h"
#include "gltf_materials.h"
#include "gltf_meshopt_writer.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cassert>
#include <cmath>
#include <cstring>
#include <optional>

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
    ordered_json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target) view["target"] = target;   // 0: not vertex data (an image)
    gltf.buffer_views.push_back(std::move(view));
    return gltf.buffer_views.size() - 1;
}

// write_mesh_files refused values beyond float32's range before any writer.
static std::vector<float> to_float32(const std::vector<double>& values) {
    std::vector<float> out(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        out[i] = float(values[i]);
        assert(std::isfinite(out[i]));
    }
    return out;
}

// A FLOAT vertex attribute accessor; POSITION carries min and max, which
// the spec requires (3.7.2.1). Returns the accessor index.
static size_t add_attribute(Gltf& gltf, const std::vector<double>& values, int components, bool bounds) {
    const std::vector<float> data = to_float32(values);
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

// The triangles (as vertex indices) of each primitive: one group per
// material that faces use, in material order, or one group without one.
struct PrimitiveGroup {
    std::optional<size_t> material;
    std::vector<uint32_t> triangles;
};

static std::vector<PrimitiveGroup> group_by_material(const Mesh& mesh, const std::vector<uint32_t>& triangles) {
    if (mesh.face_material.empty()) return {{std::nullopt, triangles}};
    std::vector<PrimitiveGroup> groups(mesh.materials.size());
    for (size_t m = 0; m < groups.size(); ++m) groups[m].material = m;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t* t = triangles.data() + 3 * f;
        groups[mesh.face_material[f]].triangles.insert(groups[mesh.face_material[f]].triangles.end(), t, t + 3);
    }
    std::erase_if(groups, [](const PrimitiveGroup& g) { return g.triangles.empty(); });
    return groups;
}

// How a container stores the binary data and images.
enum class Container { Glb, EmbeddedGltf, ExternalGltf };

static ordered_json make_document(const Mesh& mesh, const MeshWriteOptions& options, Container container,
                                  Diagnostics& diag, std::string& bin, std::vector<SideFile>& side_files) {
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
    for (std::vector<double>* set : v.uv_sets())
        for (size_t i = 1; i < set->size(); i += 2) (*set)[i] = 1.0 - (*set)[i];  // glTF's v points down
    Gltf gltf;
    ordered_json node = {{"mesh", 0}};
    uint64_t fallback_bytes = 0;  // EXT_meshopt_compression's decoded views
    const std::vector<PrimitiveGroup> groups = group_by_material(mesh, v.triangles);
    ordered_json primitives = ordered_json::array();
    if (options.draco.gltf_extension || options.meshopt.enabled) {
        // A compressed primitive encodes its attributes and indices together:
        // one primitive over every triangle.
        ordered_json primitive;
        if (options.draco.gltf_extension) {
            primitive = add_draco_primitive(gltf.accessors, gltf.buffer_views, gltf.bin, v, options.draco);
            diag.note("Draco stores positions as float32");
        } else {
            MeshoptPrimitive quantised = add_meshopt_primitive(gltf.accessors, gltf.buffer_views, gltf.bin,
                                                               fallback_bytes, v, options.meshopt, diag);
            node["translation"] = quantised.translation;
            node["scale"] = {quantised.scale, quantised.scale, quantised.scale};
            primitive = {{"attributes", std::move(quantised.attributes)}, {"indices", quantised.indices}, {"mode", 4}};
        }
        if (groups.size() > 1)
            diag.warn(fmt::format("a compressed glTF mesh is written as one primitive: the faces of all {} "
                                  "materials get the first's",
                                  groups.size()));
        if (groups.front().material) primitive["material"] = *groups.front().material;
        primitives.push_back(std::move(primitive));
    } else {
        ordered_json attributes = {{"POSITION", add_attribute(gltf, v.positions, 3, true)}};
        if (!v.normals.empty()) attributes["NORMAL"] = add_attribute(gltf, v.normals, 3, false);
        if (!v.tangents.empty()) attributes["TANGENT"] = add_attribute(gltf, v.tangents, 4, false);
        if (!v.uvs.empty()) attributes["TEXCOORD_0"] = add_attribute(gltf, v.uvs, 2, false);
        for (size_t n = 1; n <= v.extra_uvs.size(); ++n)
            attributes[texcoord_name(n)] = add_attribute(gltf, v.extra_uvs[n - 1], 2, false);
        for (const PrimitiveGroup& group : groups) {
            ordered_json primitive = {{"attributes", attributes},
                                      {"indices", add_indices(gltf, group.triangles, v.vertex_count())}};
            if (group.material) primitive["material"] = *group.material;
            primitive["mode"] = 4;
            primitives.push_back(std::move(primitive));
        }
        diag.note("glTF stores float32: values rounded");
    }
    const std::string stem = file_stem(options.file_name);
    ImageFileNames names(stem);
    GltfImagePlacement placement;
    if (container == Container::ExternalGltf) {
        placement.names = &names;
        placement.files = &side_files;
    } else {
        placement.add_buffer_view = [&gltf](std::string_view bytes) {
            return add_buffer_view(gltf, bytes.data(), bytes.size(), 0);
        };
    }
    GltfMaterials materials = write_gltf_materials(mesh, placement, diag);
    if (!materials.extensions_used.empty()) doc["extensionsUsed"] = materials.extensions_used;
    doc["scenes"] = ordered_json::array({{{"nodes", ordered_json::array({0})}}});
    doc["nodes"] = ordered_json::array({node});
    doc["meshes"] = ordered_json::array({{{"primitives", primitives}}});
    for (auto [key, array] : {std::pair{"materials", &materials.materials}, {"textures", &materials.textures},
                              {"samplers", &materials.samplers}, {"images", &materials.images}})
        if (!array->empty()) doc[key] = std::move(*array);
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

MeshFiles write_gltf_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    if (options.external && options.file_name.empty())
        throw Error(ExitStatus::Usage, "",
                    "an external glTF buffer needs a file to go beside (MeshWriteOptions::file_name)")
            .naming({"MeshWriteOptions::file_name"});
    MeshFiles files;
    std::string bin;
    const Container container = options.external ? Container::ExternalGltf : Container::EmbeddedGltf;
    ordered_json doc = make_document(mesh, options, container, diag, bin, files.side_files);
    if (doc.contains("buffers")) {
        if (options.external) {
            const std::string name = file_stem(options.file_name) + ".bin";
            doc["buffers"][0]["uri"] = escape_uri(name);
            files.side_files.insert(files.side_files.begin(), {name, std::move(bin)});
        } else {
            doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(bin);
        }
    }
    files.bytes = doc.dump(1) + "\n";
    return files;
}

std::string write_gltf(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshWriteOptions embedded = options;
    embedded.file_name.clear();
    embedded.external = false;
    return write_gltf_files(mesh, embedded, diag).bytes;
}

static void append_u32(std::string& out, uint32_t value) {
    char bytes[4];
    std::memcpy(bytes, &value, 4);  // GLB is little-endian, as our hosts
    out.append(bytes, 4);
}

MeshFiles write_glb_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    std::string bin;
    std::vector<SideFile> none;
    std::string text = make_document(mesh, options, Container::Glb, diag, bin, none).dump();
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
    return {std::move(out), {}};
}

std::string write_glb(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    return write_glb_files(mesh, options, diag).bytes;
}

}  // namespace meshtex::io
