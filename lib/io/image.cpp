// Image reading and writing through OpenImageIO (placeholder until implemented).
#include <meshtex/io.h>

namespace meshtex {

Image read_image(std::string_view, const std::string& name) {
    throw Error(ExitStatus::Unsupported, name, "image reading is not implemented yet");
}
std::string write_image(const Image&, const std::string& name, const ImageWriteOptions&) {
    throw Error(ExitStatus::Unsupported, name, "image writing is not implemented yet");
}

}  // namespace meshtex
