// meshtex's PNG decoder (png_codec.h): non-interlaced files through our
// libdeflate path (png_image_data.h), interlaced ones and any file that path
// turns down through libspng, which also names what is wrong with a damaged
// one; samples become k / (2^bits - 1) on all cores, and the colour
// metadata is read from the chunks as OpenImageIO reports it.
#include "png_codec.h"
#include "png_chunks.h"
#include "png_image_data.h"

#include <spng.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace meshtex::io {

namespace {

// 2^31 samples (8 GiB of floats), as the OpenImageIO path allows.
constexpr uint64_t kMaxImageValues = uint64_t(1) << 31;

struct ContextDeleter {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

[[noreturn]] void corrupt(const std::string& name, int status) {
    throw Error(ExitStatus::InvalidInput, name, fmt::format("not a valid PNG: {}", spng_strerror(status)));
}

struct HeaderChunks {
    bool transparency = false;   // tRNS: OpenImageIO's reader expands it to alpha
    std::string color_space;     // as OpenImageIO's oiio:ColorSpace
};

// OpenImageIO's reading of the colour chunks: its own tEXt first, then an
// sRGB chunk, then gAMA as "linear" or "GammaG" (G to two digits), and
// "sRGB" for a PNG that says nothing.
HeaderChunks header_chunks(std::string_view bytes) {
    HeaderChunks chunks;
    std::string text, from_chunks;
    visit_png_header_chunks(bytes, [&](std::string_view type, std::string_view data) {
        if (type == "tRNS") chunks.transparency = true;
        if (type == "sRGB") from_chunks = "sRGB";
        if (type == "gAMA" && data.size() == 4 && from_chunks.empty()) {
            uint32_t g = 0;
            for (char c : data) g = g << 8 | uint8_t(c);
            const double gamma = g ? std::round(100.0 * 100000.0 / g) / 100.0 : 0.0;
            if (gamma > 0) from_chunks = gamma == 1.0 ? "linear" : fmt::format("Gamma{:.2g}", gamma);
        }
        constexpr std::string_view key("oiio:ColorSpace\0", 16);
        if (type == "tEXt" && data.substr(0, key.size()) == key) text = data.substr(key.size());
        return true;
    });
    chunks.color_space = !text.empty() ? text : !from_chunks.empty() ? from_chunks : "sRGB";
    return chunks;
}

// Whether every IDAT chunk, CRC included, lies inside the file.
bool idat_whole(std::string_view bytes) {
    bool in_idat = false;
    for (size_t at = 8; at + 8 <= bytes.size();) {
        uint32_t size = 0;
        for (size_t k = 0; k < 4; ++k) size = size << 8 | uint8_t(bytes[at + k]);
        const bool idat = bytes.substr(at + 4, 4) == "IDAT";
        if (in_idat && !idat) return true;
        in_idat = idat;
        if (size_t(size) + 12 > bytes.size() - at) return !idat;
        at += size_t(size) + 12;
    }
    return true;
}

int channels_of(uint8_t colour_type) {
    switch (colour_type) {
        case SPNG_COLOR_TYPE_GRAYSCALE: return 1;
        case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA: return 2;
        case SPNG_COLOR_TYPE_TRUECOLOR: return 3;
        case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA: return 4;
        default: return 0;   // palette
    }
}

// Big-endian samples (as stored) to k / (2^bits - 1), correctly rounded,
// as the OpenImageIO path converts them.
template <int Bytes>
void to_float(const uint8_t* raw, size_t count, float* out) {
    constexpr double scale = Bytes == 1 ? 255.0 : 65535.0;
    for (size_t i = 0; i < count; ++i) {
        const unsigned k = Bytes == 1 ? raw[i] : unsigned(raw[2 * i]) << 8 | raw[2 * i + 1];
        out[i] = float(double(k) / scale);
    }
}

// libspng's own conversion to host order runs on one thread inside its row
// loop; this runs on all cores.
template <int Bytes>
void to_float(const std::vector<uint8_t>& raw, Image& image) {
    parallel_for(image.pixels.size(), size_t(1) << 16, [&](size_t begin, size_t end) {
        to_float<Bytes>(raw.data() + Bytes * begin, end - begin, image.pixels.data() + begin);
    });
}

// Inflates the image row by row (libspng's progressive decoding), counting
// rows into `progress`; an interlaced file, whose rows come pass by pass, in
// one call.
void decode_rows(spng_ctx* ctx, const spng_ihdr& ihdr, std::vector<uint8_t>& raw, const std::string& name,
                 const ProgressSink& progress) {
    if (!progress || ihdr.interlace_method != SPNG_INTERLACE_NONE) {
        if (int status = spng_decode_image(ctx, raw.data(), raw.size(), SPNG_FMT_RAW, 0)) corrupt(name, status);
        if (progress) progress(ihdr.height, ihdr.height);
        return;
    }
    if (int status = spng_decode_image(ctx, nullptr, 0, SPNG_FMT_RAW, SPNG_DECODE_PROGRESSIVE)) corrupt(name, status);
    const size_t row_bytes = raw.size() / ihdr.height;
    ProgressCounter counter(progress, ihdr.height);
    for (;;) {
        spng_row_info row{};
        if (int status = spng_get_row_info(ctx, &row)) corrupt(name, status);
        const int status = spng_decode_row(ctx, raw.data() + size_t(row.row_num) * row_bytes, row_bytes);
        if (status != 0 && status != SPNG_EOI) corrupt(name, status);
        counter.add(1);
        if (status == SPNG_EOI) return;
    }
}

// The bytes of image data the IDAT chunks hold, counting only what lies
// inside the file.
uint64_t idat_bytes(std::string_view bytes) {
    uint64_t total = 0;
    for (size_t at = 8; at + 8 <= bytes.size();) {
        uint32_t size = 0;
        for (size_t k = 0; k < 4; ++k) size = size << 8 | uint8_t(bytes[at + k]);
        if (bytes.substr(at + 4, 4) == "IDAT") total += std::min<uint64_t>(size, bytes.size() - at - 8);
        if (size_t(size) + 12 > bytes.size() - at) break;
        at += size_t(size) + 12;
    }
    return total;
}

// Deflate expands at most 1032 to 1 (a 258-byte match in under two bits:
// zlib's technical notes), so a header whose image the IDAT data could not
// hold is refused before gigabytes are allocated for it (a 40-byte file
// claiming 70 million columns took 27 s to be refused).
constexpr uint64_t kMaxDeflateRatio = 1032;

void check_size(const std::string& name, std::string_view bytes, uint64_t width, uint64_t height, int channels,
                int bit_depth) {
    if (width * height * uint64_t(channels) > kMaxImageValues)
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("image of {} x {} x {} channels is too large", width, height, channels));
    const uint64_t image_bytes = width * height * uint64_t(channels) * uint64_t(bit_depth / 8);
    const uint64_t data = idat_bytes(bytes);
    if (image_bytes > kMaxDeflateRatio * (data + 1))
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("not a valid PNG: {} bytes of image data cannot hold a {} x {} image", data, width,
                                height));
}

