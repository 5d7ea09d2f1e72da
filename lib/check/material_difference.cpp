// meshtex-diff's material comparison (diff.h, material_differences): the
// materials as data, slot by slot, so a texture that a conversion dropped or
// a factor it changed is reported by name.
#include <meshtex/diff.h>

#include <fmt/format.h>

#include <cmath>

namespace meshtex::diff {

namespace {

// float32 formats (glTF) round the factors.
constexpr double kFactorTolerance = 1e-6;

bool close(double a, double b) { return std::abs(a - b) <= kFactorTolerance; }

template <size_t N>
bool close(const std::array<double, N>& a, const std::array<double, N>& b) {
    for (size_t i = 0; i < N; ++i)
        if (!close(a[i], b[i])) return false;
    return true;
}

template <size_t N>
std::string text(const std::array<double, N>& v) {
    std::string out;
    for (size_t i = 0; i < N; ++i) out += fmt::format("{}{:.6g}", i ? "," : "", v[i]);
    return out;
}

// The same image: the same bytes when both were loaded, else the same file.
bool same_image(const ImageSource& a, const ImageSource& b) {
    if (!a.bytes.empty() && !b.bytes.empty()) return a.bytes == b.bytes;
    return a.uri == b.uri;
}

std::string image_name(const ImageSource& image) { return image.uri.empty() ? "embedded image" : image.uri; }

void compare_texture(const std::optional<TextureRef>& a, const std::optional<TextureRef>& b, std::string_view slot,
                     const std::string& where, std::vector<std::string>& out) {
    if (!a && !b) return;
    if (a && !b) return out.push_back(fmt::format("{}: {} texture missing ({})", where, slot, image_name(a->image)));
    if (!a) return out.push_back(fmt::format("{}: {} texture added ({})", where, slot, image_name(b->image)));
    if (!same_image(a->image, b->image))
        out.push_back(fmt::format("{}: {} texture shows another image ({} -> {})", where, slot, image_name(a->image),
                                  image_name(b->image)));
    if (!(a->sampler == b->sampler)) out.push_back(fmt::format("{}: {} texture's sampler differs", where, slot));
    if (a->uv_set != b->uv_set)
        out.push_back(fmt::format("{}: {} texture's UV set {} -> {}", where, slot, a->uv_set, b->uv_set));
}

void compare_factor(double a, double b, const char* name, const std::string& where, std::vector<std::string>& out) {
    if (!close(a, b)) out.push_back(fmt::format("{}: {} {:.6g} -> {:.6g}", where, name, a, b));
}

std::string material_label(const Material& m, size_t index) {
    return m.name.empty() ? fmt::format("material {}", index) : fmt::format("material {} ({})", index, m.name);
}

void compare_material(const Material& a, const Material& b, size_t index, std::vector<std::string>& out) {
    const std::string where = material_label(a, index);
    // A format that needs names (OBJ's newmtl) invents one for an unnamed
    // material: only two different names differ.
    if (!a.name.empty() && !b.name.empty() && a.name != b.name)
        out.push_back(fmt::format("{}: named '{}'", where, b.name));
    for (size_t s = 0; s < std::size(kTextureSlots); ++s)
        compare_texture(a.*kTextureSlots[s], b.*kTextureSlots[s], kTextureSlotNames[s], where, out);
    if (!close(a.base_color_factor, b.base_color_factor))
        out.push_back(fmt::format("{}: base colour factor {} -> {}", where, text(a.base_color_factor),
                                  text(b.base_color_factor)));
    if (!close(a.emissive_factor, b.emissive_factor))
        out.push_back(fmt::format("{}: emissive factor {} -> {}", where, text(a.emissive_factor),
                                  text(b.emissive_factor)));
    compare_factor(a.metallic_factor, b.metallic_factor, "metallic factor", where, out);
    compare_factor(a.roughness_factor, b.roughness_factor, "roughness factor", where, out);
    compare_factor(a.normal_scale, b.normal_scale, "normal scale", where, out);
    compare_factor(a.occlusion_strength, b.occlusion_strength, "occlusion strength", where, out);
    compare_factor(a.emissive_strength, b.emissive_strength, "emissive strength", where, out);
    if (a.alpha_mode != b.alpha_mode) out.push_back(fmt::format("{}: alpha mode differs", where));
    if (a.alpha_mode == AlphaMode::Mask) compare_factor(a.alpha_cutoff, b.alpha_cutoff, "alpha cutoff", where, out);
    if (a.double_sided != b.double_sided) out.push_back(fmt::format("{}: double-sidedness differs", where));
}

}  // namespace

std::vector<std::string> material_differences(const Mesh& reference, const Mesh& other) {
    std::vector<std::string> out;
    const size_t shared = std::min(reference.materials.size(), other.materials.size());
    for (size_t i = 0; i < shared; ++i) compare_material(reference.materials[i], other.materials[i], i, out);
    for (size_t i = shared; i < reference.materials.size(); ++i)
        out.push_back(material_label(reference.materials[i], i) + " missing");
    for (size_t i = shared; i < other.materials.size(); ++i)
        out.push_back(material_label(other.materials[i], i) + " added");
    return out;
}

}  // namespace meshtex::diff
