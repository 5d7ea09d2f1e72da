// The glTF rules on images: each image's bytes found (buffer view, data:
// URI, file beside the asset), their format recognised from the magic
// number and compared with the declared type, the header read as far as the
// glTF-Validator reads it (IO_ERROR, INVALID_URI, IMAGE_MIME_TYPE_INVALID,
// IMAGE_UNRECOGNIZED_FORMAT, IMAGE_UNEXPECTED_EOS, with its pointers), and
// then, beyond the validator, the whole image decoded (GLTF_IMAGE_UNDECODABLE:
// a broken PNG IDAT stream passes the validator and shows no texture).
#include "gltf_document.h"

#include <meshtex/io.h>

namespace meshtex::check {

namespace {

// The image formats glTF and its extensions use, from the magic number.
std::string sniff(std::string_view b) {
    if (b.starts_with("\x89PNG\r\n\x1a\n")) return "image/png";
    if (b.starts_with("\xFF\xD8\xFF")) return "image/jpeg";
    if (b.size() >= 12 && b.starts_with("RIFF") && b.substr(8, 4) == "WEBP") return "image/webp";
    if (b.starts_with("\xABKTX 20\xBB\r\n\x1A\n")) return "image/ktx2";
    return "";
}

// Whether the header that gives the image's size is all there: PNG's
// signature and IHDR chunk with its CRC (PNG 11.2.2), JPEG's markers up to a
// start of frame (ITU T.81 B.2), WebP's RIFF header and first chunk header.
bool header_complete(std::string_view b, const std::string& type) {
    if (type == "image/png") return b.size() >= 8 + 8 + 13 + 4;
    if (type == "image/webp") return b.size() >= 30;
    if (type != "image/jpeg") return true;
    for (size_t i = 2; i + 4 <= b.size();) {
        if (uint8_t(b[i]) != 0xFF) return true;   // not markers: malformed, not truncated
        const uint8_t marker = uint8_t(b[i + 1]);
        if (marker == 0xFF) {
            ++i;   // fill byte
            continue;
        }
        const size_t length = size_t(uint8_t(b[i + 2])) << 8 | uint8_t(b[i + 3]);
        const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame) return i + 2 + length <= b.size();
        i += 2 + length;
    }
    return false;
}

// An image's bytes: viewed in its buffer, or held here (a data: URI
// decoded, a file read).
struct ImageBytes {
    std::optional<std::string_view> in_buffer;
    std::string owned;
    std::string declared;      // the mimeType, or the data: URI's media type
    std::string type_pointer;  // where a type mismatch is reported, "" for files
    bool data_uri = false;
    std::string_view bytes() const { return in_buffer ? *in_buffer : std::string_view(owned); }
};

std::optional<std::string_view> view_bytes(const GltfDocument& doc, const Json& index) {
    if (!gltf_resolves(doc.root, "bufferViews", index)) return std::nullopt;
    const Json& view = doc.root["bufferViews"][index.get<uint64_t>()];
    const std::optional<uint64_t> buffer = gltf_uint(view, "buffer"), length = gltf_uint(view, "byteLength");
    if (!buffer || *buffer >= doc.buffers.size() || !doc.buffers[*buffer] || !length) return std::nullopt;
    const std::string_view bytes = *doc.buffers[*buffer];
    const uint64_t offset = gltf_uint(view, "byteOffset").value_or(0);
    if (offset > bytes.size() || *length > bytes.size() - offset) return std::nullopt;
    return std::string_view(bytes).substr(offset, *length);
}

std::optional<ImageBytes> image_bytes(const GltfDocument& doc, const Json& image, const std::string& where,
                                      FindingSink& sink) {
    ImageBytes out;
    if (image.contains("bufferView")) {
        const std::optional<std::string_view> bytes = view_bytes(doc, image["bufferView"]);
        if (!bytes) return std::nullopt;
        out.in_buffer = *bytes;
        if (const auto type = image.find("mimeType"); type != image.end() && type->is_string())
            out.declared = type->get<std::string>();
        out.type_pointer = where + "/bufferView";
        return out;
    }
    const auto uri = image.find("uri");
    if (uri == image.end() || !uri->is_string()) return std::nullopt;
    const std::string text = uri->get<std::string>();
    if (text.starts_with("data:")) {
        std::optional<DataUri> data = decode_data_uri(text);
        if (!data) return std::nullopt;
        out.owned = std::move(data->bytes);
        out.declared = data->media_type, out.type_pointer = where + "/uri", out.data_uri = true;
        return out;
    }
    const std::optional<std::string> path = decode_uri_path(text);
    if (!path || !doc.load_resource) return std::nullopt;
    try {
        out.owned = doc.load_resource(*path);
    } catch (const Error& e) {
        sink.add_json(sink.rule("IO_ERROR"), where + "/uri", fmt::arg("uri", *path), fmt::arg("reason", e.what()));
        return std::nullopt;
    }
    return out;
}

bool image_type(const std::string& type) {
    return type == "image/png" || type == "image/jpeg" || type == "image/webp" || type == "image/ktx2";
}

// JPEG, and the PNG layouts meshtex's own decoder leaves to it, need the
// image codec, which read_image loads on first use; without it (or for a
// format it does not read) this rule stays silent rather than guess.
void decode(const std::string_view bytes, const std::string& where, FindingSink& sink) {
    const int rule = sink.rule("GLTF_IMAGE_UNDECODABLE");
    if (!sink.enabled(rule)) return;
    try {
        read_image(bytes, where);
    } catch (const Error& e) {
        if (e.status() != ExitStatus::Unsupported) sink.add_json(rule, where, fmt::arg("reason", e.what()));
    }
}

void check_image(const GltfDocument& doc, const Json& image, const std::string& where, FindingSink& sink) {
    const std::optional<ImageBytes> source = image_bytes(doc, image, where, sink);
    if (!source) return;
    const std::string type = sniff(source->bytes());
    if (source->data_uri && image_type(source->declared) && type != source->declared) {
        sink.add_json(sink.rule("INVALID_URI"), source->type_pointer, fmt::arg("declared", source->declared),
                      fmt::arg("found", type.empty() ? "no known image format" : type));
        return;
    }
    if (!type.empty() && !source->data_uri && !source->type_pointer.empty() && type != source->declared) {
        sink.add_json(sink.rule("IMAGE_MIME_TYPE_INVALID"), source->type_pointer, fmt::arg("declared", source->declared),
                      fmt::arg("found", type));
        return;
    }
    if (type.empty()) {
        sink.add_json(sink.rule("IMAGE_UNRECOGNIZED_FORMAT"), where);
        return;
    }
    if (!header_complete(source->bytes(), type)) {
        sink.add_json(sink.rule("IMAGE_UNEXPECTED_EOS"), where, fmt::arg("type", type));
        return;
    }
    if (type == "image/png" || type == "image/jpeg") decode(source->bytes(), where, sink);
}

}  // namespace

void check_gltf_images(const GltfDocument& doc, FindingSink& sink) {
    if (const Json* images = gltf_array(doc.root, "images"))
        for (size_t i = 0; i < images->size(); ++i)
            if ((*images)[i].is_object()) check_image(doc, (*images)[i], fmt::format("/images/{}", i), sink);
}

}  // namespace meshtex::check
