// Internal to the io module: Wavefront material libraries (.mtl), read into
// and written from meshtex::Material for the OBJ reader and writer.
#pragma once

#include "side_file_names.h"

#include <meshtex/io.h>

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace meshtex::io {

// The materials of one .mtl file by name. `name` is the .mtl's path
// relative to the mesh (texture paths are relative to its directory, and
// stored relative to the mesh), `file` the name errors give it. `load`
// reads a texture image by that mesh-relative path (null: images keep their
// path only; a failing load is a warning, the path kept). Throws
// Error(InvalidInput, file, what, "line N") for anything that is not a .mtl
// statement or a malformed value.
std::map<std::string, Material> read_mtl(std::string_view text, const std::string& name, const std::string& file,
                                         const std::function<std::string(const std::string&)>& load,
                                         Diagnostics& diag);

// The .mtl text for `materials` under the given unique names; images with
// bytes are named by `images` and appended to `files` once each.
std::string write_mtl(const std::vector<Material>& materials, const std::vector<std::string>& names,
                      ImageFileNames& images, std::vector<SideFile>& files, Diagnostics& diag);

}  // namespace meshtex::io
