// Fuzz target: Draco, both ways meshtex meets it: a .drc file, and a GLB
// whose primitive is compressed with KHR_draco_mesh_compression (chosen by
// the input's magic, so mutations of either seed stay on their reader).
// libdraco decodes slowly on some inputs (known, fixed separately): the
// bounded CTest run of this target reports inputs over the time limit
// without failing (tests/fuzz/CMakeLists.txt).
#include "mesh_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshReadOptions options = no_files();
    const MeshFormat format = bytes.starts_with("glTF") ? MeshFormat::Glb : MeshFormat::Drc;
    return read_mesh_input(bytes, format, options);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
