// The flags that describe an output image (cli.h): --size, the format,
// depth and colour handling from --image-format and --bits, and the PNG
// compression from --png-level. One reading for every program that writes
// an image, so they agree on syntax and messages.
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>

namespace meshtex::cli {

static bool parse_int(std::string_view s, int& out) {
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

ImageSize parse_size(std::string_view text, SizeSyntax syntax) {
    ImageSize size;
    const size_t x = text.find_first_of("xX");
    const bool ok = x == std::string_view::npos
                        ? syntax == SizeSyntax::SideOrWidthByHeight && parse_int(text, size.width) &&
                              parse_int(text, size.height)
                        : parse_int(text.substr(0, x), size.width) && parse_int(text.substr(x + 1), size.height);
    if (ok) return size;
    if (syntax == SizeSyntax::WidthByHeight)
        throw Error(ExitStatus::Usage, "", fmt::format("--size '{}': expected WIDTHxHEIGHT, e.g. 512x512", text));
    throw Error(ExitStatus::Usage, "", fmt::format("--size '{}': expected W or WxH, e.g. 1024 or 2048x1024", text));
}

// The output's format must come from --image-format or its name: say which
// of the two is missing.
static void require_format(const std::string& output, const std::string& format) {
    if (!format.empty()) return;
    if (output == "-" || output.empty())
        throw Error(ExitStatus::Usage, "",
                    "standard output has no name to take the image format from: give -o FILE.png (or .exr, .tif) "
                    "or --image-format png");
    throw Error(ExitStatus::Usage, "",
                fmt::format("'{}' has no image extension: name it .png, .exr or .tif, or give --image-format", output));
}

ImageEncoding image_encoding(const std::string& output, const std::string& image_format, int bits,
                             ImageContent content, std::string_view what) {
    ImageEncoding encoding;
    encoding.format = image_format.empty() ? image_extension(output) : image_format;
    if (encoding.format == "tiff") encoding.format = "tif";
    require_format(output, encoding.format);
    encoding.bits = bits != 0 ? bits : encoding.format == "exr" ? 16 : 8;
    encoding.write.type = pixel_type_for_bits(encoding.format, encoding.bits, what);
    const bool linear_file = encoding.format == "exr" || encoding.bits == 32;
    encoding.srgb = content == ImageContent::Colour && !linear_file;
    encoding.write.color_space = content == ImageContent::Data ? "Raw" : linear_file ? "linear" : "sRGB";
    return encoding;
}

ImageEncoding preview_encoding(const std::string& output, const std::string& image_format) {
    ImageEncoding encoding;
    encoding.format = image_extension(image_format.empty() ? output : "x." + image_format);
    require_format(output, encoding.format);
    const bool linear_file = encoding.format == "exr" || encoding.format == "hdr" || encoding.format == "pfm";
    encoding.bits = encoding.format == "exr" ? 16 : linear_file ? 32 : 8;
    encoding.write.type = encoding.format == "exr" ? PixelType::Half
                          : linear_file              ? PixelType::Float
                                                     : PixelType::UInt8;
    encoding.srgb = !linear_file;
    encoding.write.color_space = linear_file ? "linear" : "sRGB";
    return encoding;
}

CLI::Option* add_png_level(CLI::App& app, int& level) {
    return app.add_option("--png-level", level, "PNG compression: 0 (stored), 1 (fastest) to 12 (smallest)")
        ->check(CLI::Range(0, 12))
        ->capture_default_str();
}

}  // namespace meshtex::cli
