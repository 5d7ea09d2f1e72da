// glTF reader and writers (placeholder until implemented).
#include "formats.h"

namespace meshtex::io {

Mesh read_gltf(std::string_view, const MeshReadOptions& options, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, options.name, "gltf reading is not implemented yet");
}
std::string write_gltf(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "gltf writing is not implemented yet");
}
std::string write_glb(const Mesh&, const MeshWriteOptions&, Diagnostics&) {
    throw Error(ExitStatus::Unsupported, "", "glb writing is not implemented yet");
}

}  // namespace meshtex::io
