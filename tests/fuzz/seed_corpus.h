// The seed corpus of the fuzz targets, made in code by meshtex's own writers
// (so no binary corpus is committed, and the seeds follow the writers when
// they change): valid files of every format and layout a reader takes, for
// mutations to start from. Small on purpose: a mutation of a small file
// reaches the reader's checks in microseconds.
#pragma once

#include <meshtex/io.h>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::fuzz {

// The targets, as tests/fuzz/fuzz_<name>.cpp names them: obj mtl ply off
// stl om drc gltf glb png image profile.
std::span<const std::string_view> target_names();

// The seeds of `target` (one of target_names()), in a fixed order: same
// bytes on every run. Throws std::invalid_argument for an unknown name.
std::vector<std::string> seed_corpus(std::string_view target);

// A textured cube written as OBJ beside its .mtl and texture images (one
// PNG, one JPEG-named PNG): the OBJ target serves these side files from
// memory, and the MTL target reads this OBJ with its input as the .mtl.
MeshFiles textured_obj();

}  // namespace meshtex::fuzz
