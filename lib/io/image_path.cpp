// Telling image paths from mesh paths by extension (io.h), without
// OpenImageIO, so mesh-only programs need not link it.
#include <meshtex/io.h>

#include <fmt/format.h>

#include <cctype>

namespace meshtex {

std::string image_extension(std::string_view path) {
    const size_t dot = path.rfind('.');
    if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return "";
    std::string ext(path.substr(dot + 1));
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == "tiff" ? "tif" : ext;
}

PixelType pixel_type_for_bits(const std::string& format, int bits, std::string_view what) {
    if (format == "png" && (bits == 8 || bits == 16)) return bits == 8 ? PixelType::UInt8 : PixelType::UInt16;
    if (format == "tif" && bits != 32) return bits == 8 ? PixelType::UInt8 : PixelType::UInt16;
    if (format == "tif") return PixelType::Float;
    if (format == "exr" && bits != 8) return bits == 16 ? PixelType::Half : PixelType::Float;
    if (format != "png" && format != "exr" && format != "tif")
        throw Error(ExitStatus::Usage, "",
                    fmt::format("cannot write {} as '{}': use png, exr or tif (or pixel_type_for_bits(format))", what,
                                format))
            .naming({"pixel_type_for_bits(format)"});
    throw Error(ExitStatus::Usage, "",
                fmt::format("pixel_type_for_bits(bits) {} does not fit {}: png takes 8 or 16, exr 16 (half) or 32, "
                            "tif 8, 16 or 32",
                            bits, format))
        .naming({"pixel_type_for_bits(bits)"});
}

bool is_image_path(std::string_view path) {
    const std::string ext = image_extension(path);
    for (const char* image : {"png", "exr", "tif", "jpg", "jpeg", "hdr", "pfm", "tga", "bmp", "ppm", "pgm"})
        if (ext == image) return true;
    return false;
}

}  // namespace meshtex
