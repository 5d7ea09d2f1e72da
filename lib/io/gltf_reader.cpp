// glTF 2.0 reader for both containers: .gltf (JSON; buffers as base64 data:
// URIs or external files) and .glb (binary, spec section 4.4).
//
// Parsed with nlohmann::json rather than tinygltf: libdraco.so.7 exports
// tinygltf functions, so linking Debian's libtinygltf as well would resolve
// them by interposition to whichever copy the loader finds first.
//
// The default scene's nodes are walked and the triangle primitives of the
// meshes they reference merged into one Mesh, with node transforms applied.
// glTF duplicates vertices at seams; weld_vertices joins bit-identical
// positions and keeps the other channels per corner, so seams stay seams.
// glTF's v axis points down (spec 3.7.2.1), ours up: v is flipped.
#include "draco_mesh.h"
#include "gltf_accessor.h"
#include "gltf_extensions.h"
#include "gltf_format.h"
#include "gltf_meshopt.h"
#include "gltf_texture_transform.h"
#include "text_scanner.h"

#include <draco/compression/decode.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>

namespace meshtex::io {

namespace {

using json = nlohmann::json;

using namespace gltf;
constexpr uint64_t kMaxInteger = uint64_t(1) << 53;  // exact in a JSON number
// Instancing multiplies a mesh: the instances after a mesh's first may add
// at most this many vertices plus corners per input byte (a float VEC3 is 12
// bytes), so a small file cannot demand a huge allocation.
constexpr uint64_t kMaxInstancedPerByte = 16;

struct Document {
    const MeshReadOptions& options;
    json root;
    std::optional<std::string_view> glb_bin;
    std::map<uint64_t, std::string> loaded_buffers;  // decoded data: URIs and external files
    uint64_t input_bytes = 0;
    std::map<uint64_t, std::string> decoded_views;  // EXT_meshopt_compression buffer views
    uint64_t decoded_bytes = 0;
    std::set<std::string> uv_transforms;           // textureInfos whose KHR_texture_transform moved the UVs
    std::set<std::string> uv_transform_conflicts;  // materials whose textures transform TEXCOORD_0 differently
};

struct BufferView {
    std::string_view bytes;
    uint64_t stride = 0;         // 0: tightly packed
    uint64_t buffer_offset = 0;  // where `bytes` starts in its buffer
};

// An accessor located in its buffer view, every element inside it.
struct Accessor {
    std::string_view bytes;  // from the first element
    uint64_t count = 0, stride = 0;
    int component_type = 0, components = 0;
    bool normalized = false;
};

using Matrix = std::array<double, 16>;  // column-major, as glTF's node.matrix
constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

struct Instance {
    uint64_t mesh;
    Matrix world;
};

}  // namespace

[[noreturn]] static void unsupported(const MeshReadOptions& options, const std::string& what,
                                     const std::string& where) {
    throw Error(ExitStatus::Unsupported, options.name, what, where);
}

static uint32_t load_u32(std::string_view bytes, size_t offset) {
    uint32_t value;  // glTF is little-endian, as every host we build for
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
}

// ---------------------------------------------------------------------------
// Containers

struct GlbChunks {
    std::string_view json;
    size_t json_offset = 0;
    std::optional<std::string_view> bin;
};

// Splits a GLB into its JSON and BIN chunks (spec 4.4.3), checking every
// length against the file: chunks 4-byte aligned, the header's total exact.
static GlbChunks split_glb(std::string_view bytes, const MeshReadOptions& options) {
    if (bytes.size() < 12) fail(options, fmt::format("GLB header truncated: {} of 12 bytes", bytes.size()), "byte 0");
    if (load_u32(bytes, 0) != kGlbMagic) fail(options, "not a GLB file (bad magic)", "byte 0");
    if (uint32_t version = load_u32(bytes, 4); version != 2)
        unsupported(options, fmt::format("GLB version {} is not supported (glTF 2.0 only)", version), "byte 4");
    if (uint32_t length = load_u32(bytes, 8); length != bytes.size())
        fail(options, fmt::format("GLB header gives length {}, the file has {} bytes", length, bytes.size()), "byte 8");
    GlbChunks chunks;
    size_t offset = 12;
    for (int index = 0; offset < bytes.size(); ++index) {
        if (bytes.size() - offset < 8) fail(options, "GLB chunk header truncated", fmt::format("byte {}", offset));
        const uint32_t length = load_u32(bytes, offset), type = load_u32(bytes, offset + 4);
        if (length % 4 != 0)
            fail(options, fmt::format("GLB chunk length {} is not a multiple of 4", length),
                 fmt::format("byte {}", offset));
        if (length > bytes.size() - offset - 8)
            fail(options, fmt::format("GLB chunk of {} bytes exceeds the file", length),
                 fmt::format("byte {}", offset));
        std::string_view data = bytes.substr(offset + 8, length);
        if (index == 0) {
            if (type != kChunkJson)
                fail(options, "the first GLB chunk is not JSON", fmt::format("byte {}", offset + 4));
            chunks.json = data;
            chunks.json_offset = offset + 8;
        } else if (type == kChunkBin) {
            if (index != 1) fail(options, "the GLB BIN chunk is not the second chunk", fmt::format("byte {}", offset));
            chunks.bin = data;
        }  // other chunk types are skipped, as the spec requires
        offset += 8 + size_t(length);
    }
    if (chunks.json.empty()) fail(options, "GLB has no JSON chunk", "byte 12");
    return chunks;
}

static json parse_json(std::string_view text, size_t offset, const MeshReadOptions& options) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ...: why"
        fail(options, "invalid JSON: " + what.substr(what.find(']') + 2), fmt::format("byte {}", offset + e.byte));
    } catch (const json::exception& e) {
        std::string what = e.what();
        fail(options, "invalid JSON: " + what.substr(what.find(']') + 2), fmt::format("byte {}", offset));
    }
}

// ---------------------------------------------------------------------------
// JSON access with locations

