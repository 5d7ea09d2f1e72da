// Packing a finished asset: texture images as glTF holds them (PNG and
// JPEG byte for byte), the green flip of a Y- normal map, material checks,
// and one material bound to every face.
#include "side_file_names.h"

#include <meshtex/io.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex {

static std::string base_name(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

ImageSource texture_image_from_file(std::string bytes, const std::string& path) {
    std::string mime = image_mime_type(bytes);
    if (mime.empty())
        throw Error(ExitStatus::Unsupported, path,
                    "textures must be PNG or JPEG, the image types glTF holds (convert it first, e.g. with "
                    "oiiotool, choosing the bit depth and colour space)");
    return {base_name(path), std::move(bytes), std::move(mime)};
}

ImageSource flip_normal_green(const ImageSource& image, int png_level) {
    const std::string name = image.uri.empty() ? "normal.png" : image.uri;
    ImageSourceFormat format;
    Image pixels = read_image(image.bytes, name, &format);
    if (pixels.channels < 2)
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("a normal map needs a green channel; this image has {}", pixels.channels));
    for (int y = 0; y < pixels.height; ++y)
        for (int x = 0; x < pixels.width; ++x) pixels.at(x, y, 1) = 1.0f - pixels.at(x, y, 1);
    ImageWriteOptions options;
    options.type = format.bits > 8 ? PixelType::UInt16 : PixelType::UInt8;
    options.color_space = "Raw";
    options.png_level = png_level;
    const std::string uri = io::file_stem(name) + "_y-up.png";
    std::string bytes = write_image(pixels, uri, options);
    return {uri, std::move(bytes), "image/png"};
}

void check_material(const Material& m) {
    auto in_unit = [](double v) { return v >= 0 && v <= 1; };
    auto check = [](bool ok, const char* field, const char* range) {
        if (!ok)
            throw Error(ExitStatus::Usage, "", fmt::format("Material::{} must be {}", field, range))
                .naming({fmt::format("Material::{}", field)});
    };
    check(std::all_of(m.base_color_factor.begin(), m.base_color_factor.end(), in_unit), "base_color_factor",
          "four numbers in [0, 1]");
    check(in_unit(m.metallic_factor), "metallic_factor", "in [0, 1]");
    check(in_unit(m.roughness_factor), "roughness_factor", "in [0, 1]");
    check(std::all_of(m.emissive_factor.begin(), m.emissive_factor.end(), in_unit), "emissive_factor",
          "three numbers in [0, 1]");
    check(m.emissive_strength >= 0 && std::isfinite(m.emissive_strength), "emissive_strength",
          "a finite number >= 0");
    check(m.alpha_cutoff >= 0 && std::isfinite(m.alpha_cutoff), "alpha_cutoff", "a finite number >= 0");
    check(std::isfinite(m.normal_scale), "normal_scale", "a finite number");
    check(in_unit(m.occlusion_strength), "occlusion_strength", "in [0, 1]");
}

void bind_material(Mesh& mesh, const Material& material, const std::string& name, Diagnostics& diag) {
    if (has_textures(material) && !mesh.uv.present())
        throw Error(ExitStatus::InvalidInput, name,
                    "the mesh has no UVs, so it cannot show textures (assign them with meshtex-uv or meshtex-atlas)");
    if (!material.normal_texture && mesh.tangent.present()) {
        mesh.tangent = Channel{4, {}, {}};
        diag.note("tangents dropped: they serve only a normal map, and none is bound");
    }
    mesh.materials = {material};
    mesh.face_material.assign(mesh.face_count(), 0);
}

}  // namespace meshtex
