// What a PNG's chunks before its image data say about colour, read from the
// bytes: shared by meshtex's PNG reader and OpenImageIO's codec module,
// which cannot tell an untagged PNG from an sRGB one (it reports "sRGB" for
// a PNG with no colour chunk at all, the usual way data maps are stored).
// Header-only, so the codec module needs no library of ours. Internal to
// the io module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace meshtex::io {

inline constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);

// Calls visit(type, data) for each whole chunk before the first IDAT, in
// file order, until visit returns false.
template <class Visit>
void visit_png_header_chunks(std::string_view bytes, Visit visit) {
    if (bytes.substr(0, 8) != kPngSignature) return;
    auto be32 = [&](size_t at) {
        uint32_t v = 0;
        for (size_t k = 0; k < 4; ++k) v = v << 8 | uint8_t(bytes[at + k]);
        return v;
    };
    for (size_t at = 8; at + 8 <= bytes.size();) {
        const uint32_t size = be32(at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (type == "IDAT" || size > bytes.size() - at - 8) break;
        if (!visit(type, bytes.substr(at + 8, size))) break;
        at += size_t(size) + 12;
    }
}

// Whether a PNG declares its samples sRGB-encoded: an sRGB chunk, an ICC
// profile, or a gAMA chunk other than linear, whichever comes first.
inline bool png_declares_srgb(std::string_view bytes) {
    bool srgb = false;
    visit_png_header_chunks(bytes, [&](std::string_view type, std::string_view data) {
        if (type == "sRGB" || type == "iCCP") return !(srgb = true);
        if (type != "gAMA" || data.size() != 4) return true;
        // gAMA stores 100000 / gamma: 100000 is linear, 45455 the sRGB curve.
        uint32_t g = 0;
        for (char c : data) g = g << 8 | uint8_t(c);
        srgb = g < 90000;
        return false;
    });
    return srgb;
}

}  // namespace meshtex::io