static const json* member(const json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

static uint64_t get_uint(const Document& doc, const json& object, const char* key, const std::string& where,
                         std::optional<uint64_t> fallback = std::nullopt) {
    const json* value = member(object, key);
    if (!value) {
        if (fallback) return *fallback;
        fail(doc.options, fmt::format("\"{}\" is missing", key), where);
    }
    if (value->is_number_unsigned() && value->get<uint64_t>() <= kMaxInteger) return value->get<uint64_t>();
    if (value->is_number_float()) {  // 3.0 for 3: tolerated
        double d = value->get<double>();
        if (d >= 0 && d <= double(kMaxInteger) && d == std::floor(d)) return uint64_t(d);
    }
    fail(doc.options, fmt::format("\"{}\" must be a non-negative integer", key), where + "/" + key);
}

static std::optional<std::string> get_string(const Document& doc, const json& object, const char* key,
                                             const std::string& where) {
    const json* value = member(object, key);
    if (!value) return std::nullopt;
    if (!value->is_string()) fail(doc.options, fmt::format("\"{}\" must be a string", key), where + "/" + key);
    return value->get<std::string>();
}

static double get_number(const Document& doc, const json& value, const std::string& where) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(doc.options, "expected a finite number", where);
    return value.get<double>();
}

// Element `index` of the top-level array `name`, which must be an object.
static const json& element(const Document& doc, const char* name, uint64_t index, const std::string& referrer) {
    const json* array = member(doc.root, name);
    if (!array || !array->is_array() || index >= array->size())
        fail(doc.options, fmt::format("refers to /{}/{}, which does not exist", name, index), referrer);
    const json& item = (*array)[index];
    if (!item.is_object()) fail(doc.options, "must be an object", fmt::format("/{}/{}", name, index));
    return item;
}

static size_t array_size(const Document& doc, const char* name) {
    const json* array = member(doc.root, name);
    if (!array) return 0;
    if (!array->is_array()) fail(doc.options, "must be an array", std::string("/") + name);
    return array->size();
}

static void check_asset(const Document& doc) {
    if (!doc.root.is_object()) fail(doc.options, "the JSON is not an object (not a glTF file)");
    const json* asset = member(doc.root, "asset");
    if (!asset || !asset->is_object()) fail(doc.options, "no \"asset\" object (not a glTF 2.0 file)", "/asset");
    std::optional<std::string> version = get_string(doc, *asset, "version", "/asset");
    if (!version) fail(doc.options, "\"version\" is missing", "/asset");
    if (version->substr(0, version->find('.')) != "2")
        unsupported(doc.options, fmt::format("glTF version {} is not supported (2.x only)", *version),
                    "/asset/version");
}

// ---------------------------------------------------------------------------
// Buffers, buffer views, accessors (spec 3.6)

// RFC 4648 base64 with optional padding; nullopt on any other character.
static std::optional<std::string> decode_base64(std::string_view text) {
    static constexpr auto table = [] {
        std::array<int8_t, 256> t{};
        t.fill(-1);
        const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i) t[uint8_t(alphabet[i])] = int8_t(i);
        return t;
    }();
    size_t padding = 0;
    while (padding < 2 && text.size() > padding && text[text.size() - 1 - padding] == '=') ++padding;
    if ((padding && text.size() % 4) || text.size() % 4 == 1) return std::nullopt;
    text.remove_suffix(padding);
    std::string out;
    out.reserve(text.size() / 4 * 3 + 2);
    uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        int value = table[uint8_t(c)];
        if (value < 0) return std::nullopt;
        bits = (bits << 6) | uint32_t(value);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(char((bits >> count) & 0xFF));
        }
    }
    return out;
}

// %XX escapes of a relative URI reference decoded (RFC 3986 section 2.1).
static std::optional<std::string> decode_percent(std::string_view uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out.push_back(uri[i]);
            continue;
        }
        unsigned value = 0;
        if (i + 2 >= uri.size() ||
            std::from_chars(uri.data() + i + 1, uri.data() + i + 3, value, 16).ptr != uri.data() + i + 3)
            return std::nullopt;
        out.push_back(char(value));
        i += 2;
    }
    return out;
}

// The bytes of an external or data: URI buffer.
static std::string load_uri(Document& doc, const std::string& uri, const std::string& where) {
    if (uri.rfind("data:", 0) == 0) {
        size_t comma = uri.find(',');
        if (comma == std::string::npos || comma < 7 || uri.compare(comma - 7, 7, ";base64") != 0)
            unsupported(doc.options, "data: URI buffers must be base64", where + "/uri");
        std::optional<std::string> data = decode_base64(std::string_view(uri).substr(comma + 1));
        if (!data) fail(doc.options, "invalid base64 in data: URI", where + "/uri");
        return std::move(*data);
    }
    size_t colon = uri.find(':');
    if (colon != std::string::npos && colon < uri.find('/'))
        unsupported(doc.options, fmt::format("buffer URI scheme of '{}' is not supported", uri), where + "/uri");
    if (!doc.options.load_resource)
        unsupported(doc.options, fmt::format("external buffer '{}' cannot be loaded here", uri), where + "/uri");
    std::optional<std::string> path = decode_percent(uri);
    if (!path) fail(doc.options, fmt::format("invalid %-escape in URI '{}'", uri), where + "/uri");
    std::string data = doc.options.load_resource(*path);
    doc.input_bytes += data.size();
    return data;
}

static std::string_view buffer_bytes(Document& doc, uint64_t index, const std::string& referrer) {
    const std::string where = fmt::format("/buffers/{}", index);
    const json& buffer = element(doc, "buffers", index, referrer);
    const uint64_t length = get_uint(doc, buffer, "byteLength", where);
    std::string_view data;
    if (auto loaded = doc.loaded_buffers.find(index); loaded != doc.loaded_buffers.end()) {
        data = loaded->second;
    } else if (std::optional<std::string> uri = get_string(doc, buffer, "uri", where)) {
        data = doc.loaded_buffers[index] = load_uri(doc, *uri, where);
    } else {
        if (index != 0 || !doc.glb_bin) {
            const json* extensions = member(buffer, "extensions");
            if (extensions && member(*extensions, "EXT_meshopt_compression"))
                fail(doc.options, "an EXT_meshopt_compression fallback buffer, which holds no data, is read", referrer);
            fail(doc.options, "buffer has no uri and there is no GLB BIN chunk", where);
        }
        data = *doc.glb_bin;
    }
    if (length > data.size())
        fail(doc.options, fmt::format("byteLength {} exceeds the {} bytes of data", length, data.size()), where);
    return data.substr(0, length);
}

