// off reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_off(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "off reading is not implemented yet");
}

std::string write_off(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "off writing is not implemented yet");
}

}  // namespace meshtex::io
