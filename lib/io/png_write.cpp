// meshtex's PNG encoder (png_codec.h): samples quantized as OpenImageIO's
// path does, rows filtered per row (png_filter.h) and deflated in bands of a
// fixed size on all cores (zlib_bands.h), one IDAT chunk per band, the
// bands declared in a private chunk (kPngBandsChunk) so our decoder can
// inflate them on all cores too.
#include "png_codec.h"
#include "png_chunks.h"
#include "png_filter.h"
#include "zlib_bands.h"

#include <libdeflate.h>

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

namespace meshtex::io {

namespace {

// Uncompressed bytes per band: large enough that the 32 KiB window each band
// starts without and its block headers cost little (0.1 % of the size of a
// 4096 x 4096 map against one stream), small enough that a 1k image still
// gives both cores work. A constant, so the bytes never depend on the
// thread count.
constexpr size_t kBandBytes = size_t(1) << 19;

std::string be32(uint32_t v) {
    return {char(v >> 24), char(v >> 16 & 0xff), char(v >> 8 & 0xff), char(v & 0xff)};
}

// A chunk whose data is `parts` joined: length, type, data, CRC-32 of type
// and data.
void append_chunk(std::string& png, std::string_view type, std::initializer_list<std::string_view> parts) {
    size_t size = 0;
    for (std::string_view part : parts) size += part.size();
    assert(type.size() == 4 && size < (size_t(1) << 31));
    png += be32(uint32_t(size));
    const size_t start = png.size();
    png += type;
    for (std::string_view part : parts) png += part;
    png += be32(libdeflate_crc32(0, png.data() + start, png.size() - start));
}

void append_chunk(std::string& png, std::string_view type, std::string_view data) {
    append_chunk(png, type, {data});
}

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(uint8_t(x)) == std::tolower(uint8_t(y));
           });
}

// The chunks OpenImageIO's PNG writer gives a colour space: gAMA, sRGB
// (absolute colorimetric) and cHRM (Rec. 709 primaries, D65) for sRGB, gAMA
// 1.0 for linear, gAMA 1/G for GammaG; and the name in a tEXt chunk, which
// OpenImageIO reads back.
void append_colour_chunks(std::string& png, const std::string& color_space) {
    if (color_space.empty()) return;
    if (iequals(color_space, "sRGB")) {
        append_chunk(png, "gAMA", be32(45455));
        append_chunk(png, "sRGB", std::string(1, '\3'));
        std::string chrm;
        for (uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) chrm += be32(v);
        append_chunk(png, "cHRM", chrm);
    } else if (iequals(color_space, "linear")) {
        append_chunk(png, "gAMA", be32(100000));
    } else if (color_space.size() > 5 && iequals(color_space.substr(0, 5), "Gamma")) {
        const double gamma = std::atof(color_space.c_str() + 5);
        if (gamma > 0) append_chunk(png, "gAMA", be32(uint32_t(std::lround(100000.0 / gamma))));
    }
    append_chunk(png, "tEXt", "oiio:ColorSpace" + std::string(1, '\0') + color_space);
}

// Clamps to [0, 1] (NaN to 0) and rounds to nearest, ties away from zero,
// exactly as the OpenImageIO path quantizes (floor(v * scale + 0.5), here
// by truncation, the same for a positive argument, and vectorised);
// big-endian, as PNG stores.
template <class T>
void quantize_row(const float* in, size_t count, uint8_t* out) {
    constexpr double scale = double(std::numeric_limits<T>::max());
    for (size_t i = 0; i < count; ++i) {
        const float v = in[i] >= 0.0f ? std::min(in[i], 1.0f) : 0.0f;   // NaN compares false
        const auto q = T(int32_t(double(v) * scale + 0.5));
        if constexpr (sizeof(T) == 1) {
            out[i] = q;
        } else {
            out[2 * i] = uint8_t(q >> 8);
            out[2 * i + 1] = uint8_t(q & 0xff);
        }
    }
}

struct Layout {
    size_t row_bytes;     // unfiltered, without the filter byte
    size_t pixel_bytes;   // PNG's bpp
    int sample_bytes;
};

// The image's rows [first_row, first_row + rows), asked of the producer
// into `samples` (or wherever it holds them), quantized into `out`.
void quantize_rows(const ImageRows& image, const Layout& layout, size_t first_row, size_t rows,
                   std::vector<float>& samples, uint8_t* out) {
    const size_t values = image.row_values();
    samples.resize(rows * values);
    const float* band = image.rows(first_row, rows, samples.data());
    for (size_t r = 0; r < rows; ++r) {
        const float* in = band + r * values;
        uint8_t* row = out + r * layout.row_bytes;
        layout.sample_bytes == 1 ? quantize_row<uint8_t>(in, values, row) : quantize_row<uint16_t>(in, values, row);
    }
}

