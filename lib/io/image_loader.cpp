// read_image and write_image (io.h): PNG through meshtex's own codec
// (png_codec.h), the rest through the image codec module (image_codec.h),
// loaded once, on first use: the file MESHTEX_IMAGE_CODEC names, else
// beside the executable (the build tree), else where an install puts it
// (lib/CMakeLists.txt defines MESHTEX_CODEC_*): relative to the program,
// beside the shared libmeshtex holding this code, and the configured install
// prefix, for programs linking the static library. write_image checks
// ImageWriteOptions::attributes here, once for every format, so the same
// pairs are valid for PNG and EXR alike.
#include "image_codec.h"
#include "png_codec.h"

#include <fmt/format.h>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

namespace meshtex {

namespace {

std::string directory_of(const std::string& path) { return path.substr(0, path.rfind('/')); }

std::string executable_directory() {
    char path[4096];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return ".";
    std::string p(path, size_t(n));
    return directory_of(p);
}

// The directory of the file this code was loaded from: libmeshtex.so, or
// the executable when linked statically.
std::string library_directory() {
    Dl_info info;
    if (!dladdr(reinterpret_cast<void*>(&library_directory), &info) || !info.dli_fname) return ".";
    return directory_of(info.dli_fname);
}

const io::ImageCodec* load_codec(std::string& error) {
    std::vector<std::string> candidates;
    if (const char* path = std::getenv("MESHTEX_IMAGE_CODEC")) candidates.push_back(path);
    const std::string dir = executable_directory();
    candidates.push_back(dir + "/meshtex-image-codec.so");
    candidates.push_back(dir + "/../lib/meshtex/meshtex-image-codec.so");
#ifdef MESHTEX_CODEC_FROM_BINDIR
    candidates.push_back(dir + "/" MESHTEX_CODEC_FROM_BINDIR "/meshtex-image-codec.so");
    candidates.push_back(library_directory() + "/meshtex/meshtex-image-codec.so");
    candidates.push_back(MESHTEX_CODEC_INSTALLED "/meshtex-image-codec.so");
#endif
    for (const std::string& path : candidates) {
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            if (error.empty()) error = dlerror();
            continue;
        }
        auto entry = reinterpret_cast<const io::ImageCodec* (*)()>(dlsym(module, "meshtex_image_codec"));
        const io::ImageCodec* codec = entry ? entry() : nullptr;
        if (codec && codec->version == io::kImageCodecVersion) return codec;
        error = fmt::format("{} is not this version's image codec", path);
    }
    return nullptr;
}

const io::ImageCodec& codec(const std::string& name) {
    static std::once_flag once;
    static const io::ImageCodec* loaded = nullptr;
    static std::string error;
    std::call_once(once, [] { loaded = load_codec(error); });
    if (!loaded) throw Error(ExitStatus::Unsupported, name, fmt::format("image support is not available: {}", error));
    return *loaded;
}

// A key or value for a one-line message: bytes outside printable ASCII as \xNN.
std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (char c : text) out += c >= ' ' && c <= '~' ? std::string(1, c) : fmt::format("\\x{:02x}", uint8_t(c));
    return out + "\"";
}

// What is wrong with `key` as a PNG tEXt keyword (the PNG specification's
// "Keywords and text strings": 1-79 printable Latin-1 characters, no
// leading, trailing or consecutive space), or with its use here; "" when
// nothing is.
std::string key_problem(std::string_view key) {
    if (key.empty() || key.size() > 79) return fmt::format("is {} characters, not 1 to 79", key.size());
    const auto bad = std::find_if(key.begin(), key.end(), [](char c) {
        const auto u = uint8_t(c);
        return u < 32 || (u > 126 && u < 161);
    });
    if (bad != key.end()) return fmt::format("holds \\x{:02x}, which is not printable Latin-1", uint8_t(*bad));
    if (key.front() == ' ' || key.back() == ' ') return "starts or ends with a space";
    if (key.find("  ") != std::string_view::npos) return "holds two spaces in a row";
    if (key.starts_with("oiio:")) return "is in OpenImageIO's own oiio: namespace";
    return {};
}

void check_attributes(const ImageWriteOptions& options, const std::string& name) {
    const auto& pairs = options.attributes;
    auto usage = [&](const std::string& what) {
        return Error(ExitStatus::Usage, name, "ImageWriteOptions::attributes " + what)
            .naming({"ImageWriteOptions::attributes"});
    };
    for (size_t i = 0; i < pairs.size(); ++i) {
        const auto& [key, value] = pairs[i];
        if (std::string problem = key_problem(key); !problem.empty())
            throw usage(fmt::format("key {} {}", quoted(key), problem));
        if (value.find('\0') != std::string::npos)
            throw usage(fmt::format("value of {} holds a NUL, which PNG's tEXt cannot store", quoted(key)));
        for (size_t j = 0; j < i; ++j)
            if (pairs[j].first == key) throw usage(fmt::format("key {} is given twice", quoted(key)));
    }
}

}  // namespace

void load_image_support() { codec(""); }

Image read_image(std::string_view bytes, const std::string& name, ImageSourceFormat* source,
                 const ProgressSink& progress) {
    if (io::is_png(bytes))
        if (std::optional<Image> image = io::read_png(bytes, name, source, progress)) return std::move(*image);
    const io::ImageCodec& images = codec(name);
    images.set_threads(thread_count());
    return images.read(bytes, name, source, progress);
}

std::string write_image(const Image& image, const std::string& name, const ImageWriteOptions& options) {
    check_attributes(options, name);
    if (image_extension(name) == "png" && io::png_writable(image.channels, options))
        return io::write_png(rows_of(image), name, options);
    const io::ImageCodec& images = codec(name);
    images.set_threads(thread_count());
    return images.write(image, name, options);
}

std::string write_image(const ImageRows& rows, const std::string& name, const ImageWriteOptions& options) {
    check_attributes(options, name);
    if (image_extension(name) == "png" && io::png_writable(rows.channels, options))
        return io::write_png(rows, name, options);
    return write_image(to_image(rows), name, options);
}

}  // namespace meshtex
