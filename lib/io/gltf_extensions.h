// Internal to the io module: which glTF extensions the reader understands,
// and what it does about the others (glTF 2.0 spec, 3.12: a loader must
// refuse a file whose extensionsRequired it does not support, and may
// ignore the extensions only used).
#pragma once

#include <meshtex/io.h>

#include <nlohmann/json.hpp>

namespace meshtex::io::gltf {

// Checks the document's extensionsRequired and extensionsUsed. An extension
// the reader neither reads nor can skip without changing the geometry it
// returns, listed as required, is Error(Unsupported) naming it. Every used
// extension that is not read gets one warning in `diag` (unmodelled when
// skipping it loses only data meshtex does not model: lights, materials,
// texture containers). Malformed lists are Error(InvalidInput). O(names).
void check_extensions(const nlohmann::json& root, const MeshReadOptions& options, Diagnostics& diag);

}  // namespace meshtex::io::gltf
