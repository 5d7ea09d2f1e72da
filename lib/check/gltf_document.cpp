// Parsing the raw glTF document for the glTF rules: the GLB container (spec
// 4.4), the JSON, the buffers (GLB BIN chunk, data: URIs, external files),
// and the URI decoding they need.
#include "gltf_document.h"

#include <cstring>

namespace meshtex::check {

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67, kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;

uint32_t u32(std::string_view bytes, size_t offset) {
    uint32_t value;   // little-endian, as every host we build for
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
}

struct Chunks {
    std::string_view json;
    std::optional<std::string_view> bin;
};

// The JSON and BIN chunks, or nullopt for a container the reader refuses.
std::optional<Chunks> split_glb(std::string_view bytes) {
    if (bytes.size() < 20 || u32(bytes, 0) != kGlbMagic) return std::nullopt;
    Chunks chunks;
    for (size_t offset = 12, index = 0; offset + 8 <= bytes.size(); ++index) {
        const uint64_t length = u32(bytes, offset), type = u32(bytes, offset + 4);
        if (length > bytes.size() - offset - 8) return std::nullopt;
        const std::string_view data = bytes.substr(offset + 8, length);
        if (index == 0 && type != kChunkJson) return std::nullopt;
        if (index == 0) chunks.json = data;
        else if (index == 1 && type == kChunkBin) chunks.bin = data;
        offset += 8 + length;
    }
    return chunks;
}

int base64_digit(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

std::optional<std::string> decode_base64(std::string_view text) {
    while (!text.empty() && text.back() == '=') text.remove_suffix(1);
    std::string out;
    out.reserve(text.size() * 3 / 4);
    uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        const int digit = base64_digit(c);
        if (digit < 0) return std::nullopt;
        bits = bits << 6 | uint32_t(digit);
        if ((count += 6) >= 8) {
            count -= 8;
            out += char(bits >> count & 0xFF);
        }
    }
    return out;
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::optional<std::string> loaded_bytes(const Json& buffer, size_t index, const GltfDocument& doc,
                                        FindingSink& sink) {
    const auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string()) return std::nullopt;
    const std::string text = uri->get<std::string>();
    if (text.starts_with("data:")) {
        std::optional<DataUri> data = decode_data_uri(text);
        return data ? std::optional(std::move(data->bytes)) : std::nullopt;
    }
    const std::optional<std::string> path = decode_uri_path(text);
    if (!path || !doc.load_resource) return std::nullopt;
    try {
        return doc.load_resource(*path);
    } catch (const Error& e) {
        sink.add_json(sink.rule("IO_ERROR"), fmt::format("/buffers/{}/uri", index), fmt::arg("uri", *path),
                      fmt::arg("reason", e.what()));
        return std::nullopt;
    }
}

// Buffer `index`'s bytes: the BIN chunk for a GLB's first buffer without a
// uri, else what its uri holds, kept in doc.loaded.
std::optional<std::string_view> buffer_bytes(const Json& buffer, size_t index, GltfDocument& doc, FindingSink& sink) {
    if (!buffer.contains("uri")) return index == 0 ? doc.glb_bin : std::nullopt;
    std::optional<std::string> bytes = loaded_bytes(buffer, index, doc, sink);
    if (!bytes) return std::nullopt;
    doc.loaded.push_back(std::make_unique<const std::string>(std::move(*bytes)));
    return std::string_view(*doc.loaded.back());
}

}  // namespace

const Json* gltf_array(const Json& root, const char* name) {
    const auto it = root.find(name);
    return it != root.end() && it->is_array() ? &*it : nullptr;
}

bool gltf_resolves(const Json& root, const char* name, const Json& index) {
    const Json* array = gltf_array(root, name);
    return index.is_number_unsigned() && array && index.get<uint64_t>() < array->size();
}

std::optional<uint64_t> gltf_uint(const Json& object, const char* key) {
    if (!object.is_object()) return std::nullopt;
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<uint64_t>();
}

std::optional<DataUri> decode_data_uri(std::string_view uri) {
    if (!uri.starts_with("data:")) return std::nullopt;
    const size_t comma = uri.find(',');
    if (comma == std::string_view::npos) return std::nullopt;
    std::string_view header = uri.substr(5, comma - 5), payload = uri.substr(comma + 1);
    const bool base64 = header.ends_with(";base64");
    if (base64) header.remove_suffix(7);
    DataUri out;
    out.media_type = std::string(header.substr(0, header.find(';')));
    if (base64) {
        std::optional<std::string> bytes = decode_base64(payload);
        if (!bytes) return std::nullopt;
        out.bytes = std::move(*bytes);
    } else {
        std::optional<std::string> bytes = decode_uri_path(payload);
        if (!bytes) return std::nullopt;
        out.bytes = std::move(*bytes);
    }
    return out;
}

std::optional<std::string> decode_uri_path(std::string_view uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size() || hex_digit(uri[i + 1]) < 0 || hex_digit(uri[i + 2]) < 0) return std::nullopt;
        out += char(hex_digit(uri[i + 1]) * 16 + hex_digit(uri[i + 2]));
        i += 2;
    }
    return out;
}

std::optional<GltfDocument> parse_gltf_document(std::string_view bytes, bool glb, const LoadResource& load_resource,
                                                FindingSink& sink) {
    GltfDocument doc;
    doc.load_resource = load_resource;
    std::string_view text = bytes;
    if (glb) {
        const std::optional<Chunks> chunks = split_glb(bytes);
        if (!chunks) return std::nullopt;
        text = chunks->json;
        doc.glb_bin = chunks->bin;
    }
    doc.root = Json::parse(text.begin(), text.end(), nullptr, false);
    if (!doc.root.is_object()) return std::nullopt;
    if (const Json* buffers = gltf_array(doc.root, "buffers"))
        for (size_t b = 0; b < buffers->size(); ++b)
            doc.buffers.push_back((*buffers)[b].is_object() ? buffer_bytes((*buffers)[b], b, doc, sink) : std::nullopt);
    return doc;
}

void check_gltf_file(std::string_view bytes, bool glb, const LoadResource& load_resource, FindingSink& sink) {
    const std::optional<GltfDocument> doc = parse_gltf_document(bytes, glb, load_resource, sink);
    if (!doc) return;
    check_gltf_references(*doc, sink);
    check_gltf_accessor_bounds(*doc, sink);
    check_gltf_texcoords(*doc, sink);
    check_gltf_images(*doc, sink);
}

}  // namespace meshtex::check
