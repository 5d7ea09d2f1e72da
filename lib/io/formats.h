// Internal to the io module: one reader and one writer per mesh format, each
// in its own source file (obj.cpp, ply.cpp, ...). read_mesh / write_mesh in
// mesh_format.cpp dispatch to them and check the result's invariants.
#pragma once

#include <meshtex/io.h>

namespace meshtex::io {

#define MESHTEX_DECLARE_FORMAT(fmt)                                                          \
    Mesh read_##fmt(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag); \
    std::string write_##fmt(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);

MESHTEX_DECLARE_FORMAT(obj)
MESHTEX_DECLARE_FORMAT(ply)
MESHTEX_DECLARE_FORMAT(off)
MESHTEX_DECLARE_FORMAT(stl)
MESHTEX_DECLARE_FORMAT(om)
MESHTEX_DECLARE_FORMAT(drc)
#undef MESHTEX_DECLARE_FORMAT

// glTF 2.0: one reader for both containers (it tells JSON from GLB by the
// magic), and a writer per container.
Mesh read_gltf(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag);
std::string write_gltf(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
std::string write_glb(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);

// Shorthand for a reader's failure: Error(InvalidInput, options.name, what, where).
[[noreturn]] void fail(const MeshReadOptions& options, const std::string& what, const std::string& where = {});

}  // namespace meshtex::io
