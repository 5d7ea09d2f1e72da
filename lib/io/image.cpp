// Image reading and writing through OpenImageIO 2.4, entirely in memory:
// IOMemReader / IOVecOutput proxies, so pipes and atomic writes work and
// OpenImageIO never touches the file system. Pixels are data: read as float
// without colour conversion or alpha premultiplication, written with our
// own clamping and rounding.
#include <meshtex/io.h>

#include "exr_header.h"
#include "image_codec.h"
#include "png_chunks.h"

#include <OpenEXR/ImfThreading.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <mutex>
#include <new>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace meshtex {

namespace {

// 2^31 floats (8 GiB): far beyond any texture, short of exhausting memory.
constexpr uint64_t kMaxImageValues = uint64_t(1) << 31;

// OpenImageIO's messages may span lines; Error wants one.
std::string one_line(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? "unknown OpenImageIO error" : text;
}

[[noreturn]] void invalid(const std::string& name, const std::string& what) {
    throw Error(ExitStatus::InvalidInput, name, one_line(what));
}

[[noreturn]] void unsupported(const std::string& name, const std::string& what) {
    throw Error(ExitStatus::Unsupported, name, one_line(what));
}

std::string extension(const std::string& name) {
    size_t slash = name.find_last_of('/');
    size_t dot = name.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = name.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

void check_readable(const OIIO::ImageSpec& spec, const std::string& name) {
    if (spec.deep) unsupported(name, "deep images are not supported");
    if (spec.depth > 1) unsupported(name, fmt::format("volume images ({} slices) are not supported", spec.depth));
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        invalid(name, fmt::format("image is {} x {} with {} channels", spec.width, spec.height, spec.nchannels));
    if (uint64_t(spec.width) * uint64_t(spec.height) * uint64_t(spec.nchannels) > kMaxImageValues)
        invalid(name, fmt::format("image of {} x {} x {} channels is too large", spec.width, spec.height,
                                  spec.nchannels));
}

OIIO::TypeDesc type_desc(PixelType type) {
    switch (type) {
        case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
        case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
        case PixelType::Half: return OIIO::TypeDesc::HALF;
        case PixelType::Float: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::FLOAT;
}

// Clamps to [0, 1] (NaN to 0) and rounds to nearest, ties away from zero,
// so the result does not depend on OpenImageIO's conversion.
template <class T, class Pixels>
std::vector<T> quantize(const Pixels& pixels) {
    constexpr double scale = double(std::numeric_limits<T>::max());
    std::vector<T> out(pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
        float v = std::isnan(pixels[i]) ? 0.0f : std::clamp(pixels[i], 0.0f, 1.0f);
        out[i] = T(std::floor(double(v) * scale + 0.5));
    }
    return out;
}

// The spec every write starts from: nothing time- or host-dependent, so
// the same image gives the same bytes.
OIIO::ImageSpec output_spec(const Image& image, const ImageWriteOptions& options) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type_desc(options.type));
    // Alpha, if any, is data: never divide colour by it.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // The OpenEXR writer stamps the current time when DateTime is absent.
    spec.attribute("DateTime", "");
    if (!options.color_space.empty()) spec.attribute("oiio:ColorSpace", options.color_space);
    for (const auto& [key, value] : options.attributes) spec.attribute(key, value);
    return spec;
}

// Rows per read_scanlines / write_scanlines call: an eighth of the image,
// in whole 16-row chunks of OpenEXR's, and at most about 2^24 values (the
// band OpenImageIO converts to the file's type at once). OpenEXR compresses
// the chunks of one call on its pool, so bands of many chunks keep every
// worker busy (bands of one chunk, as a MiB was for a 4096-wide RGB image,
// left all but one idle), and eight bands let progress count rows
// (OpenImageIO's own progress callbacks report only the end for most
// formats).
size_t band_rows(const Image& image) {
    const size_t row_values = std::max<size_t>(size_t(image.width) * size_t(image.channels), 1);
    const size_t eighth = size_t(image.height) / 8 / 16 * 16;
    const size_t most = std::max<size_t>(16, (size_t(1) << 24) / row_values / 16 * 16);
    return std::clamp<size_t>(eighth, 16, most);
}

// The module links none of libmeshtex (ProgressCounter included): bands are
// few, so the sink is called once per band.
void report(const ProgressSink& sink, size_t done, size_t total) {
    if (sink) sink(done, total);
}

template <class Values>
bool write_rows(OIIO::ImageOutput& out, const Image& image, OIIO::TypeDesc format, const Values& data,
                const ProgressSink& sink) {
    const size_t rows = size_t(image.height), band = band_rows(image);
    const size_t row_values = size_t(image.width) * size_t(image.channels);
    report(sink, 0, rows);
    for (size_t y = 0; y < rows; y += band) {
        const size_t end = std::min(rows, y + band);
        if (!out.write_scanlines(int(y), int(end), 0, format, data.data() + y * row_values)) return false;
        report(sink, end, rows);
    }
    return true;
}

bool write_pixels(OIIO::ImageOutput& out, const Image& image, PixelType type, const ProgressSink& progress) {
    switch (type) {
        case PixelType::UInt8:
            return write_rows(out, image, OIIO::TypeDesc::UINT8, quantize<uint8_t>(image.pixels), progress);
        case PixelType::UInt16:
            return write_rows(out, image, OIIO::TypeDesc::UINT16, quantize<uint16_t>(image.pixels), progress);
        case PixelType::Half:
        case PixelType::Float: return write_rows(out, image, OIIO::TypeDesc::FLOAT, image.pixels, progress);
    }
    return false;
}

const char* type_name(PixelType type) {
    switch (type) {
        case PixelType::UInt8: return "8-bit";
        case PixelType::UInt16: return "16-bit";
        case PixelType::Half: return "half float";
        case PixelType::Float: return "float";
    }
    return "?";
}

// The configuration every reader gets: our proxy, and alpha left as stored
// (PNG and TIFF readers premultiply colour by it otherwise).
OIIO::ImageSpec input_config(OIIO::Filesystem::IOProxy& proxy, void*& proxy_pointer) {
    OIIO::ImageSpec config;
    proxy_pointer = &proxy;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_pointer);
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

// Opens with the reader the name's extension suggests, else with the first
// reader taking a proxy that accepts the bytes: OpenImageIO's own fallback
// looks for a file of that name, which a proxy does not have.
std::unique_ptr<OIIO::ImageInput> open_input(OIIO::Filesystem::IOMemReader& proxy, const std::string& name) {
    void* proxy_pointer = nullptr;
    const OIIO::ImageSpec config = input_config(proxy, proxy_pointer);
    std::string hinted_error;
    if (!extension(name).empty()) {
        if (auto in = OIIO::ImageInput::open(name, &config)) return in;
        hinted_error = OIIO::geterror();
    }
    std::string formats = OIIO::get_string_attribute("input_format_list");
    for (std::string_view rest = formats; !rest.empty();) {
        size_t comma = rest.find(',');
        std::string format(rest.substr(0, comma));
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        auto in = OIIO::ImageInput::create(format);
        if (!in || !in->supports("ioproxy")) continue;
        proxy.seek(0);
        OIIO::ImageSpec spec;
        if (in->open(name, spec, config)) return in;
    }
    OIIO::geterror();   // drop the candidates' complaints
    invalid(name, hinted_error.empty() ? "not an image format OpenImageIO reads" : hinted_error);
}

// Reads the channels of every row as `format` into `data`, in bands.
template <class Values>
bool read_rows(OIIO::ImageInput& in, const Image& image, OIIO::TypeDesc format, Values& data,
               const ProgressSink& sink) {
    const OIIO::ImageSpec& spec = in.spec();
    const size_t rows = size_t(image.height), band = band_rows(image);
    const size_t row_values = size_t(image.width) * size_t(image.channels);
    report(sink, 0, rows);
    if (spec.tile_width > 0) {
        // OpenImageIO 2.4's read_scanlines divides by zero on a tiled file
        // (SIGFPE on a 64 x 64-tiled EXR): tiled images are read whole.
        std::fill(data.begin(), data.end(), 0);
        if (!in.read_image(0, 0, 0, image.channels, format, data.data())) return false;
        report(sink, rows, rows);
        return true;
    }
    for (size_t y = 0; y < rows; y += band) {
        const size_t end = std::min(rows, y + band);
        // Zeroed band by band, not when allocated: a header claiming 2^31
        // samples over a few bytes of data (found by fuzz.image) then fails
        // at its first band instead of after zeroing 8 GiB, while a reader
        // that leaves samples unwritten still leaves zeros, as before.
        std::fill(data.data() + y * row_values, data.data() + end * row_values, 0);
        if (!in.read_scanlines(0, 0, spec.y + int(y), spec.y + int(end), spec.z, 0, image.channels, format,
                               data.data() + y * row_values))
            return false;
        report(sink, end, rows);
    }
    return true;
}

// Integer data becomes k / (2^bits - 1), correctly rounded, so integer
// values written by write_image come back bit for bit; anything else is
// converted by OpenImageIO.
template <class T>
void read_integers(OIIO::ImageInput& in, Image& image, const std::string& name, const ProgressSink& progress) {
    std::vector<T, detail::UninitializedAllocator<T>> raw(image.pixels.size());   // read_rows zeroes each band
    if (!read_rows(in, image, OIIO::TypeDesc(OIIO::BaseTypeFromC<T>::value), raw, progress))
        invalid(name, in.geterror());
    constexpr double scale = double(std::numeric_limits<T>::max());
    for (size_t i = 0; i < raw.size(); ++i) image.pixels[i] = float(double(raw[i]) / scale);
}

void read_pixels(OIIO::ImageInput& in, Image& image, const std::string& name, const ProgressSink& progress) {
    const OIIO::ImageSpec& spec = in.spec();
    const bool uniform = spec.channelformats.empty();
    if (uniform && spec.format == OIIO::TypeDesc::UINT8)
        read_integers<uint8_t>(in, image, name, progress);
    else if (uniform && spec.format == OIIO::TypeDesc::UINT16)
        read_integers<uint16_t>(in, image, name, progress);
    else if (!read_rows(in, image, OIIO::TypeDesc::FLOAT, image.pixels, progress))
        invalid(name, in.geterror());
    // Some readers (TIFF) report a short strip but still return true.
    if (std::string error = in.geterror(); !error.empty()) invalid(name, error);
}

Image decode_image(std::string_view bytes, const std::string& name, ImageSourceFormat* source,
                   const ProgressSink& progress) {
    if (bytes.empty()) invalid(name, "file is empty");
    // OpenEXR 3.1 sizes (and zeroes) what a header claims before reading
    // it: a 2 GB attribute in 371 bytes took 34 s to be refused, a huge data
    // window 2.4 s (found by fuzz.image, tests/fuzz).
    io::check_exr_header(bytes, name);
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = open_input(proxy, name);
    const OIIO::ImageSpec& spec = in->spec();
    check_readable(spec, name);
    if (source) {
        source->bits = int(spec.format.size() * 8);
        source->floating = spec.format.is_floating_point();
        source->color_space = spec.get_string_attribute("oiio:ColorSpace");
        source->srgb_tagged = std::string_view(in->format_name()) == "png"
                                  ? io::png_declares_srgb(bytes)
                                  : OIIO::Strutil::iequals(source->color_space, "sRGB");
    }
    // A header may claim what no memory holds; OpenImageIO's conversion
    // buffers then throw std::bad_alloc (found by fuzz.image): the input's
    // fault, not ours, so it is reported as invalid input.
    try {
        Image image(spec.width, spec.height, spec.nchannels, Image::Unfilled{});   // read_rows zeroes each band
        read_pixels(*in, image, name, progress);
        return image;
    } catch (const std::bad_alloc&) {
        invalid(name, fmt::format("image of {} x {} x {} channels does not fit in memory", spec.width, spec.height,
                                  spec.nchannels));
    }
}

std::string encode_image(const Image& image, const std::string& name, const ImageWriteOptions& options) {
    assert(image.pixels.size() == size_t(image.width) * image.height * image.channels);
    if (extension(name).empty()) unsupported(name, "no extension to choose the image format by");
    OIIO::Filesystem::IOVecOutput proxy;
    auto out = OIIO::ImageOutput::create(name, &proxy);
    if (!out) unsupported(name, OIIO::geterror());
    if (!out->supports("ioproxy")) unsupported(name, fmt::format("{} cannot be written to memory", out->format_name()));
    const OIIO::ImageSpec spec = output_spec(image, options);
    if (!out->open(name, spec)) unsupported(name, out->geterror());
    // Writers quietly substitute a type they can store (PNG: 8 or 16 bits).
    if (out->spec().format != spec.format)
        unsupported(name, fmt::format("{} cannot hold {} pixels", out->format_name(), type_name(options.type)));
    if (!write_pixels(*out, image, options.type, options.progress) || !out->close())
        throw Error(ExitStatus::OutputFailed, name, one_line(out->geterror()));
    const auto& buffer = proxy.buffer();
    return std::string(buffer.begin(), buffer.end());
}

// OpenEXR compresses and decompresses a file's chunks on a pool of its own:
// as many workers as meshtex's threads, none for one (the calling thread
// then does all). Its chunks are the same bytes whoever compresses them.
// The pool is emptied at exit, before LeakSanitizer's exit check (an atexit
// handler registered earlier, so run later), whose stop-the-world crashes
// on the workers of a module loaded at run time; and after the pool itself
// exists (globalThreadCount creates it), so it is destroyed after our
// handler has run, not before.
void set_threads(int threads) {
    static std::once_flag once;
    std::call_once(once, [] {
        Imf::globalThreadCount();
        std::atexit([] { Imf::setGlobalThreadCount(0); });
    });
    // OpenImageIO sets the pool from its attribute when it opens some EXR
    // files, not all: set both, the same.
    OIIO::attribute("exr_threads", threads > 1 ? threads : -1);
    const int workers = threads > 1 ? threads : 0;
    if (Imf::globalThreadCount() != workers) Imf::setGlobalThreadCount(workers);
}

const io::ImageCodec kCodec = {io::kImageCodecVersion, decode_image, encode_image, set_threads};

}  // namespace

}  // namespace meshtex

// One thread until told more (OpenImageIO's default would start a worker a
// core).
extern "C" __attribute__((visibility("default"))) const meshtex::io::ImageCodec* meshtex_image_codec() {
    meshtex::set_threads(1);
    return &meshtex::kCodec;
}
