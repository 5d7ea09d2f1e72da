// Internal to the image codec module (image.cpp): a first look at an
// OpenEXR file's headers, before OpenEXR's own, for the claims OpenEXR 3.1
// acts on before it finds the file short of them, spending seconds and
// gigabytes on a few hundred bytes (found by fuzz.image, tests/fuzz).
#pragma once

#include <string>
#include <string_view>

namespace meshtex::io {

// Throws Error(InvalidInput, name) for an OpenEXR file (known by its magic
// number; other bytes return at once) with
// - a header attribute that ends past the end of the file;
// - a data window of more chunks than the rest of the file can hold
//   offsets for (8 bytes each), or of more samples than kExrSamplesPerByte
//   per byte of the file;
// - in a single-part scanline file, a chunk outside the file, or holding
//   more rows than its compression could make of its stored bytes.
// Deep parts are left out of the data-window checks; anything else
// malformed is left to OpenEXR, whose messages name it. Linear in the
// header's size.
void check_exr_header(std::string_view bytes, const std::string& name);

// No OpenEXR compression stores more samples in a byte: the densest, DWAB
// on a blank half-float image, stores about 10^4 (16384^2 x 4 in 107 kB;
// its bound, one DC value and one end-of-block code per 64 samples behind
// deflate's 1032:1, is 16512), every other codec far fewer.
inline constexpr double kExrSamplesPerByte = 65536;

}  // namespace meshtex::io