// EXT_meshopt_compression: a view's bytes decoded from the range its
// extension names (its own buffer may be a fallback that holds no data),
// once per view. The decoded bytes of all views together are bounded by the
// codec's best ratio, so views sharing one compressed range cannot
// multiply the input.
static std::string_view meshopt_bytes(Document& doc, uint64_t index, const json& extension, uint64_t length,
                                      const std::string& where) {
    if (auto found = doc.decoded_views.find(index); found != doc.decoded_views.end()) return found->second;
    const uint64_t buffer = get_uint(doc, extension, "buffer", where);
    const uint64_t offset = get_uint(doc, extension, "byteOffset", where, 0);
    const uint64_t size = get_uint(doc, extension, "byteLength", where);
    std::string_view data = buffer_bytes(doc, buffer, where);
    if (offset > data.size() || size > data.size() - offset)
        fail(doc.options,
             fmt::format("bytes {}..{} exceed buffer {} of {} bytes", offset, offset + size, buffer, data.size()),
             where);
    std::optional<std::string> mode = get_string(doc, extension, "mode", where);
    if (!mode) fail(doc.options, "\"mode\" is missing", where);
    const gltf::MeshoptView view{data.substr(offset, size), get_uint(doc, extension, "count", where),
                                 get_uint(doc, extension, "byteStride", where), *mode,
                                 get_string(doc, extension, "filter", where).value_or("NONE")};
    std::string decoded = gltf::decode_meshopt(view, doc.options, where);
    if (decoded.size() > length)
        fail(doc.options,
             fmt::format("decodes to {} bytes, more than the buffer view's byteLength {}", decoded.size(), length),
             where);
    if ((doc.decoded_bytes += decoded.size()) > gltf::kMeshoptMaxRatio * doc.input_bytes + 4096)
        fail(doc.options,
             fmt::format("the compressed views decode to more than {} bytes from {} input bytes", doc.decoded_bytes,
                         doc.input_bytes),
             where);
    return doc.decoded_views[index] = std::move(decoded);
}

static BufferView buffer_view(Document& doc, uint64_t index, const std::string& referrer) {
    const std::string where = fmt::format("/bufferViews/{}", index);
    const json& view = element(doc, "bufferViews", index, referrer);
    const uint64_t buffer = get_uint(doc, view, "buffer", where);
    const uint64_t offset = get_uint(doc, view, "byteOffset", where, 0);
    const uint64_t length = get_uint(doc, view, "byteLength", where);
    const uint64_t stride = get_uint(doc, view, "byteStride", where, 0);
    if (member(view, "byteStride") && (stride < 4 || stride > 252 || stride % 4))
        fail(doc.options, fmt::format("byteStride {} is not a multiple of 4 in 4..252", stride), where + "/byteStride");
    const json* extensions = member(view, "extensions");
    if (const json* meshopt = extensions ? member(*extensions, "EXT_meshopt_compression") : nullptr)
        return {meshopt_bytes(doc, index, *meshopt, length, where + "/extensions/EXT_meshopt_compression"), stride,
                offset};
    std::string_view data = buffer_bytes(doc, buffer, where);
    if (offset > data.size() || length > data.size() - offset)
        fail(doc.options,
             fmt::format("bytes {}..{} exceed buffer {} of {} bytes", offset, offset + length, buffer, data.size()),
             where);
    return {data.substr(offset, length), stride, offset};
}

static int type_components(const std::string& type) {
    static const std::pair<const char*, int> types[] = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                        {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
    for (auto [name, components] : types)
        if (type == name) return components;
    return 0;
}

static Accessor locate_accessor(Document& doc, uint64_t index, const std::string& referrer, int components) {
    const std::string where = fmt::format("/accessors/{}", index);
    const json& accessor = element(doc, "accessors", index, referrer);
    if (member(accessor, "sparse")) unsupported(doc.options, "sparse accessors are not supported", where + "/sparse");
    Accessor a;
    a.count = get_uint(doc, accessor, "count", where);
    if (a.count == 0) fail(doc.options, "count must be at least 1", where + "/count");
    a.component_type = int(std::min<uint64_t>(get_uint(doc, accessor, "componentType", where), 1 << 30));
    const int size = component_size(a.component_type);
    if (size == 0)
        fail(doc.options, fmt::format("unknown componentType {}", a.component_type), where + "/componentType");
    std::string type = get_string(doc, accessor, "type", where).value_or("");
    a.components = type_components(type);
    if (a.components != components)
        fail(doc.options, fmt::format("type '{}' where {} components are expected", type, components), where + "/type");
    if (const json* normalized = member(accessor, "normalized")) {
        if (!normalized->is_boolean()) fail(doc.options, "must be a boolean", where + "/normalized");
        a.normalized = normalized->get<bool>();
    }
    if (!member(accessor, "bufferView"))
        unsupported(doc.options, "accessors without a bufferView (all zeros) are not supported", where);
    const BufferView view = buffer_view(doc, get_uint(doc, accessor, "bufferView", where), where);
    const uint64_t offset = get_uint(doc, accessor, "byteOffset", where, 0);
    const uint64_t element_size = uint64_t(size) * components;
    a.stride = view.stride ? view.stride : element_size;
    if (a.stride < element_size)
        fail(doc.options, fmt::format("byteStride {} is less than the {}-byte element", a.stride, element_size), where);
    if ((view.buffer_offset + offset) % size)
        fail(doc.options, fmt::format("data is not aligned to its {}-byte components", size), where + "/byteOffset");
    // Spec 3.6.2.4: the last element must end inside the buffer view. count
    // and offset are at most 2^53, the stride at most 252: no overflow.
    const uint64_t end = offset + (a.count - 1) * a.stride + element_size;
    if (offset > view.bytes.size() || end > view.bytes.size())
        fail(doc.options,
             fmt::format("{} elements from byte {} need {} bytes, the buffer view has {}", a.count, offset, end,
                         view.bytes.size()),
             where);
    a.bytes = view.bytes.substr(offset);
    return a;
}

static void normalize(double* v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n > 0)
        for (int k = 0; k < 3; ++k) v[k] /= n;
}

