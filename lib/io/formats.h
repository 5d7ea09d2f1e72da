// Internal to the io module: the mesh format registry. Each format has a
// reader, a writer and a sniffer in its own source files (obj.cpp,
// ply_reader.cpp and ply_writer.cpp, ...) and one entry in
// format_registry.cpp naming them beside its extensions and capabilities.
// Everything else reads the registry: the name lookups and detection, and
// read_mesh / write_mesh in mesh_format.cpp, which dispatch to a format's
// functions and check the result's invariants.
#pragma once

#include <meshtex/io.h>

#include <span>

namespace meshtex::io {

using MeshReader = Mesh (*)(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag);
using MeshWriter = std::string (*)(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
// Writes the mesh file and the files beside it (write_mesh_files, io.h).
using MeshFilesWriter = MeshFiles (*)(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
// Whether `bytes` begin as the format's files do. Cheap: looks at the first
// 64 KiB at most, and never past bytes.size().
using MeshSniffer = bool (*)(std::string_view bytes);

// Sniffers run in passes, every format's of one pass before the next:
// magic bytes first, then binary STL, which is told by its size alone (its
// 80-byte header is free text and may begin like any other format), then
// text statements. Within a pass the tests exclude each other.
enum class SniffPass { Magic, Size, Text };

struct FormatEntry {
    MeshFormatInfo info;
    SniffPass pass;
    MeshSniffer sniff;
    MeshReader read;
    MeshWriter write;
    // Set for the formats that hold materials (their writers may write
    // files beside the mesh); `write` is then write_files' main file with
    // options.file_name "". Formats without it drop materials.
    MeshFilesWriter write_files = nullptr;
};

// The registry, one entry per MeshFormat in enum order.
std::span<const FormatEntry> format_registry();
const FormatEntry& format_entry(MeshFormat format);

#define MESHTEX_DECLARE_FORMAT(fmt)                                                             \
    bool sniff_##fmt(std::string_view bytes);                                                   \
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
// magic), and a sniffer and a writer per container.
Mesh read_gltf(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag);
bool sniff_gltf(std::string_view bytes);
bool sniff_glb(std::string_view bytes);
std::string write_gltf(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
std::string write_glb(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
MeshFiles write_gltf_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
MeshFiles write_glb_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);
MeshFiles write_obj_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag);

// Shorthand for a reader's failure: Error(InvalidInput, options.name, what, where).
[[noreturn]] void fail(const MeshReadOptions& options, const std::string& what, const std::string& where = {});

}  // namespace meshtex::io
