// Fuzz target: the OBJ reader, with the .mtl and texture images of the
// textured seed served from memory, so that mutated mtllib and usemtl
// statements reach the material code.
#include "mesh_target.h"
#include "seed_corpus.h"

namespace {

std::map<std::string, std::string> side_files() {
    std::map<std::string, std::string> files;
    for (meshtex::SideFile& file : meshtex::fuzz::textured_obj().side_files) files[file.name] = std::move(file.bytes);
    return files;
}

}  // namespace

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshReadOptions options = serving(side_files());
    return read_mesh_input(bytes, MeshFormat::Obj, options);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
