// The image codec module: OpenImageIO's readers and writers behind two
// function pointers, built as a module of its own (meshtex-image-codec.so)
// and loaded by image_loader.cpp on the first image read or written.
// OpenImageIO brings some 260 shared libraries whose eager relocation costs
// half a second at every start; loading them only when an image is touched
// keeps mesh-only runs (meshtex-check on meshes, for instance) fast.
// Internal to the io module.
#pragma once

#include <meshtex/io.h>

namespace meshtex::io {

// Bumped whenever ImageCodec or the types it passes change layout, so a
// stale module is refused rather than called.
inline constexpr int kImageCodecVersion = 5;

struct ImageCodec {
    int version;
    Image (*read)(std::string_view bytes, const std::string& name, ImageSourceFormat* source,
                  const ProgressSink& progress);
    std::string (*write)(const Image& image, const std::string& name, const ImageWriteOptions& options);
    // The threads the libraries behind it may use (meshtex's thread_count,
    // which the module cannot ask for: it links none of libmeshtex); set
    // before each read and write. The bytes do not depend on it.
    void (*set_threads)(int threads);
};

}  // namespace meshtex::io

// The module's one exported symbol.
extern "C" const meshtex::io::ImageCodec* meshtex_image_codec();
