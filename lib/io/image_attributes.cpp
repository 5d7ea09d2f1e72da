// Text attributes read back from an image's header. Walked here by hand
// rather than through OpenImageIO because read_image hands over pixels only,
// and the header walks are short: PNG's chunk list (png_chunks.h) and
// OpenEXR's attribute list (name, type name, size, value, ended by an empty
// name; OpenEXR file layout, "Header Attributes").
#include <meshtex/image_attributes.h>

#include "png_chunks.h"

#include <cstdint>

namespace meshtex {

namespace {

using Attributes = std::vector<std::pair<std::string, std::string>>;

bool ours(std::string_view key) { return key.substr(0, 5) != "oiio:"; }

void read_png_text(std::string_view bytes, Attributes& out) {
    io::visit_png_header_chunks(bytes, [&](std::string_view type, std::string_view data) {
        if (type != "tEXt") return true;
        const size_t nul = data.find('\0');
        if (nul == std::string_view::npos) return true;
        const std::string_view key = data.substr(0, nul);
        if (ours(key)) out.emplace_back(std::string(key), std::string(data.substr(nul + 1)));
        return true;
    });
}

// The zero-terminated string at `at`, advancing past it; false past the end.
bool c_string(std::string_view bytes, size_t& at, std::string_view& out) {
    const size_t nul = bytes.find('\0', at);
    if (nul == std::string_view::npos) return false;
    out = bytes.substr(at, nul - at);
    at = nul + 1;
    return true;
}

void read_exr_text(std::string_view bytes, Attributes& out) {
    constexpr std::string_view magic("\x76\x2f\x31\x01", 4);
    if (bytes.substr(0, 4) != magic || bytes.size() < 8) return;
    for (size_t at = 8;;) {
        std::string_view name, type;
        if (!c_string(bytes, at, name) || name.empty() || !c_string(bytes, at, type)) return;
        if (bytes.size() - at < 4) return;
        uint32_t size = 0;
        for (size_t k = 0; k < 4; ++k) size |= uint32_t(uint8_t(bytes[at + k])) << (8 * k);   // little-endian
        at += 4;
        if (size > bytes.size() - at) return;
        if (type == "string" && ours(name)) out.emplace_back(std::string(name), std::string(bytes.substr(at, size)));
        at += size;
    }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> read_image_attributes(std::string_view bytes) {
    Attributes out;
    read_png_text(bytes, out);
    read_exr_text(bytes, out);
    return out;
}

}  // namespace meshtex
