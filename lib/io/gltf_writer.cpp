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
#include <span>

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

// Elements per chunk of the parallel loops that fill the buffer.
constexpr size_t kGrain = size_t(1) << 16;

// Appends a new buffer view of `size` bytes, 4-byte aligned (spec 3.6.2.4),
// whose bytes fill(destination) writes in place; returns its index.
template <class Fill>
static size_t add_buffer_view(Gltf& gltf, size_t size, int target, Fill fill) {
    const size_t offset = gltf.bin.size();
    gltf.bin.resize((offset + size + 3) / 4 * 4, '\0');
    fill(gltf.bin.data() + offset);
    ordered_json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target) view["target"] = target;   // 0: not vertex data (an image)
    gltf.buffer_views.push_back(std::move(view));
    return gltf.buffer_views.size() - 1;
}

// A buffer view of `count` elements of type T, element i being convert(i),
// converted in parallel.
template <class T, class Convert>
static size_t add_converted_view(Gltf& gltf, size_t count, int target, Convert convert) {
    return add_buffer_view(gltf, count * sizeof(T), target, [&](char* out) {
        parallel_for(count, kGrain, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                const T value = convert(i);
                std::memcpy(out + i * sizeof(T), &value, sizeof(T));
            }
        });
    });
}

// A buffer view holding a copy of `bytes`.
static size_t add_buffer_view(Gltf& gltf, const void* bytes, size_t size, int target) {
    return add_buffer_view(gltf, size, target, [&](char* out) { std::memcpy(out, bytes, size); });
}

// Per component, the least and greatest float32 value of an attribute
// (get as in add_attribute). Reduced over fixed chunks in order, so of
// equal values (0 and -0) the first one wins, as in a single pass.
struct Bounds {
    std::vector<double> min, max;
};

template <class Get>
static Bounds float32_bounds(size_t vertices, int components, const Get& get) {
    const size_t n = size_t(components);
    const Bounds none{std::vector<double>(n, HUGE_VAL), std::vector<double>(n, -HUGE_VAL)};
    return parallel_reduce(
        vertices, kGrain, none,
        [&](size_t begin, size_t end) {
            Bounds b = none;
            double v[4] = {};
            for (size_t i = begin; i < end; ++i) {
                get(i, v);
                for (size_t k = 0; k < n; ++k) {
                    const double value = float(v[k]);
                    b.min[k] = std::min(b.min[k], value), b.max[k] = std::max(b.max[k], value);
                }
            }
            return b;
        },
        [n](Bounds a, const Bounds& b) {
            for (size_t k = 0; k < n; ++k)
                a.min[k] = std::min(a.min[k], b.min[k]), a.max[k] = std::max(a.max[k], b.max[k]);
            return a;
        });
}

// A FLOAT vertex attribute accessor: get(vertex, out) writes the
// `components` values of each of `vertices` vertices, in double, to out[0..3];
// converted into the buffer in parallel. POSITION carries min and max, which
// the spec requires (3.7.2.1). Returns the accessor index.
template <class Get>
static size_t add_attribute(Gltf& gltf, size_t vertices, int components, bool bounds, const Get& get) {
    static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const size_t n = size_t(components);
    const size_t view = add_buffer_view(gltf, vertices * n * 4, kArrayBuffer, [&](char* out) {
        parallel_for(vertices, kGrain, [&](size_t begin, size_t end) {
            double v[4] = {};
            for (size_t i = begin; i < end; ++i) {
                get(i, v);
                for (size_t k = 0; k < n; ++k) {
                    // write_mesh_files refused values beyond float32's range before any writer.
                    const float value = float(v[k]);
                    assert(std::isfinite(value));
                    std::memcpy(out + (i * n + k) * 4, &value, 4);
                }
            }
        });
    });
    ordered_json accessor = {
        {"bufferView", view}, {"componentType", kFloat}, {"count", vertices}, {"type", types[components]}};
    if (bounds) {
        Bounds b = float32_bounds(vertices, components, get);
        accessor["min"] = b.min;
        accessor["max"] = b.max;
    }
    gltf.accessors.push_back(std::move(accessor));
    return gltf.accessors.size() - 1;
}

