// Names for the files written beside a mesh file: images, .mtl, .bin.
#include "side_file_names.h"

#include <fmt/format.h>

namespace meshtex::io {

std::string file_stem(std::string_view file_name) {
    size_t dot = file_name.find_last_of('.');
    return std::string(dot == std::string_view::npos || dot == 0 ? file_name : file_name.substr(0, dot));
}

std::string image_file_extension(const ImageSource& image) {
    std::string mime = image.mime_type.empty() ? image_mime_type(image.bytes) : image.mime_type;
    if (mime == "image/png") return "png";
    if (mime == "image/jpeg") return "jpg";
    size_t dot = image.uri.find_last_of('.'), slash = image.uri.find_last_of('/');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) return image.uri.substr(dot + 1);
    return "bin";
}

// A name safe to put beside the mesh: no directory part, no "..", no
// characters that mean something to a shell or a URI parser.
static std::string plain_base_name(std::string_view uri) {
    size_t slash = uri.find_last_of("/\\");
    std::string_view base = slash == std::string_view::npos ? uri : uri.substr(slash + 1);
    if (base.empty() || base == "." || base == ".." || uri.find(':') != std::string_view::npos) return {};
    for (char c : base)
        if (c < 0x20 || c == '"' || c == '%' || c == '?' || c == '#') return {};
    return std::string(base);
}

std::pair<std::string, bool> ImageFileNames::name(const ImageSource& image, std::string_view hint) {
    for (const auto& [name, named] : by_name_)
        if (*named == image) return {name, false};
    std::string base = plain_base_name(image.uri);
    if (base.empty()) base = fmt::format("{}_{}.{}", stem_, hint, image_file_extension(image));
    std::string name = base;
    for (int n = 2; by_name_.count(name); ++n) {
        size_t dot = base.find_last_of('.');
        name = dot == std::string::npos ? fmt::format("{}_{}", base, n)
                                        : fmt::format("{}_{}{}", base.substr(0, dot), n, base.substr(dot));
    }
    by_name_.emplace(name, &image);
    return {name, true};
}

std::string escape_uri(std::string_view path) {
    std::string out;
    for (unsigned char c : path) {
        bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                     c == '.' || c == '_' || c == '~' || c == '/';
        out += plain ? std::string(1, char(c)) : fmt::format("%{:02X}", c);
    }
    return out;
}

}  // namespace meshtex::io