// The libdeflate path; nullopt when the data is damaged, for libspng to
// say how.
std::optional<Image> decode_image_data(std::string_view bytes, const PngImageData& data, const std::string& name,
                                       const ProgressSink& progress) {
    check_size(name, bytes, data.width, data.height, data.channels, data.bit_depth);
    Image image(int(data.width), int(data.height), data.channels, Image::Unfilled{});
    const size_t values = size_t(data.width) * size_t(data.channels);
    const PngRowSink to_image = [&](size_t first, size_t count, const uint8_t* rows, size_t stride) {
        for (size_t r = 0; r < count; ++r) {
            float* out = image.pixels.data() + (first + r) * values;
            data.bit_depth == 8 ? to_float<1>(rows + r * stride, values, out)
                                : to_float<2>(rows + r * stride, values, out);
        }
    };
    ProgressCounter counter(progress, data.height);
    if (!decode_png_rows(data, to_image, [&](size_t rows) { counter.add(rows); })) return std::nullopt;
    return image;
}

void describe_source(std::string_view bytes, int bit_depth, const HeaderChunks& chunks, ImageSourceFormat* source) {
    if (!source) return;
    source->bits = bit_depth;
    source->floating = false;
    source->color_space = chunks.color_space;
    source->srgb_tagged = png_declares_srgb(bytes);
}

}  // namespace

bool is_png(std::string_view bytes) { return bytes.substr(0, 8) == kPngSignature; }

std::optional<Image> read_png(std::string_view bytes, const std::string& name, ImageSourceFormat* source,
                              const ProgressSink& progress) {
    if (std::optional<PngImageData> data = parse_png_image_data(bytes); data && !data->interlaced) {
        if (data->transparency) return std::nullopt;
        if (std::optional<Image> image = decode_image_data(bytes, *data, name, progress)) {
            describe_source(bytes, data->bit_depth, header_chunks(bytes), source);
            return image;
        }
    }
    std::unique_ptr<spng_ctx, ContextDeleter> ctx(spng_ctx_new(0));
    if (!ctx) throw std::bad_alloc();
    if (int status = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size())) corrupt(name, status);
    spng_ihdr ihdr{};
    if (int status = spng_get_ihdr(ctx.get(), &ihdr)) corrupt(name, status);
    const int channels = channels_of(ihdr.color_type);
    const HeaderChunks chunks = header_chunks(bytes);
    if (channels == 0 || ihdr.bit_depth < 8 || chunks.transparency) return std::nullopt;
    check_size(name, bytes, ihdr.width, ihdr.height, channels, ihdr.bit_depth);

    size_t size = 0;
    if (int status = spng_decoded_image_size(ctx.get(), SPNG_FMT_RAW, &size)) corrupt(name, status);
    std::vector<uint8_t> raw(size);
    decode_rows(ctx.get(), ihdr, raw, name, progress);
    // libspng stops reading where the zlib stream ends; the chunks after it
    // hold the last IDAT's CRC. A file cut inside its IEND trailer still
    // holds every pixel, and libpng (OpenImageIO's reader) accepts it too.
    if (int status = spng_decode_chunks(ctx.get()); status && !(status == SPNG_IO_EOF && idat_whole(bytes)))
        corrupt(name, status);
    Image image(int(ihdr.width), int(ihdr.height), channels, Image::Unfilled{});
    ihdr.bit_depth == 8 ? to_float<1>(raw, image) : to_float<2>(raw, image);
    describe_source(bytes, ihdr.bit_depth, chunks, source);
    return image;
}

}  // namespace meshtex::io
