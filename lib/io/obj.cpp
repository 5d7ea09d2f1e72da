// obj reader and writer (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_obj(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "obj reading is not implemented yet");
}

std::string write_obj(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "obj writing is not implemented yet");
}

}  // namespace meshtex::io
