// ply reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_ply(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "ply reading is not implemented yet");
}

std::string write_ply(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "ply writing is not implemented yet");
}

}  // namespace meshtex::io