// A vertex attribute of a component type attribute_type_allowed accepts
// for `semantic` (float, or the integers of KHR_mesh_quantization).
static std::vector<double> read_attribute(Document& doc, uint64_t index, const std::string& referrer,
                                          const char* semantic, int components) {
    const Accessor a = locate_accessor(doc, index, referrer, components);
    if (!attribute_type_allowed(semantic, a.component_type, a.normalized))
        unsupported(doc.options,
                    fmt::format("{} with componentType {} ({}) is not supported", semantic, a.component_type,
                                component_type_name(a.component_type, a.normalized)),
                    fmt::format("/accessors/{}", index));
    const int size = component_size(a.component_type);
    std::vector<double> values(a.count * components);
    for (uint64_t i = 0; i < a.count; ++i)
        for (int k = 0; k < components; ++k)
            values[i * components + k] =
                component_value(a.bytes.data() + i * a.stride + k * size, a.component_type, a.normalized);
    // Quantised unit vectors are off unit length by up to the grid step.
    if (a.component_type != kFloat && (std::strcmp(semantic, "NORMAL") == 0 || std::strcmp(semantic, "TANGENT") == 0))
        for (size_t i = 0; i < values.size(); i += components) normalize(&values[i]);
    return values;
}

static std::vector<uint32_t> read_indices(Document& doc, uint64_t index, const std::string& referrer) {
    const Accessor a = locate_accessor(doc, index, referrer, 1);
    if ((a.component_type != 5121 && a.component_type != 5123 && a.component_type != 5125) || a.normalized)
        fail(doc.options,
             fmt::format("indices must be unsigned byte, short or int, not componentType {}", a.component_type),
             fmt::format("/accessors/{}", index));
    std::vector<uint32_t> indices(a.count);
    for (uint64_t i = 0; i < a.count; ++i)
        indices[i] = uint32_t(component_value(a.bytes.data() + i * a.stride, a.component_type, false));
    return indices;
}

// ---------------------------------------------------------------------------
// Primitives

static const char* mode_name(uint64_t mode) {
    static const char* names[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode < 7 ? names[mode] : "unknown";
}

// The UV sets a primitive's attributes hold: TEXCOORD_0, 1, ... up to the
// first missing one (a later set without its predecessors is not read).
static size_t primitive_uv_sets(const json& attributes) {
    size_t n = 0;
    while (member(attributes, texcoord_name(n).c_str())) ++n;
    return n;
}

static bool is_read_uv_set(const json& attributes, const std::string& semantic) {
    for (size_t n = 0, count = primitive_uv_sets(attributes); n < count; ++n)
        if (semantic == texcoord_name(n)) return true;
    return false;
}

// KHR_draco_mesh_compression: the primitive's data is one Draco mesh in a
// buffer view, its attributes named by unique id in the extension.
static VertexArrays read_draco_primitive(Document& doc, const json& extension, const std::string& where) {
    const BufferView view = buffer_view(doc, get_uint(doc, extension, "bufferView", where), where);
    const json* ids = member(extension, "attributes");
    if (!ids || !ids->is_object()) fail(doc.options, "\"attributes\" must be an object", where);
    draco::DecoderBuffer buffer;
    buffer.Init(view.bytes.data(), view.bytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) fail(doc.options, "Draco: " + decoded.status().error_msg_string(), where);
    const draco::Mesh& mesh = *decoded.value();
    auto attribute = [&](const char* semantic) -> const draco::PointAttribute* {
        if (!member(*ids, semantic)) return nullptr;
        const uint64_t id = get_uint(doc, *ids, semantic, where + "/attributes");
        const draco::PointAttribute* found = id <= UINT32_MAX ? mesh.GetAttributeByUniqueId(uint32_t(id)) : nullptr;
        if (!found) fail(doc.options, fmt::format("the Draco data has no attribute {} for {}", id, semantic), where);
        return found;
    };
    DracoAttributes attributes{attribute("POSITION"), attribute("TEXCOORD_0"), attribute("NORMAL"),
                               attribute("TANGENT"), {}};
    for (size_t n = 1; n < primitive_uv_sets(*ids); ++n) attributes.extra_uvs.push_back(attribute(texcoord_name(n).c_str()));
    return vertex_arrays_from_draco(mesh, attributes, doc.options, where);
}

static VertexArrays read_accessor_primitive(Document& doc, const json& attributes, const json& primitive,
                                            const std::string& where) {
    const std::string at = where + "/attributes";
    VertexArrays v;
    v.positions = read_attribute(doc, get_uint(doc, attributes, "POSITION", at), at, "POSITION", 3);
    const size_t count = v.vertex_count();
    auto optional_attribute = [&](const char* semantic, int components) {
        std::vector<double> values;
        if (!member(attributes, semantic)) return values;
        values = read_attribute(doc, get_uint(doc, attributes, semantic, at), at, semantic, components);
        if (values.size() != count * components)
            fail(doc.options, fmt::format("{} has {} values, POSITION {}", semantic, values.size() / components, count),
                 at + "/" + semantic);
        return values;
    };
    v.normals = optional_attribute("NORMAL", 3);
    v.tangents = optional_attribute("TANGENT", 4);
    v.uvs = optional_attribute("TEXCOORD_0", 2);
    for (size_t n = 1; n < primitive_uv_sets(attributes); ++n) v.extra_uvs.push_back(optional_attribute(texcoord_name(n).c_str(), 2));
    if (member(primitive, "indices")) {
        v.triangles = read_indices(doc, get_uint(doc, primitive, "indices", where), where);
    } else {
        v.triangles.resize(count);
        for (size_t i = 0; i < count; ++i) v.triangles[i] = uint32_t(i);
    }
    for (size_t i = 0; i < v.triangles.size(); ++i)
        if (v.triangles[i] >= count)
            fail(doc.options, fmt::format("index {} at {} is out of range ({} vertices)", v.triangles[i], i, count),
                 where + "/indices");
    return v;
}

// KHR_texture_transform on the material's textures that sample TEXCOORD_`set`,
// applied to the UVs (meshtex has no texture transform); reported once per
// textureInfo by read_gltf.
static void apply_material_uv_transform(Document& doc, const json& primitive, size_t set, std::vector<double>& uvs) {
    std::string where;
    bool disagree = false;
    std::optional<TextureTransform> transform =
        find_texcoord_transform(doc.root, primitive, set, doc.options, where, disagree);
    if (transform) {
        apply_texture_transform(*transform, uvs);
        doc.uv_transforms.insert(where);
    }
    if (disagree) doc.uv_transform_conflicts.insert(where.substr(0, where.find('/', 1)));
}

static VertexArrays read_primitive(Document& doc, const json& primitive, const std::string& where,
                                   std::set<std::string>& unread) {
    if (!primitive.is_object()) fail(doc.options, "must be an object", where);
    if (uint64_t mode = get_uint(doc, primitive, "mode", where, 4); mode != 4)
        unsupported(doc.options,
                    fmt::format("primitive mode {} ({}) is not supported: triangles (4) only", mode, mode_name(mode)),
                    where + "/mode");
    const json* attributes = member(primitive, "attributes");
    if (!attributes || !attributes->is_object()) fail(doc.options, "\"attributes\" must be an object", where);
    if (!member(*attributes, "POSITION")) fail(doc.options, "primitive has no POSITION", where + "/attributes");
    for (const auto& item : attributes->items())
        if (item.key() != "POSITION" && item.key() != "NORMAL" && item.key() != "TANGENT" && !is_read_uv_set(*attributes, item.key()))
            unread.insert(item.key());
    if (member(primitive, "targets")) unread.insert("morph targets");
    const json* extensions = member(primitive, "extensions");
    const json* draco = extensions ? member(*extensions, "KHR_draco_mesh_compression") : nullptr;
    VertexArrays v = draco ? read_draco_primitive(doc, *draco, where + "/extensions/KHR_draco_mesh_compression")
                           : read_accessor_primitive(doc, *attributes, primitive, where);
    if (v.triangles.size() % 3)
        fail(doc.options, fmt::format("{} indices are not whole triangles", v.triangles.size()), where);
    if (!v.uvs.empty()) apply_material_uv_transform(doc, primitive, 0, v.uvs);
    for (size_t n = 1; n <= v.extra_uvs.size(); ++n) apply_material_uv_transform(doc, primitive, n, v.extra_uvs[n - 1]);
    for (std::vector<double>* set : v.uv_sets())
        for (size_t i = 1; i < set->size(); i += 2) (*set)[i] = 1.0 - (*set)[i];
    return v;
}

// ---------------------------------------------------------------------------
// Scene graph (spec 3.5)

static Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix m{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            for (int k = 0; k < 4; ++k) m[col * 4 + row] += a[k * 4 + row] * b[col * 4 + k];
    return m;
}

// Up to n numbers of the array property `key`; `values` keeps its defaults when absent.
static void get_numbers(const Document& doc, const json& node, const char* key, const std::string& where,
                        double* values, size_t n) {
    const json* array = member(node, key);
    if (!array) return;
    if (!array->is_array() || array->size() != n)
        fail(doc.options, fmt::format("must be an array of {} numbers", n), where + "/" + key);
    for (size_t i = 0; i < n; ++i) values[i] = get_number(doc, (*array)[i], where + "/" + key);
}

// node.matrix, or T * R * S from translation, rotation (unit quaternion
// x, y, z, w) and scale.
static Matrix local_matrix(const Document& doc, const json& node, const std::string& where) {
    Matrix m = kIdentity;
    if (member(node, "matrix")) {
        get_numbers(doc, node, "matrix", where, m.data(), 16);
        return m;
    }
    double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    get_numbers(doc, node, "translation", where, t, 3);
    get_numbers(doc, node, "rotation", where, q, 4);
    get_numbers(doc, node, "scale", where, s, 3);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(norm > 0)) fail(doc.options, "rotation is not a unit quaternion", where + "/rotation");
    const double x = q[0] / norm, y = q[1] / norm, z = q[2] / norm, w = q[3] / norm;
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) m[col * 4 + row] = r[row][col] * s[col];
    for (int row = 0; row < 3; ++row) m[12 + row] = t[row];
    return m;
}

