// PNG image data through libdeflate (png_image_data.h): the chunk walk, the
// banded decode on all cores and the one-stream decode for other files.
#include "png_image_data.h"
#include "png_chunks.h"
#include "png_codec.h"
#include "png_filter.h"
#include "zlib_bands.h"

#include <meshtex/core.h>

#include <libdeflate.h>

#include <atomic>
#include <memory>
#include <string>

namespace meshtex::io {

namespace {

uint32_t be32(const char* p) {
    return uint32_t(uint8_t(p[0])) << 24 | uint32_t(uint8_t(p[1])) << 16 | uint32_t(uint8_t(p[2])) << 8 |
           uint32_t(uint8_t(p[3]));
}

int channels_of_colour_type(uint8_t type) {
    switch (type) {
        case 0: return 1;   // grey
        case 4: return 2;   // grey-alpha
        case 2: return 3;   // RGB
        case 6: return 4;   // RGBA
        default: return 0;  // palette, or not a colour type
    }
}

// IHDR's fields, as the specification allows them for whole-byte samples.
bool read_header(std::string_view ihdr, PngImageData& data) {
    if (ihdr.size() != 13) return false;
    data.width = be32(ihdr.data());
    data.height = be32(ihdr.data() + 4);
    data.bit_depth = uint8_t(ihdr[8]);
    data.channels = channels_of_colour_type(uint8_t(ihdr[9]));
    const uint8_t compression = uint8_t(ihdr[10]), filter = uint8_t(ihdr[11]), interlace = uint8_t(ihdr[12]);
    data.interlaced = interlace == 1;
    constexpr uint32_t kMaxSide = 0x7fffffff;
    return data.width > 0 && data.width <= kMaxSide && data.height > 0 && data.height <= kMaxSide &&
           (data.bit_depth == 8 || data.bit_depth == 16) && data.channels > 0 && compression == 0 && filter == 0 &&
           interlace <= 1;
}

bool is_critical(std::string_view type) { return (uint8_t(type[0]) & 0x20) == 0; }

struct DecompressorDeleter {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};
using Decompressor = std::unique_ptr<libdeflate_decompressor, DecompressorDeleter>;

Decompressor new_decompressor() {
    Decompressor d(libdeflate_alloc_decompressor());
    if (!d) throw std::bad_alloc();
    return d;
}

// Unfilters `count` rows of `stride` bytes in place (filter type, then the
// row); `above` is the unfiltered row before the first, or null at the top
// of the image.
bool unfilter_rows(uint8_t* rows, size_t count, size_t stride, const uint8_t* above, size_t pixel_bytes) {
    for (size_t r = 0; r < count; ++r) {
        uint8_t* row = rows + r * stride;
        if (!unfilter_png_row(row, above, stride - 1, pixel_bytes)) return false;
        above = row + 1;
    }
    return true;
}

// A zlib header (RFC 1950) libdeflate's raw decoder can follow: deflate,
// a window of at most 32 KiB, no preset dictionary, the check bits right.
bool zlib_header_ok(std::string_view stream) {
    if (stream.size() < 2) return false;
    const uint8_t cmf = uint8_t(stream[0]), flg = uint8_t(stream[1]);
    return (cmf & 0x0f) == 8 && (cmf >> 4) <= 7 && (flg & 0x20) == 0 && (cmf * 256u + flg) % 31 == 0;
}

// The empty final stored block that closes a band which is not the last:
// such a band ends byte-aligned after an empty non-final one, so appending
// this makes it a whole deflate stream for libdeflate, which decodes only
// whole streams.
constexpr std::string_view kFinalEmptyBlock("\x01\x00\x00\xff\xff", 5);

struct BandResult {
    uint32_t adler = 1;   // of the band's filtered bytes
    size_t size = 0;      // those bytes
};

// Inflates band `b` into `out` (rows * stride bytes) and unfilters it. The
// last band's Adler-32 trailer is returned through `trailer`.
bool decode_band(const PngImageData& data, size_t b, size_t band_count, libdeflate_decompressor* d,
                 std::string& input, uint8_t* out, size_t out_size, BandResult& result, uint32_t& trailer) {
    std::string_view in = data.idat[b];
    if (b == 0) {
        if (!zlib_header_ok(in)) return false;
        in.remove_prefix(2);
    }
    const bool last = b + 1 == band_count;
    if (last) {
        if (in.size() < 4) return false;
        trailer = be32(in.data() + in.size() - 4);
        in.remove_suffix(4);
    } else {
        input.assign(in);
        input += kFinalEmptyBlock;
        in = input;
    }
    size_t in_used = 0, out_used = 0;
    if (libdeflate_deflate_decompress_ex(d, in.data(), in.size(), out, out_size, &in_used, &out_used) !=
            LIBDEFLATE_SUCCESS ||
        in_used != in.size() || out_used != out_size)
        return false;
    result.adler = adler32(1, out, out_size);
    result.size = out_size;
    // The first row of a band after the first must decode without the row
    // above, as the bands chunk promises.
    const size_t stride = data.row_bytes() + 1;
    if (b > 0 && out[0] > 1) return false;
    return unfilter_rows(out, out_size / stride, stride, nullptr, data.pixel_bytes());
}

// Bands on all cores, each inflated, checked and unfiltered into a buffer
// of its worker thread's own (kept from band to band: fresh ones would
// cost page faults, which the kernel serialises), then handed to the sink.
bool decode_bands(const PngImageData& data, const PngRowSink& sink, const std::function<void(size_t)>& done_rows) {
    const size_t stride = data.row_bytes() + 1, band_count = data.idat.size();
    std::vector<BandResult> results(band_count);
    uint32_t trailer = 0;
    std::atomic<bool> damaged{false};
    parallel_for(band_count, 1, [&](size_t begin, size_t end) {
        thread_local Decompressor d = new_decompressor();
        thread_local std::string input;
        thread_local std::vector<uint8_t> rows;
        for (size_t b = begin; b < end && !damaged; ++b) {
            const size_t first = b * data.band_rows;
            const size_t count = std::min<size_t>(data.band_rows, data.height - first);
            rows.resize(count * stride);
            if (!decode_band(data, b, band_count, d.get(), input, rows.data(), rows.size(), results[b], trailer)) {
                damaged = true;
                return;
            }
            sink(first, count, rows.data() + 1, stride);
            done_rows(count);
        }
    });
    if (damaged) return false;
    uint32_t adler = 1;
    for (const BandResult& band : results) adler = adler32_join(adler, band.adler, band.size);
    return adler == trailer;
}

// Any other file: the IDAT data joined and inflated as one zlib stream,
// unfiltered row after row, handed to the sink in parallel.
bool decode_stream(const PngImageData& data, const PngRowSink& sink, const std::function<void(size_t)>& done_rows) {
    std::string joined;
    std::string_view stream = data.idat.size() == 1 ? data.idat[0] : std::string_view();
    if (data.idat.size() > 1) {
        for (std::string_view part : data.idat) joined += part;
        stream = joined;
    }
    const size_t stride = data.row_bytes() + 1, size = stride * data.height;
    std::unique_ptr<uint8_t[]> rows(new uint8_t[size]);   // written by the inflate, not zeroed first
    Decompressor d = new_decompressor();
    if (libdeflate_zlib_decompress(d.get(), stream.data(), stream.size(), rows.get(), size, nullptr) !=
        LIBDEFLATE_SUCCESS)
        return false;
    if (!unfilter_rows(rows.get(), data.height, stride, nullptr, data.pixel_bytes())) return false;
    parallel_for(data.height, 64, [&](size_t begin, size_t end) {
        sink(begin, end - begin, rows.get() + begin * stride + 1, stride);
    });
    done_rows(data.height);
    return true;
}

}  // namespace

std::optional<PngImageData> parse_png_image_data(std::string_view bytes) {
    if (bytes.substr(0, 8) != kPngSignature) return std::nullopt;
    PngImageData data;
    uint32_t declared_band_rows = 0;
    bool idat_ended = false;
    for (size_t at = 8; at < bytes.size();) {
        if (bytes.size() - at < 12) {
            if (idat_ended) break;   // cut after the image data
            return std::nullopt;
        }
        const uint32_t size = be32(bytes.data() + at);
        const std::string_view type = bytes.substr(at + 4, 4), body = bytes.substr(at + 8);
        if (size > body.size() - 4) {
            if (idat_ended) break;
            return std::nullopt;
        }
        if (libdeflate_crc32(0, bytes.data() + at + 4, size_t(size) + 4) != be32(body.data() + size))
            return std::nullopt;
        const std::string_view content = body.substr(0, size);
        const bool first = at == 8;
        at += size_t(size) + 12;
        if (first != (type == "IHDR")) return std::nullopt;
        if (type == "IHDR") {
            if (!read_header(content, data)) return std::nullopt;
        } else if (type == "IDAT") {
            if (idat_ended) return std::nullopt;   // IDAT chunks must be consecutive
            data.idat.push_back(content);
        } else {
            if (!data.idat.empty()) idat_ended = true;
            if (type == "IEND") break;
            if (type == "tRNS") data.transparency = true;
            if (type == kPngBandsChunk && content.size() == 4 && data.idat.empty())
                declared_band_rows = be32(content.data());
            if (is_critical(type) && type != "PLTE") return std::nullopt;
        }
    }
    if (data.idat.empty()) return std::nullopt;
    const uint64_t bands = declared_band_rows ? (uint64_t(data.height) + declared_band_rows - 1) / declared_band_rows : 0;
    if (bands > 1 && bands == data.idat.size()) data.band_rows = declared_band_rows;
    return data;
}

bool decode_png_rows(const PngImageData& data, const PngRowSink& sink, const std::function<void(size_t)>& done_rows) {
    return data.band_rows ? decode_bands(data, sink, done_rows) : decode_stream(data, sink, done_rows);
}

}  // namespace meshtex::io
