// KHR_texture_transform (the extension's README): offset, rotation and
// scale of the UVs a texture is sampled with, and which UVs they apply to.
#include "gltf_texture_transform.h"

#include "formats.h"

#include <fmt/format.h>

#include <cmath>

namespace meshtex::io::gltf {

using json = nlohmann::json;

static void read_numbers(const json& object, const char* key, double* out, size_t n, const MeshReadOptions& options,
                         const std::string& where) {
    auto it = object.find(key);
    if (it == object.end()) return;
    const std::string at = where + "/" + key;
    if (n == 1) {
        if (!it->is_number() || !std::isfinite(it->get<double>())) fail(options, "expected a finite number", at);
        *out = it->get<double>();
        return;
    }
    if (!it->is_array() || it->size() != n) fail(options, fmt::format("must be an array of {} numbers", n), at);
    for (size_t i = 0; i < n; ++i) {
        const json& value = (*it)[i];
        if (!value.is_number() || !std::isfinite(value.get<double>())) fail(options, "expected a finite number", at);
        out[i] = value.get<double>();
    }
}

static std::optional<uint64_t> read_tex_coord(const json& object, const MeshReadOptions& options,
                                              const std::string& where) {
    auto it = object.find("texCoord");
    if (it == object.end()) return std::nullopt;
    if (!it->is_number_unsigned()) fail(options, "must be a non-negative integer", where + "/texCoord");
    return it->get<uint64_t>();
}

std::optional<TextureTransform> parse_texture_transform(const json& texture_info, const MeshReadOptions& options,
                                                        const std::string& where) {
    if (!texture_info.is_object()) return std::nullopt;
    auto extensions = texture_info.find("extensions");
    if (extensions == texture_info.end() || !extensions->is_object()) return std::nullopt;
    auto extension = extensions->find("KHR_texture_transform");
    if (extension == extensions->end()) return std::nullopt;
    const std::string at = where + "/extensions/KHR_texture_transform";
    if (!extension->is_object()) fail(options, "must be an object", at);
    TextureTransform t;
    read_numbers(*extension, "offset", t.offset, 2, options, at);
    read_numbers(*extension, "rotation", &t.rotation, 1, options, at);
    read_numbers(*extension, "scale", t.scale, 2, options, at);
    t.tex_coord = read_tex_coord(*extension, options, at);
    return t;
}

void apply_texture_transform(const TextureTransform& t, std::vector<double>& uvs) {
    // The extension's rotation matrix is [[cos, sin], [-sin, cos]] in its
    // v-down space, applied after the scale and before the offset.
    const double c = std::cos(t.rotation), s = std::sin(t.rotation);
    for (size_t i = 0; i + 1 < uvs.size(); i += 2) {
        const double u = uvs[i] * t.scale[0], v = uvs[i + 1] * t.scale[1];
        uvs[i] = c * u + s * v + t.offset[0];
        uvs[i + 1] = -s * u + c * v + t.offset[1];
    }
}

static bool same(const std::optional<TextureTransform>& a, const std::optional<TextureTransform>& b) {
    if (!a || !b) return !a && !b;
    return a->offset[0] == b->offset[0] && a->offset[1] == b->offset[1] && a->rotation == b->rotation &&
           a->scale[0] == b->scale[0] && a->scale[1] == b->scale[1];
}

std::optional<TextureTransform> find_texcoord_transform(const json& root, const json& primitive, uint64_t set,
                                                        const MeshReadOptions& options, std::string& where,
                                                        bool& disagree) {
    disagree = false;
    auto index = primitive.find("material");
    auto materials = root.find("materials");
    if (index == primitive.end() || !index->is_number_unsigned() || materials == root.end() || !materials->is_array() ||
        index->get<uint64_t>() >= materials->size())
        return std::nullopt;
    const json& material = (*materials)[index->get<uint64_t>()];
    if (!material.is_object()) return std::nullopt;
    const std::string base = fmt::format("/materials/{}", index->get<uint64_t>());
    const std::pair<const char*, const char*> slots[] = {{"pbrMetallicRoughness", "baseColorTexture"},
                                                         {"pbrMetallicRoughness", "metallicRoughnessTexture"},
                                                         {nullptr, "normalTexture"},
                                                         {nullptr, "occlusionTexture"},
                                                         {nullptr, "emissiveTexture"}};
    std::optional<TextureTransform> found;
    bool any = false;
    for (auto [parent, key] : slots) {
        const json* owner = &material;
        std::string at = base;
        if (parent) {
            auto p = material.find(parent);
            if (p == material.end() || !p->is_object()) continue;
            owner = &*p;
            at += std::string("/") + parent;
        }
        auto info = owner->find(key);
        if (info == owner->end() || !info->is_object()) continue;
        at += std::string("/") + key;
        std::optional<TextureTransform> t = parse_texture_transform(*info, options, at);
        const uint64_t tex_coord = t && t->tex_coord ? *t->tex_coord : read_tex_coord(*info, options, at).value_or(0);
        if (tex_coord != set) continue;
        if (!any) {
            found = t;
            where = at;
            any = true;
        } else if (!same(found, t)) {
            disagree = true;
        }
    }
    return found;
}

}  // namespace meshtex::io::gltf
