// The mesh targets' common step: one read_mesh of the input as one format,
// and the files a mesh refers to served from memory.
#pragma once

#include "fuzz_target.h"

#include <meshtex/io.h>

#include <map>
#include <string>
#include <string_view>

namespace meshtex::fuzz {

// read_mesh's options for a target: `files` (by name) are what
// load_resource finds; any other name is a missing file, as the programs
// report it (Error(InvalidInput)).
inline MeshReadOptions serving(std::map<std::string, std::string> files) {
    MeshReadOptions options;
    options.name = "fuzz";
    options.load_resource = [files = std::move(files)](const std::string& uri) {
        if (auto it = files.find(uri); it != files.end()) return it->second;
        throw Error(ExitStatus::InvalidInput, uri, "no such file");
    };
    return options;
}

inline MeshReadOptions no_files() {
    MeshReadOptions options;
    options.name = "fuzz";
    return options;
}

// Sniffing runs first on every input, as the programs do before reading.
inline bool read_mesh_input(std::string_view bytes, MeshFormat format, const MeshReadOptions& options) {
    (void)sniff_mesh_format(bytes);
    return accepted([&] {
        Diagnostics diag;
        expect_valid(read_mesh(bytes, format, options, diag));
    });
}

}  // namespace meshtex::fuzz
