// glTF extensions the reader knows: the ones it reads, the ones it may skip
// because the geometry it returns does not depend on them, and the policy
// for everything else.
#include "gltf_extensions.h"

#include "formats.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace meshtex::io::gltf {

using json = nlohmann::json;

// Read: the geometry they encode (or, KHR_texture_transform, the UVs they
// move) reaches the Mesh.
constexpr const char* kReadExtensions[] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization",
                                           "EXT_meshopt_compression", "KHR_texture_transform",
                                           "KHR_materials_emissive_strength"};

// Skippable: they only add data meshtex does not model.
constexpr const char* kSkippableExtensions[] = {"KHR_texture_basisu", "EXT_texture_webp", "KHR_lights_punctual",
                                                "KHR_materials_variants"};

static bool listed(const std::string& name, const auto& list) {
    return std::any_of(std::begin(list), std::end(list), [&](const char* k) { return name == k; });
}

static bool skippable(const std::string& name) {
    return name.starts_with("KHR_materials_") || listed(name, kSkippableExtensions);
}

// The names of the string array `key`, or none when absent.
static std::vector<std::string> names(const json& root, const char* key, const MeshReadOptions& options) {
    std::vector<std::string> out;
    auto it = root.find(key);
    if (it == root.end()) return out;
    const std::string where = std::string("/") + key;
    if (!it->is_array()) fail(options, "must be an array", where);
    for (const json& name : *it) {
        if (!name.is_string()) fail(options, "must hold strings", where);
        out.push_back(name.get<std::string>());
    }
    return out;
}

void check_extensions(const json& root, const MeshReadOptions& options, Diagnostics& diag) {
    std::vector<std::string> required = names(root, "extensionsRequired", options);
    for (const std::string& name : required)
        if (!listed(name, kReadExtensions) && !skippable(name))
            throw Error(ExitStatus::Unsupported, options.name,
                        fmt::format("required extension {} is not supported", name), "/extensionsRequired");
    std::set<std::string> used;  // sorted and unique, so the warnings are deterministic
    for (std::string& name : names(root, "extensionsUsed", options)) used.insert(std::move(name));
    for (std::string& name : required) used.insert(std::move(name));
    for (const std::string& name : used) {
        if (listed(name, kReadExtensions)) continue;
        if (skippable(name))
            diag.warn_unmodelled(fmt::format("glTF extension {} is not read: ignored", name));
        else
            diag.warn(fmt::format("glTF extension {} is not supported: ignored (it is optional)", name));
    }
}

}  // namespace meshtex::io::gltf
