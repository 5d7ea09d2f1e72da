// The image targets' common step: read_image on the input, and the shape
// of what it returns.
#pragma once

#include "fuzz_target.h"

#include <meshtex/io.h>

#include <string>
#include <string_view>

namespace meshtex::fuzz {

// OpenImageIO loads before the first input, not during it: its 260 shared
// libraries take seconds to relocate on a loaded machine, which the time
// limit would count against whichever input first needs them. Without the
// module every read is Error(Unsupported), and the seeds' check fails.
inline const bool kImageSupportLoaded = [] {
    try {
        load_image_support();
    } catch (const Error&) {
    }
    return true;
}();

inline bool read_image_input(std::string_view bytes, const std::string& name) {
    return accepted([&] {
        ImageSourceFormat source;
        const Image image = read_image(bytes, name, &source);
        if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
            image.pixels.size() != size_t(image.width) * image.height * image.channels)
            throw Finding("read_image returned an image whose pixels do not match its size");
    });
}

}  // namespace meshtex::fuzz