// UNSIGNED_SHORT when every index fits below 65535, which the spec reserves
// (3.7.2.1: the maximum value of the component type must not be used).
static size_t add_indices(Gltf& gltf, std::span<const uint32_t> indices, size_t vertex_count) {
    size_t view;
    int type;
    if (vertex_count <= 65535) {
        view = add_converted_view<uint16_t>(gltf, indices.size(), kElementArrayBuffer,
                                            [&](size_t i) { return uint16_t(indices[i]); });
        type = kUnsignedShort;
    } else {
        view = add_converted_view<uint32_t>(gltf, indices.size(), kElementArrayBuffer,
                                            [&](size_t i) { return indices[i]; });
        type = kUnsignedInt;
    }
    gltf.accessors.push_back(
        {{"bufferView", view}, {"componentType", type}, {"count", indices.size()}, {"type", "SCALAR"}});
    return gltf.accessors.size() - 1;
}

// glTF requires unit normals and tangents, tangent w = +-1 (spec 3.7.2.1).
// A vector (3 values, or 4 with w) off by more than the validator's
// tolerance is normalised (a zero vector cannot be and stays); returns
// whether it changed.
static bool make_unit(double* v, int stride) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    bool fix = n > 0 && std::abs(n - 1) > 5e-4;
    if (fix)
        for (int k = 0; k < 3; ++k) v[k] /= n;
    if (stride == 4 && v[3] != 1 && v[3] != -1) {
        v[3] = v[3] < 0 ? -1 : 1;
        fix = true;
    }
    return fix;
}

// make_unit on every vector of `values`; returns how many changed.
static size_t make_unit(std::vector<double>& values, int stride) {
    size_t changed = 0;
    for (size_t i = 0; i < values.size(); i += stride) changed += make_unit(&values[i], stride);
    return changed;
}

// The triangles (as vertex indices) of each primitive: one group per
// material that faces use, in material order, or without materials one
// group of every triangle, a view of the caller's array (no copy).
struct PrimitiveGroup {
    std::optional<size_t> material;
    std::vector<uint32_t> gathered;         // a material's triangles
    std::span<const uint32_t> triangles;    // `gathered`, or every triangle
};

// The views are set last: a group's move keeps `gathered`'s buffer, so the
// returned groups (moved, never copied) stay valid.
static std::vector<PrimitiveGroup> group_by_material(const Mesh& mesh, std::span<const uint32_t> triangles) {
    std::vector<PrimitiveGroup> groups;
    if (mesh.face_material.empty()) {
        groups.push_back({std::nullopt, {}, triangles});
        return groups;
    }
    groups.resize(mesh.materials.size());
    for (size_t m = 0; m < groups.size(); ++m) groups[m].material = m;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t* t = triangles.data() + 3 * f;
        groups[mesh.face_material[f]].gathered.insert(groups[mesh.face_material[f]].gathered.end(), t, t + 3);
    }
    std::erase_if(groups, [](const PrimitiveGroup& g) { return g.gathered.empty(); });
    for (PrimitiveGroup& group : groups) group.triangles = group.gathered;
    return groups;
}

// How a container stores the binary data and images.
enum class Container { Glb, EmbeddedGltf, ExternalGltf };

static void warn_made_unit(Diagnostics& diag, size_t changed) {
    if (changed)
        diag.warn(
            fmt::format("glTF requires unit normals and tangents: {} vertex normals/tangents normalised", changed));
}

// A compressed primitive encodes its attributes and indices together: one
// primitive over every triangle, from the mesh de-indexed into vertex
// arrays, which the encoders take.
static ordered_json compressed_primitive(const Mesh& mesh, const MeshWriteOptions& options, Gltf& gltf,
                                         ordered_json& node, uint64_t& fallback_bytes, Diagnostics& diag) {
    VertexArrays v = split_vertices(mesh);
    warn_made_unit(diag, make_unit(v.normals, 3) + make_unit(v.tangents, 4));
    for (std::vector<double>* set : v.uv_sets())
        for (size_t i = 1; i < set->size(); i += 2) (*set)[i] = 1.0 - (*set)[i];  // glTF's v points down
    const std::vector<PrimitiveGroup> groups = group_by_material(mesh, v.triangles);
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
    return primitive;
}

// The glTF vertices of a mesh, its corner points, read straight from the
// mesh with what glTF asks of each channel applied on the way: unit normals
// and tangents (make_unit), v pointing down. Each getter writes one
// vertex's components, in double, to `out`.
struct GltfVertices {
    const Mesh& mesh;
    const CornerPoints& points;

