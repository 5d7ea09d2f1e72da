// meshtex's own PNG path (read_image and write_image send PNG here, every
// other format to OpenImageIO's codec module): the decoder inflates with
// libdeflate (png_image_data.h; libspng for interlaced and damaged files),
// the encoder filters rows and deflates them with libdeflate in fixed bands
// on all cores (zlib_bands.h). It lives in the static library, so a program
// that reads and writes only PNG never loads OpenImageIO.
// Internal to the io module.
#pragma once

#include <meshtex/image_rows.h>
#include <meshtex/io.h>

#include <optional>
#include <string>
#include <string_view>

namespace meshtex::io {

// The private chunk of a PNG written in independent bands. Its data is the
// rows per band (4 bytes, big-endian); it says that each IDAT chunk holds
// one band of that many rows (the last the rest) whose deflate data starts
// a block, refers to nothing before it and, but for the last band, ends
// byte-aligned after an empty non-final stored block, and that each band's
// first row is filtered None or Sub. Other decoders skip it (ancillary);
// editors drop it (not safe to copy), since rewriting IDAT breaks it.
inline constexpr std::string_view kPngBandsChunk = "mtBD";

// Whether `bytes` begin with the 8-byte PNG signature.
bool is_png(std::string_view bytes);

// Decodes a PNG of 8 or 16 bits per sample, grey, grey-alpha, RGB or RGBA,
// without a tRNS chunk, as read_image does (k / (2^bits - 1) per sample,
// alpha as stored). Returns nullopt for the other layouts (palette, 1-4 bit
// grey, tRNS), which OpenImageIO's reader expands. `progress` counts rows
// inflated (an interlaced file reports once, at the end). Throws
// Error(InvalidInput) naming `name` for truncated or corrupt data.
std::optional<Image> read_png(std::string_view bytes, const std::string& name, ImageSourceFormat* source,
                              const ProgressSink& progress);

// Whether write_png encodes an image of `channels`: 1 to 4, 8 or 16 bits.
bool png_writable(int channels, const ImageWriteOptions& options);

// Encodes `image` as PNG (clamped to [0, 1], rounded to nearest), with the
// colour-space chunks OpenImageIO writes for options.color_space (sRGB:
// gAMA, sRGB, cHRM; linear and GammaG: gAMA) and its oiio:ColorSpace tEXt,
// a tEXt chunk per options.attributes pair (write_image checked them), rows deflated at options.png_level, options.progress counting rows. The
// bytes do not depend on the thread count. Throws Error(Usage) for a level outside 0-12. Precondition:
// png_writable(image.channels, options). The image's rows are asked for a
// band at a time, on all cores.
std::string write_png(const ImageRows& image, const std::string& name, const ImageWriteOptions& options);

}  // namespace meshtex::io
