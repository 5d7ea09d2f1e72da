// stl reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_stl(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "stl reading is not implemented yet");
}

std::string write_stl(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "stl writing is not implemented yet");
}

}  // namespace meshtex::io
