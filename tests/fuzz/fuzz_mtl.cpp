// Fuzz target: the .mtl reader, reached as users reach it: the textured
// seed's OBJ read with the input served as its material library (and its
// texture images beside it).
#include "mesh_target.h"
#include "seed_corpus.h"

bool meshtex::fuzz::read_input(std::string_view bytes) {
    static const MeshFiles obj = textured_obj();
    std::map<std::string, std::string> files;
    for (const SideFile& file : obj.side_files)
        files[file.name] = file.name.ends_with(".mtl") ? std::string(bytes) : file.bytes;
    return read_mesh_input(obj.bytes, MeshFormat::Obj, serving(std::move(files)));
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
