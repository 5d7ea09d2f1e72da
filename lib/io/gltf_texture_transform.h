// Internal to the io module: KHR_texture_transform, which moves the UVs a
// texture is sampled with (gltfpack puts its UV dequantisation there).
// meshtex has no texture transform, so the reader applies it to the UVs.
#pragma once

#include <meshtex/io.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshtex::io::gltf {

struct TextureTransform {
    double offset[2] = {0, 0};
    double rotation = 0;  // radians, counter-clockwise in UV space
    double scale[2] = {1, 1};
    std::optional<uint64_t> tex_coord;  // overrides the textureInfo's texCoord
};

// The KHR_texture_transform of a textureInfo object (baseColorTexture,
// normalTexture, ...), or nullopt when it has none. Non-finite numbers,
// arrays of the wrong length and a negative texCoord are
// Error(InvalidInput) at `where` (the textureInfo's JSON pointer). O(1).
std::optional<TextureTransform> parse_texture_transform(const nlohmann::json& texture_info,
                                                        const MeshReadOptions& options, const std::string& where);

// uv <- T * R * S * uv, the extension's matrices, on (u, v) pairs in glTF's
// convention (v down), so before the reader flips v. O(uvs).
void apply_texture_transform(const TextureTransform& transform, std::vector<double>& uvs);

// The transform that applies to TEXCOORD_`set` of a primitive: the first
// textureInfo of its material (base colour, metallic-roughness, normal,
// occlusion, emissive) that samples that set and has one. `where` receives
// that textureInfo's JSON pointer; `disagree` is set when another texture
// of the material samples the set with a different transform (or none), so
// no single set of UVs serves both. A missing or malformed material is left
// to the material reader: no transform. O(textures of the material).
std::optional<TextureTransform> find_texcoord_transform(const nlohmann::json& root, const nlohmann::json& primitive,
                                                        uint64_t set, const MeshReadOptions& options,
                                                        std::string& where, bool& disagree);

}  // namespace meshtex::io::gltf
