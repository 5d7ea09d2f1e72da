// The raw glTF document the glTF rules read: the JSON (from a .gltf, or a
// GLB's JSON chunk) and the buffers' bytes, parsed here and not by io's mesh
// reader, so that the rules see what the file says rather than what the
// reader made of it. Internal to the check module.
#pragma once

#include "findings.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::check {

using Json = nlohmann::json;
using LoadResource = std::function<std::string(const std::string&)>;

struct GltfDocument {
    Json root;
    std::optional<std::string_view> glb_bin;   // the GLB's BIN chunk
    // Each buffer's bytes, nullopt where they could not be had (no data,
    // an unreadable file: IO_ERROR, an invalid data: URI). A GLB's BIN
    // chunk is viewed where it lies in the file's bytes, not copied (tens
    // of megabytes for a large mesh); decoded data: URIs and external files
    // are held in `loaded`, boxed so the views stay valid when the document
    // moves.
    std::vector<std::optional<std::string_view>> buffers;
    std::vector<std::unique_ptr<const std::string>> loaded;
    LoadResource load_resource;
};

// The document in `bytes` (`glb`: a GLB container, else JSON text), or
// nullopt when the container or the JSON does not parse (the mesh reader
// reports that as MESH_UNREADABLE). Buffers are loaded through
// `load_resource` (may be empty: external buffers are then unavailable);
// an external buffer that cannot be read is an IO_ERROR in `sink`.
std::optional<GltfDocument> parse_gltf_document(std::string_view bytes, bool glb, const LoadResource& load_resource,
                                                FindingSink& sink);

// Top-level array `name` of the document, or nullptr when absent or not an array.
const Json* gltf_array(const Json& root, const char* name);
// Whether `index` is a non-negative integer that indexes top-level array `name`.
bool gltf_resolves(const Json& root, const char* name, const Json& index);
// An unsigned integer property, or nullopt when absent or of another type.
std::optional<uint64_t> gltf_uint(const Json& object, const char* key);

// The bytes of a data: URI's payload (base64 or percent-encoded) and its
// media type, or nullopt for a URI that is not a valid data: URI.
struct DataUri {
    std::string media_type;
    std::string bytes;
};
std::optional<DataUri> decode_data_uri(std::string_view uri);
// A relative URI's path with %-escapes decoded, or nullopt for a bad escape.
std::optional<std::string> decode_uri_path(std::string_view uri);

// glTF rules on the raw document: UNRESOLVED_REFERENCE, the accessor
// bounds, MESH_PRIMITIVE_TOO_FEW_TEXCOORDS (gltf_rules.cpp).
void check_gltf_references(const GltfDocument& doc, FindingSink& sink);
void check_gltf_accessor_bounds(const GltfDocument& doc, FindingSink& sink);
void check_gltf_texcoords(const GltfDocument& doc, FindingSink& sink);
// The images' formats, headers and decoding (gltf_image_rules.cpp).
void check_gltf_images(const GltfDocument& doc, FindingSink& sink);

// Every glTF rule on the file's bytes; nothing when it does not parse.
void check_gltf_file(std::string_view bytes, bool glb, const LoadResource& load_resource, FindingSink& sink);

}  // namespace meshtex::check