static std::vector<uint64_t> get_indices(const Document& doc, const json& object, const char* key,
                                         const std::string& where) {
    std::vector<uint64_t> out;
    const json* array = member(object, key);
    if (!array) return out;
    if (!array->is_array()) fail(doc.options, "must be an array", where + "/" + key);
    for (size_t i = 0; i < array->size(); ++i) {
        const json& item = (*array)[i];
        if (!item.is_number_unsigned() || item.get<uint64_t>() > kMaxInteger)
            fail(doc.options, "must hold non-negative integers", fmt::format("{}/{}/{}", where, key, i));
        out.push_back(item.get<uint64_t>());
    }
    return out;
}

// The meshes the default scene draws, with their world transforms. Without
// a "scene" the first scene is drawn; without scenes, every mesh as is.
static std::vector<Instance> find_instances(const Document& doc) {
    std::vector<Instance> instances;
    const size_t scene_count = array_size(doc, "scenes");
    if (scene_count == 0 && !member(doc.root, "scene")) {
        for (size_t m = 0; m < array_size(doc, "meshes"); ++m) instances.push_back({m, kIdentity});
        return instances;
    }
    const uint64_t scene = get_uint(doc, doc.root, "scene", "", 0);
    const std::string scene_where = fmt::format("/scenes/{}", scene);
    const json& scene_object = element(doc, "scenes", scene, "/scene");
    // Depth first with an explicit stack; nodes form trees (spec 3.5.3), so a
    // node reached twice means a cycle or a shared child.
    std::vector<std::pair<uint64_t, Matrix>> stack;
    std::vector<uint64_t> roots = get_indices(doc, scene_object, "nodes", scene_where);
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, kIdentity});
    std::vector<bool> visited(array_size(doc, "nodes"), false);
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        const std::string where = fmt::format("/nodes/{}", index);
        const json& node = element(doc, "nodes", index, where);
        if (visited[index]) fail(doc.options, "node is reached twice (nodes must form trees)", where);
        visited[index] = true;
        const Matrix world = multiply(parent, local_matrix(doc, node, where));
        if (member(node, "mesh")) instances.push_back({get_uint(doc, node, "mesh", where), world});
        std::vector<uint64_t> children = get_indices(doc, node, "children", where);
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, world});
    }
    return instances;
}

