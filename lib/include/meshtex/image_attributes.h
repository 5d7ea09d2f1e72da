// The text attributes an image file carries (ImageWriteOptions::attributes,
// io.h), read back from its bytes. Part of the io module.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace meshtex {

// The key/value text pairs of a PNG (its tEXt chunks before the image data,
// in file order) or an OpenEXR file (its string attributes, in header order:
// sorted by name), except OpenImageIO's own "oiio:" keys. Other formats, and
// bytes that are neither, give none. Reads the header only; never throws.
// Cost: O(header).
std::vector<std::pair<std::string, std::string>> read_image_attributes(std::string_view bytes);

}  // namespace meshtex
