// om reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_om(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "om reading is not implemented yet");
}

std::string write_om(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "om writing is not implemented yet");
}

}  // namespace meshtex::io
