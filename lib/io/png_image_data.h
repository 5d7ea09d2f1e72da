// The image data of a PNG decoded without libspng, for the layouts meshtex
// reads most (non-interlaced, 8 or 16 bits per sample): every chunk's CRC
// checked, the zlib stream inflated by libdeflate, which is several times
// faster than zlib's inflate that libspng and libpng call, and the rows
// unfiltered. A file written in independent bands (kPngBandsChunk, as our
// encoder writes anything over one band) decodes on all cores, band by
// band; any other file inflates as one stream. Written here because no
// Debian library inflates a PNG with libdeflate or in parallel. Internal to
// the io module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace meshtex::io {

struct PngImageData {
    uint32_t width = 0, height = 0;
    int bit_depth = 0;          // 8 or 16
    int channels = 0;           // 1 to 4: grey, grey-alpha, RGB, RGBA
    bool interlaced = false;
    bool transparency = false;  // a tRNS chunk
    std::vector<std::string_view> idat;   // each IDAT chunk's data, in order
    uint32_t band_rows = 0;     // from kPngBandsChunk when it matches the IDAT chunks, else 0

    size_t pixel_bytes() const { return size_t(channels) * size_t(bit_depth / 8); }
    size_t row_bytes() const { return size_t(width) * pixel_bytes(); }
};

// The structure of a PNG of whole-byte samples without a palette: IHDR
// checked, every chunk whole with a matching CRC (but one cut off after
// the image data, which libpng reads too), the IDAT chunks consecutive.
// nullopt for anything else, whether damaged or only unusual (a palette,
// 1 to 4 bits, an unknown critical chunk): the caller then asks libspng,
// which decodes what it can and names what is wrong.
std::optional<PngImageData> parse_png_image_data(std::string_view bytes);

// Receives `count` unfiltered rows starting at image row `first`; row r's
// bytes start at rows + r * stride. Called from several threads at once,
// for disjoint rows.
using PngRowSink = std::function<void(size_t first, size_t count, const uint8_t* rows, size_t stride)>;

// Inflates and unfilters the rows of `data` (not interlaced), handing each
// batch to `sink`; `done_rows(n)` counts rows as they finish. Returns false
// if the stream is damaged (a bad deflate block, the wrong size, an Adler-32
// mismatch, an unknown filter), rows handed over so far then being
// meaningless. The same rows come out for any thread count.
bool decode_png_rows(const PngImageData& data, const PngRowSink& sink, const std::function<void(size_t)>& done_rows);

}  // namespace meshtex::io
