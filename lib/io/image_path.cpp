// Telling image paths from mesh paths by extension (io.h), without
// OpenImageIO, so mesh-only programs need not link it.
#include <meshtex/io.h>

#include <cctype>

namespace meshtex {

std::string image_extension(std::string_view path) {
    const size_t dot = path.rfind('.');
    if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return "";
    std::string ext(path.substr(dot + 1));
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == "tiff" ? "tif" : ext;
}

bool is_image_path(std::string_view path) {
    const std::string ext = image_extension(path);
    for (const char* image : {"png", "exr", "tif", "jpg", "jpeg", "hdr", "pfm", "tga", "bmp", "ppm", "pgm"})
        if (ext == image) return true;
    return false;
}

}  // namespace meshtex