// Positions by the matrix, normals by its inverse transpose and tangents by
// its linear part, both renormalised. A mirroring transform (negative
// determinant) reverses the winding (spec 3.7.4) and the bitangent sign.
static void transform(VertexArrays& v, const Matrix& m, double det) {
    const double c[3][3] = {{m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}};  // columns
    const Vec3 a0{c[0][0], c[0][1], c[0][2]}, a1{c[1][0], c[1][1], c[1][2]}, a2{c[2][0], c[2][1], c[2][2]};
    // Columns of the cofactor matrix, det * inverse transpose.
    const Vec3 k0 = cross(a1, a2), k1 = cross(a2, a0), k2 = cross(a0, a1);
    const double sign = det < 0 ? -1 : 1;
    auto linear = [](Vec3 x, Vec3 y, Vec3 z, double* p, double scale) {
        Vec3 r = (x * p[0] + y * p[1] + z * p[2]) * scale;
        p[0] = r.x, p[1] = r.y, p[2] = r.z;
    };
    for (size_t i = 0; i < v.positions.size(); i += 3) {
        linear(a0, a1, a2, &v.positions[i], 1);
        for (int k = 0; k < 3; ++k) v.positions[i + k] += m[12 + k];
    }
    for (size_t i = 0; i < v.normals.size(); i += 3) {
        linear(k0, k1, k2, &v.normals[i], sign);
        normalize(&v.normals[i]);
    }
    for (size_t i = 0; i < v.tangents.size(); i += 4) {
        linear(a0, a1, a2, &v.tangents[i], 1);
        normalize(&v.tangents[i]);
        v.tangents[i + 3] *= sign;
    }
    if (det < 0)
        for (size_t t = 0; t < v.triangles.size(); t += 3) std::swap(v.triangles[t + 1], v.triangles[t + 2]);
}

static double determinant3(const Matrix& m) {
    return dot(Vec3{m[0], m[1], m[2]}, cross(Vec3{m[4], m[5], m[6]}, Vec3{m[8], m[9], m[10]}));
}

// The UV sets after the first that every part has (none when TEXCOORD_0
// does not survive), warning about the sets dropped.
static size_t shared_extra_uv_sets(const std::vector<VertexArrays>& parts, bool uvs, Diagnostics& diag) {
    if (parts.empty()) return 0;
    size_t fewest = SIZE_MAX, most = 0;
    for (const VertexArrays& part : parts) {
        fewest = std::min(fewest, part.extra_uvs.size());
        most = std::max(most, part.extra_uvs.size());
    }
    const size_t kept = uvs ? fewest : 0;
    if (most > kept)
        diag.warn(fmt::format("only some primitives have TEXCOORD_{}{}: dropped", kept + 1,
                              most > kept + 1 ? fmt::format(" to TEXCOORD_{}", most) : std::string()));
    return kept;
}

// Concatenates the parts; a channel survives only if every part has it.
static VertexArrays merge(std::vector<VertexArrays>& parts, Diagnostics& diag) {
    VertexArrays merged;
    auto all_have = [&](std::vector<double> VertexArrays::*channel, const char* name) {
        bool all =
            std::all_of(parts.begin(), parts.end(), [&](const VertexArrays& p) { return !(p.*channel).empty(); });
        bool any =
            std::any_of(parts.begin(), parts.end(), [&](const VertexArrays& p) { return !(p.*channel).empty(); });
        if (any && !all) diag.warn(fmt::format("only some primitives have {}: dropped", name));
        return all;
    };
    const bool uvs = all_have(&VertexArrays::uvs, "TEXCOORD_0");
    const bool normals = all_have(&VertexArrays::normals, "NORMAL");
    const bool tangents = all_have(&VertexArrays::tangents, "TANGENT");
    const size_t extra_sets = shared_extra_uv_sets(parts, uvs, diag);
    if (parts.size() == 1) {   // most files: every channel it has survives, moved rather than copied
        merged = std::move(parts.front());
        merged.extra_uvs.resize(extra_sets);
        return merged;
    }
    merged.extra_uvs.resize(extra_sets);
    for (VertexArrays& part : parts) {
        const uint32_t base = uint32_t(merged.vertex_count());
        for (size_t n = 0; n < extra_sets; ++n)
            merged.extra_uvs[n].insert(merged.extra_uvs[n].end(), part.extra_uvs[n].begin(), part.extra_uvs[n].end());
        merged.positions.insert(merged.positions.end(), part.positions.begin(), part.positions.end());
        if (uvs) merged.uvs.insert(merged.uvs.end(), part.uvs.begin(), part.uvs.end());
        if (normals) merged.normals.insert(merged.normals.end(), part.normals.begin(), part.normals.end());
        if (tangents) merged.tangents.insert(merged.tangents.end(), part.tangents.begin(), part.tangents.end());
        for (uint32_t index : part.triangles) merged.triangles.push_back(base + index);
        part = VertexArrays{};
    }
    return merged;
}

// ---------------------------------------------------------------------------
// Materials, textures, samplers and images (spec 3.8, 3.9; the colour
// textures hold sRGB and the data textures linear values, which the model
// keeps as they are)

// The primitive's material index, checked to exist; nullopt without one.
static std::optional<uint64_t> primitive_material(const Document& doc, const json& primitive,
                                                  const std::string& where) {
    if (!member(primitive, "material")) return std::nullopt;
    const uint64_t index = get_uint(doc, primitive, "material", where);
    element(doc, "materials", index, where + "/material");
    return index;
}

// A finite number property, or `fallback` when absent.
static double get_double(const Document& doc, const json& object, const char* key, const std::string& where,
                         double fallback) {
    const json* value = member(object, key);
    return value ? get_number(doc, *value, where + "/" + key) : fallback;
}