struct Band {
    std::string deflated;
    uint32_t adler = 1;
    size_t filtered_size = 0;
};

// Quantizes, filters and deflates rows [first_row, first_row + rows). The
// band's first row is filtered without the row above (None or Sub), so a
// band decodes alone: bands share nothing, in either direction.
// The buffers are the worker thread's own, kept from band to band: fresh
// ones would cost page faults, which the kernel serialises, at every band.
Band encode_band(const ImageRows& image, const Layout& layout, size_t first_row, size_t rows, int level, bool last) {
    const size_t stride = layout.row_bytes + 1;
    thread_local std::vector<float> samples;
    thread_local std::vector<uint8_t> raw, filtered;
    raw.resize(layout.row_bytes * rows);
    filtered.resize(stride * rows);
    quantize_rows(image, layout, first_row, rows, samples, raw.data());
    for (size_t r = 0; r < rows; ++r) {
        const uint8_t* row = raw.data() + r * layout.row_bytes;
        const uint8_t* above = r > 0 ? row - layout.row_bytes : nullptr;
        filter_png_row(row, above, layout.row_bytes, layout.pixel_bytes, filtered.data() + r * stride);
    }
    Band band;
    band.filtered_size = stride * rows;
    band.adler = adler32(1, filtered.data(), band.filtered_size);
    band.deflated = deflate_band(filtered.data(), band.filtered_size, level, last);
    return band;
}

}  // namespace

bool png_writable(int channels, const ImageWriteOptions& options) {
    return channels >= 1 && channels <= 4 &&
           (options.type == PixelType::UInt8 || options.type == PixelType::UInt16);
}

std::string write_png(const ImageRows& image, const std::string& name, const ImageWriteOptions& options) {
    assert(png_writable(image.channels, options));
    assert(image.width > 0 && image.height > 0);
    const int level = options.png_level;
    if (level < 0 || level > kMaxDeflateLevel)
        throw Error(ExitStatus::Usage, name,
                    fmt::format("ImageWriteOptions::png_level {} is outside 0 (stored) to 12 (smallest)", level))
            .naming({"ImageWriteOptions::png_level"});

    Layout layout;
    layout.sample_bytes = options.type == PixelType::UInt8 ? 1 : 2;
    layout.pixel_bytes = size_t(image.channels) * size_t(layout.sample_bytes);
    layout.row_bytes = size_t(image.width) * layout.pixel_bytes;

    const size_t rows_per_band = std::max<size_t>(1, kBandBytes / (layout.row_bytes + 1));
    const size_t height = size_t(image.height);
    const size_t band_count = (height + rows_per_band - 1) / rows_per_band;
    std::vector<Band> bands(band_count);
    ProgressCounter progress(options.progress, height);
    parallel_for(band_count, 1, [&](size_t begin, size_t end) {
        for (size_t b = begin; b < end; ++b) {
            const size_t first = b * rows_per_band, rows = std::min(rows_per_band, height - first);
            bands[b] = encode_band(image, layout, first, rows, level, b + 1 == band_count);
            progress.add(rows);
        }
    });
    progress.finish();

    size_t size = 256 + 12 * band_count;
    for (const auto& [key, value] : options.attributes) size += 13 + key.size() + value.size();
    for (const Band& band : bands) size += band.deflated.size();
    std::string png;
    png.reserve(size);
    png += kPngSignature;
    static constexpr uint8_t kColourType[5] = {0, 0, 4, 2, 6};   // grey, grey-alpha, RGB, RGBA
    std::string ihdr = be32(uint32_t(image.width)) + be32(uint32_t(image.height));
    ihdr += {char(8 * layout.sample_bytes), char(kColourType[image.channels]), '\0', '\0', '\0'};
    append_chunk(png, "IHDR", ihdr);
    append_colour_chunks(png, options.color_space);
    // Keys and values were checked by write_image against tEXt's rules.
    for (const auto& [key, value] : options.attributes)
        append_chunk(png, "tEXt", {key, std::string_view("", 1), value});
    if (band_count > 1) append_chunk(png, kPngBandsChunk, be32(uint32_t(rows_per_band)));
    uint32_t adler = 1;
    for (size_t b = 0; b < band_count; ++b) {
        adler = adler32_join(adler, bands[b].adler, bands[b].filtered_size);
        const std::string header = b == 0 ? zlib_header(level) : "";
        const std::string trailer = b + 1 == band_count ? be32(adler) : "";
        append_chunk(png, "IDAT", {header, bands[b].deflated, trailer});
        std::string().swap(bands[b].deflated);
    }
    append_chunk(png, "IEND", "");
    return png;
}

}  // namespace meshtex::io
