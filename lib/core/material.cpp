// Material helpers: image types by magic number, bound-texture queries.
#include <meshtex/core.h>

namespace meshtex {

std::string image_mime_type(std::string_view bytes) {
    if (bytes.starts_with("\x89PNG\r\n\x1a\n")) return "image/png";
    if (bytes.starts_with("\xFF\xD8\xFF")) return "image/jpeg";
    return {};
}

bool has_textures(const Material& material) {
    for (auto slot : kTextureSlots)
        if (material.*slot) return true;
    return false;
}

bool has_bound_textures(const Mesh& mesh, std::optional<uint32_t> uv_set) {
    std::vector<bool> used(mesh.materials.size(), false);
    for (uint32_t m : mesh.face_material) used[m] = true;
    for (size_t m = 0; m < mesh.materials.size(); ++m) {
        if (!used[m]) continue;
        for (auto slot : kTextureSlots) {
            const std::optional<TextureRef>& texture = mesh.materials[m].*slot;
            if (texture && (!uv_set || texture->uv_set == *uv_set)) return true;
        }
    }
    return false;
}

}  // namespace meshtex