// The bytes of image `index` when it has them here: a buffer view, a data:
// URI, or an external file that load_resource can read (else a warning, and
// the image keeps only its uri).
static ImageSource read_image_source(Document& doc, uint64_t index, const std::string& referrer, Diagnostics& diag) {
    const std::string where = fmt::format("/images/{}", index);
    const json& image = element(doc, "images", index, referrer);
    ImageSource source;
    source.mime_type = get_string(doc, image, "mimeType", where).value_or("");
    std::optional<std::string> uri = get_string(doc, image, "uri", where);
    if (member(image, "bufferView")) {
        if (uri) fail(doc.options, "an image has either a uri or a bufferView, not both", where);
        if (source.mime_type.empty()) fail(doc.options, "an image in a bufferView needs a mimeType", where);
        source.bytes = buffer_view(doc, get_uint(doc, image, "bufferView", where), where).bytes;
    } else if (!uri) {
        // Invalid, but gltfpack writes it for an image it could not read:
        // the texture keeps its sampler and UV set, without an image.
        diag.warn(fmt::format("an image ({}) has neither a uri nor a bufferView: its textures have no image", where));
    } else if (uri->rfind("data:", 0) == 0) {
        source.bytes = load_uri(doc, *uri, where);
        if (source.mime_type.empty()) source.mime_type = uri->substr(5, uri->find_first_of(";,") - 5);
    } else {
        std::optional<std::string> path = decode_percent(*uri);
        if (!path) fail(doc.options, fmt::format("invalid %-escape in URI '{}'", *uri), where + "/uri");
        source.uri = *path;
        if (doc.options.load_resource) {
            try {
                source.bytes = doc.options.load_resource(*path);
            } catch (const Error& e) {
                diag.warn(fmt::format("image '{}' ({}) cannot be read: {}; the texture keeps its name only", *path,
                                      where, e.what()));
            }
        }
    }
    if (source.mime_type.empty()) source.mime_type = image_mime_type(source.bytes);
    return source;
}

static TextureWrap read_wrap(const Document& doc, const json& sampler, const char* key, const std::string& where) {
    const uint64_t value = get_uint(doc, sampler, key, where, 10497);
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat})
        if (value == uint64_t(wrap)) return wrap;
    fail(doc.options, fmt::format("unknown wrap mode {}", value), where + "/" + key);
}

static TextureFilter read_filter(const Document& doc, const json& sampler, const char* key, const std::string& where,
                                 bool mipmaps) {
    const uint64_t value = get_uint(doc, sampler, key, where, 0);
    if (value == 0) return TextureFilter::Unset;
    if (value == 9728 || value == 9729 || (mipmaps && value >= 9984 && value <= 9987)) return TextureFilter(value);
    fail(doc.options, fmt::format("{} {} is not a glTF filter", key, value), where + "/" + key);
}

static TextureSampler read_sampler(const Document& doc, uint64_t index, const std::string& referrer) {
    const std::string where = fmt::format("/samplers/{}", index);
    const json& sampler = element(doc, "samplers", index, referrer);
    return {read_wrap(doc, sampler, "wrapS", where), read_wrap(doc, sampler, "wrapT", where),
            read_filter(doc, sampler, "magFilter", where, false), read_filter(doc, sampler, "minFilter", where, true)};
}

// The textureInfo `key` of `owner` (spec 5.22), with its scale or strength
// in `amount` when the info has `amount_key`. Textures without a source
// (images only in an extension, as KHR_texture_basisu) are dropped with a
// warning.
static std::optional<TextureRef> read_texture_info(Document& doc, const json& owner, const char* key,
                                                   const std::string& owner_where, Diagnostics& diag,
                                                   const char* amount_key = nullptr, double* amount = nullptr) {
    const json* info = member(owner, key);
    if (!info) return std::nullopt;
    const std::string where = owner_where + "/" + key;
    if (!info->is_object()) fail(doc.options, "must be an object", where);
    const uint64_t index = get_uint(doc, *info, "index", where);
    const std::string texture_where = fmt::format("/textures/{}", index);
    const json& texture = element(doc, "textures", index, where + "/index");
    if (amount_key) *amount = get_double(doc, *info, amount_key, where, 1);
    if (!member(texture, "source")) {
        diag.warn(fmt::format("{} has no image meshtex reads (only an extension's): the binding at {} is dropped",
                              texture_where, where));
        return std::nullopt;
    }
    TextureRef ref;
    const uint64_t uv_set = get_uint(doc, *info, "texCoord", where, 0);
    if (uv_set > 31) fail(doc.options, fmt::format("texCoord {} is out of range", uv_set), where + "/texCoord");
    ref.uv_set = uint32_t(uv_set);
    ref.image = read_image_source(doc, get_uint(doc, texture, "source", texture_where), texture_where + "/source", diag);
    if (member(texture, "sampler"))
        ref.sampler = read_sampler(doc, get_uint(doc, texture, "sampler", texture_where), texture_where + "/sampler");
    return ref;
}

static Material read_material(Document& doc, uint64_t index, Diagnostics& diag) {
    const std::string where = fmt::format("/materials/{}", index);
    const json& json_material = element(doc, "materials", index, where);
    Material m;
    m.name = get_string(doc, json_material, "name", where).value_or("");
    if (const json* pbr = member(json_material, "pbrMetallicRoughness")) {
        const std::string at = where + "/pbrMetallicRoughness";
        if (!pbr->is_object()) fail(doc.options, "must be an object", at);
        get_numbers(doc, *pbr, "baseColorFactor", at, m.base_color_factor.data(), 4);
        m.base_color_texture = read_texture_info(doc, *pbr, "baseColorTexture", at, diag);
        m.metallic_factor = get_double(doc, *pbr, "metallicFactor", at, 1);
        m.roughness_factor = get_double(doc, *pbr, "roughnessFactor", at, 1);
        m.metallic_roughness_texture = read_texture_info(doc, *pbr, "metallicRoughnessTexture", at, diag);
    }
    m.normal_texture = read_texture_info(doc, json_material, "normalTexture", where, diag, "scale", &m.normal_scale);
    m.occlusion_texture =
        read_texture_info(doc, json_material, "occlusionTexture", where, diag, "strength", &m.occlusion_strength);
    m.emissive_texture = read_texture_info(doc, json_material, "emissiveTexture", where, diag);
    get_numbers(doc, json_material, "emissiveFactor", where, m.emissive_factor.data(), 3);
    if (const json* extensions = member(json_material, "extensions"))
        if (const json* strength = member(*extensions, "KHR_materials_emissive_strength"))
            m.emissive_strength = get_double(doc, *strength, "emissiveStrength",
                                             where + "/extensions/KHR_materials_emissive_strength", 1);
    const std::string alpha = get_string(doc, json_material, "alphaMode", where).value_or("OPAQUE");
    if (alpha == "MASK") m.alpha_mode = AlphaMode::Mask;
    else if (alpha == "BLEND") m.alpha_mode = AlphaMode::Blend;
    else if (alpha != "OPAQUE") fail(doc.options, fmt::format("unknown alphaMode '{}'", alpha), where + "/alphaMode");
    m.alpha_cutoff = get_double(doc, json_material, "alphaCutoff", where, 0.5);
    if (const json* sided = member(json_material, "doubleSided")) {
        if (!sided->is_boolean()) fail(doc.options, "must be a boolean", where + "/doubleSided");
        m.double_sided = sided->get<bool>();
    }
    return m;
}

