// drc reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_drc(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "drc reading is not implemented yet");
}

std::string write_drc(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "drc writing is not implemented yet");
}

}  // namespace meshtex::io
