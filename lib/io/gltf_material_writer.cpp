// glTF materials from meshtex::Material (glTF 2.0 spec, section 3.9, and
// KHR_materials_emissive_strength). Values equal to glTF's defaults are
// left out, as exporters do, so a default material is "{}". The colour
// textures (base colour, emissive) hold sRGB and the data textures linear
// values by the specification's rules; nothing is converted or tagged.
#include "gltf_materials.h"

#include <fmt/format.h>

#include <algorithm>

namespace meshtex::io {

namespace {

using ordered_json = nlohmann::ordered_json;

class MaterialWriter {
public:
    MaterialWriter(const Mesh& mesh, const GltfImagePlacement& placement, Diagnostics& diag)
        : mesh_(mesh), placement_(placement), diag_(diag) {}

    GltfMaterials write() {
        for (size_t m = 0; m < mesh_.materials.size(); ++m) out_.materials.push_back(material(m));
        std::sort(out_.extensions_used.begin(), out_.extensions_used.end());
        out_.extensions_used.erase(std::unique(out_.extensions_used.begin(), out_.extensions_used.end()),
                                   out_.extensions_used.end());
        return std::move(out_);
    }

private:
    ordered_json material(size_t index) {
        const Material& m = mesh_.materials[index];
        ordered_json json = ordered_json::object();
        if (!m.name.empty()) json["name"] = m.name;
        ordered_json pbr = ordered_json::object();
        if (m.base_color_factor != std::array<double, 4>{1, 1, 1, 1}) pbr["baseColorFactor"] = m.base_color_factor;
        add_texture(pbr, "baseColorTexture", m.base_color_texture, index, "basecolor");
        if (m.metallic_factor != 1) pbr["metallicFactor"] = m.metallic_factor;
        if (m.roughness_factor != 1) pbr["roughnessFactor"] = m.roughness_factor;
        add_texture(pbr, "metallicRoughnessTexture", m.metallic_roughness_texture, index, "metallicroughness");
        if (!pbr.empty()) json["pbrMetallicRoughness"] = pbr;
        if (add_texture(json, "normalTexture", m.normal_texture, index, "normal") && m.normal_scale != 1)
            json["normalTexture"]["scale"] = m.normal_scale;
        if (add_texture(json, "occlusionTexture", m.occlusion_texture, index, "occlusion") &&
            m.occlusion_strength != 1)
            json["occlusionTexture"]["strength"] = m.occlusion_strength;
        add_texture(json, "emissiveTexture", m.emissive_texture, index, "emissive");
        if (m.emissive_factor != std::array<double, 3>{0, 0, 0}) json["emissiveFactor"] = m.emissive_factor;
        if (m.emissive_strength != 1) {
            json["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", m.emissive_strength}};
            out_.extensions_used.push_back("KHR_materials_emissive_strength");
        }
        if (m.alpha_mode == AlphaMode::Mask) {
            json["alphaMode"] = "MASK";
            if (m.alpha_cutoff != 0.5) json["alphaCutoff"] = m.alpha_cutoff;
        } else if (m.alpha_mode == AlphaMode::Blend) {
            json["alphaMode"] = "BLEND";
        }
        if (m.double_sided) json["doubleSided"] = true;
        return json;
    }

    // Adds `key`: a textureInfo for `texture` when it is bound and the glTF
    // can hold it. Returns whether it did.
    bool add_texture(ordered_json& owner, const char* key, const std::optional<TextureRef>& texture, size_t material,
                     const char* slot) {
        if (!texture) return false;
        const std::string what = fmt::format("material {} {} texture", material, slot);
        if (!mesh_.uv.present()) {
            diag_.warn(fmt::format("glTF textures need UVs, which the mesh lacks: {} dropped", what));
            return false;
        }
        const std::string mime = texture->image.mime_type.empty() ? image_mime_type(texture->image.bytes)
                                                                   : texture->image.mime_type;
        if (!texture->image.bytes.empty() && mime != "image/png" && mime != "image/jpeg") {
            diag_.warn(fmt::format("glTF holds PNG and JPEG images only: {} ({}) dropped", what,
                                   texture->image.uri.empty() ? mime : texture->image.uri));
            return false;
        }
        owner[key] = {{"index", texture_index(*texture, fmt::format("{}_{}", material, slot))}};
        if (texture->uv_set >= uv_set_count(mesh_))
            diag_.warn(fmt::format("the mesh has {} UV set{}: {} moved from TEXCOORD_{} to TEXCOORD_0",
                                   uv_set_count(mesh_), uv_set_count(mesh_) == 1 ? "" : "s", what, texture->uv_set));
        else if (texture->uv_set != 0)
            owner[key]["texCoord"] = texture->uv_set;
        return true;
    }

    size_t texture_index(const TextureRef& texture, const std::string& hint) {
        ordered_json json = ordered_json::object();
        if (texture.sampler != TextureSampler{}) json["sampler"] = sampler_index(texture.sampler);
        json["source"] = image_index(texture.image, hint);
        return find_or_add(out_.textures, json);
    }

    size_t sampler_index(const TextureSampler& s) {
        ordered_json json = ordered_json::object();
        if (s.mag_filter != TextureFilter::Unset) json["magFilter"] = int(s.mag_filter);
        if (s.min_filter != TextureFilter::Unset) json["minFilter"] = int(s.min_filter);
        json["wrapS"] = int(s.wrap_s);
        json["wrapT"] = int(s.wrap_t);
        return find_or_add(out_.samplers, json);
    }

    size_t image_index(const ImageSource& image, const std::string& hint) {
        for (size_t i = 0; i < images_.size(); ++i)
            if (*images_[i] == image) return i;
        ordered_json json = ordered_json::object();
        if (image.bytes.empty()) {
            json["uri"] = escape_uri(image.uri);   // a reference only: kept as it was
        } else if (placement_.add_buffer_view) {
            json["bufferView"] = placement_.add_buffer_view(image.bytes);
            json["mimeType"] = image.mime_type.empty() ? image_mime_type(image.bytes) : image.mime_type;
        } else {
            auto [name, fresh] = placement_.names->name(image, hint);
            if (fresh) placement_.files->push_back({name, image.bytes});
            json["uri"] = escape_uri(name);
        }
        images_.push_back(&image);
        out_.images.push_back(std::move(json));
        return images_.size() - 1;
    }

    static size_t find_or_add(ordered_json& array, const ordered_json& item) {
        for (size_t i = 0; i < array.size(); ++i)
            if (array[i] == item) return i;
        array.push_back(item);
        return array.size() - 1;
    }

    const Mesh& mesh_;
    const GltfImagePlacement& placement_;
    Diagnostics& diag_;
    GltfMaterials out_;
    std::vector<const ImageSource*> images_;
};

}  // namespace

GltfMaterials write_gltf_materials(const Mesh& mesh, const GltfImagePlacement& placement, Diagnostics& diag) {
    return MaterialWriter(mesh, placement, diag).write();
}

}  // namespace meshtex::io