// The document's materials and each face's, from the primitives' material
// indices (parts in merge order, `part_triangles` triangles each); a
// primitive without one gets glTF's default material, appended. A document
// whose primitives name no material gives a mesh without materials.
static void assign_materials(Document& doc, Mesh& mesh, const std::vector<std::optional<uint64_t>>& part_materials,
                             const std::vector<size_t>& part_triangles, Diagnostics& diag) {
    if (std::none_of(part_materials.begin(), part_materials.end(), [](const auto& m) { return m.has_value(); }))
        return;
    for (uint64_t m = 0; m < array_size(doc, "materials"); ++m) mesh.materials.push_back(read_material(doc, m, diag));
    const bool needs_default =
        std::any_of(part_materials.begin(), part_materials.end(), [](const auto& m) { return !m.has_value(); });
    if (needs_default) mesh.materials.emplace_back();
    mesh.face_material.reserve(mesh.face_count());
    for (size_t p = 0; p < part_materials.size(); ++p)
        mesh.face_material.insert(mesh.face_material.end(), part_triangles[p],
                                  uint32_t(part_materials[p].value_or(mesh.materials.size() - 1)));
}

static std::vector<VertexArrays> read_instances(Document& doc, Diagnostics& diag,
                                                std::vector<std::optional<uint64_t>>& part_materials) {
    std::vector<VertexArrays> parts;
    size_t instances = 0;
    std::set<std::string> unread;
    bool transformed = false;
    std::map<uint64_t, uint64_t> mesh_size;  // vertices + corners of each mesh's first instance
    uint64_t elements = 0, instanced = 0;
    for (const Instance& instance : find_instances(doc)) {
        const std::string where = fmt::format("/meshes/{}", instance.mesh);
        const json& mesh = element(doc, "meshes", instance.mesh, where);
        const json* primitives = member(mesh, "primitives");
        if (!primitives || !primitives->is_array()) fail(doc.options, "\"primitives\" must be an array", where);
        const double det = determinant3(instance.world);
        if (det == 0) {
            diag.warn(fmt::format("{} is drawn with a singular transform (zero scale): skipped", where));
            continue;
        }
        // Checked before reading a repeated mesh, so the limit bounds allocation.
        auto seen = mesh_size.find(instance.mesh);
        if (seen != mesh_size.end() && (instanced += seen->second) > kMaxInstancedPerByte * doc.input_bytes)
            unsupported(doc.options,
                        fmt::format("the scene instantiates its meshes into more than {} vertices and "
                                    "corners from {} input bytes",
                                    instanced, doc.input_bytes),
                        where);
        uint64_t size = 0;
        ++instances;
        for (size_t p = 0; p < primitives->size(); ++p) {
            const std::string at = fmt::format("{}/primitives/{}", where, p);
            VertexArrays part = read_primitive(doc, (*primitives)[p], at, unread);
            part_materials.push_back(primitive_material(doc, (*primitives)[p], at));
            if (instance.world != kIdentity) {
                transform(part, instance.world, det);
                transformed = true;
            }
            size += part.vertex_count() + part.triangles.size();
            parts.push_back(std::move(part));
        }
        mesh_size.emplace(instance.mesh, size);
        if ((elements += size) > UINT32_MAX)
            unsupported(doc.options, "the merged mesh exceeds 2^32 vertices or corners", where);
    }
    if (instances > 1)
        diag.warn_unmodelled(fmt::format("{} mesh instances merged into one mesh (the node hierarchy is not kept)",
                                         instances));
    if (transformed) diag.warn("node transforms applied to positions, normals and tangents");
    if (!unread.empty()) {
        std::string names;
        for (const std::string& name : unread) names += (names.empty() ? "" : ", ") + name;
        diag.warn_unmodelled("glTF attributes not read: " + names);
    }
    return parts;
}

bool sniff_glb(std::string_view bytes) { return bytes.starts_with("glTF"); }

// A JSON object with an "asset" key near the start (glTF 2.0, section 3.2).
bool sniff_gltf(std::string_view bytes) {
    std::string_view text = skip_space(bytes.substr(0, 1 << 16));
    text = skip_space(without_bom(text));
    return text.starts_with("{") && text.find("\"asset\"") != std::string_view::npos;
}

Mesh read_gltf(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    Document doc{options, {}, std::nullopt, {}, bytes.size(), {}, 0, {}, {}};
    if (bytes.size() >= 4 && load_u32(bytes, 0) == kGlbMagic) {
        GlbChunks chunks = split_glb(bytes, options);
        doc.root = parse_json(chunks.json, chunks.json_offset, options);
        doc.glb_bin = chunks.bin;
    } else {
        doc.root = parse_json(bytes, 0, options);
    }
    check_asset(doc);
    check_extensions(doc.root, options, diag);
    std::vector<std::optional<uint64_t>> part_materials;
    std::vector<VertexArrays> parts = read_instances(doc, diag, part_materials);
    for (const std::string& where : doc.uv_transforms)
        diag.warn(fmt::format("KHR_texture_transform of {} applied to TEXCOORD_0 (meshtex has no texture transform)",
                              where));
    for (const std::string& material : doc.uv_transform_conflicts)
        diag.warn(fmt::format("the textures of {} transform TEXCOORD_0 differently: the UVs suit the first only",
                              material));
    std::vector<size_t> part_triangles;
    for (const VertexArrays& part : parts) part_triangles.push_back(part.triangles.size() / 3);
    Mesh mesh = weld_vertices(merge(parts, diag));
    assign_materials(doc, mesh, part_materials, part_triangles, diag);
    return mesh;
}

}  // namespace meshtex::io
