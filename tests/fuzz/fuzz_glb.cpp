// Fuzz target: the GLB (binary glTF) reader, plain and with
// EXT_meshopt_compression. External URIs are missing files, so a mutated
// URI takes the error path the programs take.
#include "mesh_target.h"

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshReadOptions options = serving({});
    return read_mesh_input(bytes, MeshFormat::Glb, options);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