    size_t count() const { return points.point_count(); }
    // Slot 0 of the points' tuples is the position, then corner_channels' order.
    const double* value(const Channel& channel, size_t slot, size_t vertex) const {
        return channel.value(points.index(vertex, slot));
    }
    void position(size_t vertex, double* out) const {
        const Vec3& p = mesh.positions[points.index(vertex, 0)];
        out[0] = p.x, out[1] = p.y, out[2] = p.z;
    }
    // These return whether make_unit changed the vector.
    bool normal(size_t vertex, double* out) const {
        std::copy_n(value(mesh.normal, 2, vertex), 3, out);
        return make_unit(out, 3);
    }
    bool tangent(size_t vertex, double* out) const {
        std::copy_n(value(mesh.tangent, 3, vertex), 4, out);
        return make_unit(out, 4);
    }
    void uv(size_t set, size_t vertex, double* out) const {
        const double* t = value(uv_set(mesh, set), set == 0 ? 1 : 3 + set, vertex);
        out[0] = t[0], out[1] = 1.0 - t[1];   // glTF's v points down
    }

    // The normals and tangents make_unit changes.
    size_t made_unit() const {
        return parallel_reduce(
            count(), kGrain, size_t(0),
            [&](size_t begin, size_t end) {
                size_t changed = 0;
                double v[4] = {};
                for (size_t i = begin; i < end; ++i)
                    changed += (mesh.normal.present() && normal(i, v)) + (mesh.tangent.present() && tangent(i, v));
                return changed;
            },
            [](size_t a, size_t b) { return a + b; });
    }
};

// Plain primitives, one per material, sharing one set of attributes, which
// are converted from the mesh into the buffer in parallel: no de-indexed
// copy of the mesh, whose allocation one thread would zero.
static ordered_json plain_primitives(const Mesh& mesh, Gltf& gltf, Diagnostics& diag) {
    const CornerPoints points = find_corner_points(mesh);
    const GltfVertices v{mesh, points};
    const size_t n = v.count();
    warn_made_unit(diag, v.made_unit());
    // One allocation for the vertex data and indices: growing the buffer
    // view by view would copy it again at every doubling.
    const size_t floats =
        3 + (mesh.normal.present() ? 3 : 0) + (mesh.tangent.present() ? 4 : 0) + 2 * uv_set_count(mesh);
    gltf.bin.reserve(4 * (n * floats + mesh.corner_count() + 5 + mesh.extra_uvs.size() + mesh.materials.size()));
    ordered_json attributes = {
        {"POSITION", add_attribute(gltf, n, 3, true, [&](size_t i, double* out) { v.position(i, out); })}};
    if (mesh.normal.present())
        attributes["NORMAL"] = add_attribute(gltf, n, 3, false, [&](size_t i, double* out) { v.normal(i, out); });
    if (mesh.tangent.present())
        attributes["TANGENT"] = add_attribute(gltf, n, 4, false, [&](size_t i, double* out) { v.tangent(i, out); });
    for (size_t set = 0; set < uv_set_count(mesh); ++set)
        attributes[texcoord_name(set)] =
            add_attribute(gltf, n, 2, false, [&](size_t i, double* out) { v.uv(set, i, out); });
    ordered_json primitives = ordered_json::array();
    for (const PrimitiveGroup& group : group_by_material(mesh, points.point_of_corner)) {
        ordered_json primitive = {{"attributes", attributes}, {"indices", add_indices(gltf, group.triangles, n)}};
        if (group.material) primitive["material"] = *group.material;
        primitive["mode"] = 4;
        primitives.push_back(std::move(primitive));
    }
    diag.note("glTF stores float32: values rounded");
    return primitives;
}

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
    Gltf gltf;
    ordered_json node = {{"mesh", 0}};
    uint64_t fallback_bytes = 0;  // EXT_meshopt_compression's decoded views
    ordered_json primitives = ordered_json::array();
    if (options.draco.gltf_extension || options.meshopt.enabled)
        primitives.push_back(compressed_primitive(mesh, options, gltf, node, fallback_bytes, diag));
    else
        primitives = plain_primitives(mesh, gltf, diag);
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
