// Fuzz target: the OM reader (read_mesh as MeshFormat::Om).
#include "mesh_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshReadOptions options = no_files();
    return read_mesh_input(bytes, MeshFormat::Om, options);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
