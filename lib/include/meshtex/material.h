// meshtex core: materials as data, the glTF 2.0 metallic-roughness model
// (glTF 2.0 spec, section 3.9) that OBJ's .mtl keys also map to. A Mesh
// holds a list of them and a material index per face (core.h); the io
// module reads and writes them (glTF materials, OBJ mtllib/usemtl).
//
// Colour spaces follow glTF's rules and nothing here converts: the base
// colour and emissive textures hold sRGB-encoded colour, the normal,
// occlusion and metallic-roughness textures hold linear data. The factors
// are linear.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace meshtex {

// The image a texture shows: a file beside the mesh, embedded bytes, or
// both (an image read from a file keeps its name, so a writer that puts
// images beside its output can reuse it).
struct ImageSource {
    // A path relative to the mesh file, '/'-separated, not %-escaped; "" for
    // an image that has only bytes.
    std::string uri;
    // The encoded file (PNG, JPEG ...), byte for byte; "" when the image was
    // not loaded (only `uri` is known).
    std::string bytes;
    // "image/png", "image/jpeg" (glTF's core types), another type, or "".
    std::string mime_type;

    bool empty() const { return uri.empty() && bytes.empty(); }
    friend bool operator==(const ImageSource&, const ImageSource&) = default;
};

// The MIME type of encoded image bytes from their magic number: "image/png",
// "image/jpeg", or "" for anything else. Cost: a look at 8 bytes.
std::string image_mime_type(std::string_view bytes);

// glTF's sampler wrap modes (spec 5.26); the enumerators' values are the
// GL constants glTF stores.
enum class TextureWrap : uint16_t { Repeat = 10497, ClampToEdge = 33071, MirroredRepeat = 33648 };

// glTF's sampler filters (spec 5.26): Unset leaves the choice to the
// renderer; magnification uses only Nearest and Linear.
enum class TextureFilter : uint16_t {
    Unset = 0,
    Nearest = 9728,
    Linear = 9729,
    NearestMipmapNearest = 9984,
    LinearMipmapNearest = 9985,
    NearestMipmapLinear = 9986,
    LinearMipmapLinear = 9987,
};

struct TextureSampler {
    TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
    TextureFilter mag_filter = TextureFilter::Unset, min_filter = TextureFilter::Unset;
    friend bool operator==(const TextureSampler&, const TextureSampler&) = default;
};

// A texture bound to a material slot: the image, how it is sampled, and
// which UV set (glTF texCoord, TEXCOORD_n) maps it.
struct TextureRef {
    ImageSource image;
    TextureSampler sampler;
    uint32_t uv_set = 0;
    friend bool operator==(const TextureRef&, const TextureRef&) = default;
};

enum class AlphaMode { Opaque, Mask, Blend };

// One material, with glTF's defaults (spec 5.19): white, fully metallic and
// rough, opaque, single-sided, no textures.
struct Material {
    std::string name;
    std::array<double, 4> base_color_factor{1, 1, 1, 1};   // linear RGBA
    std::optional<TextureRef> base_color_texture;          // sRGB colour, alpha in A
    std::optional<TextureRef> normal_texture;              // tangent space, OpenGL (Y+) orientation
    double normal_scale = 1;
    std::optional<TextureRef> occlusion_texture;           // linear, R channel
    double occlusion_strength = 1;
    std::optional<TextureRef> metallic_roughness_texture;  // linear, G roughness, B metallic
    double metallic_factor = 1, roughness_factor = 1;
    std::array<double, 3> emissive_factor{0, 0, 0};        // linear RGB
    std::optional<TextureRef> emissive_texture;            // sRGB colour
    double emissive_strength = 1;                          // KHR_materials_emissive_strength
    AlphaMode alpha_mode = AlphaMode::Opaque;
    double alpha_cutoff = 0.5;                             // for AlphaMode::Mask
    bool double_sided = false;

    friend bool operator==(const Material&, const Material&) = default;
};

// The texture slots of a material, in a fixed order, for code that treats
// every bound texture alike (writers collecting images, programs warning
// that textures no longer fit).
inline constexpr std::optional<TextureRef> Material::*kTextureSlots[] = {
    &Material::base_color_texture, &Material::normal_texture, &Material::occlusion_texture,
    &Material::metallic_roughness_texture, &Material::emissive_texture};

// The slots' names as reports and messages say them, in kTextureSlots order.
inline constexpr std::string_view kTextureSlotNames[] = {"base colour", "normal", "occlusion", "metallic-roughness",
                                                         "emissive"};

// Whether any texture slot of `material` is bound.
bool has_textures(const Material& material);

}  // namespace meshtex
