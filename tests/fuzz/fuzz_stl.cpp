// Fuzz target: the STL (ASCII and binary) reader (read_mesh as MeshFormat::Stl).
#include "mesh_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshReadOptions options = no_files();
    return read_mesh_input(bytes, MeshFormat::Stl, options);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
