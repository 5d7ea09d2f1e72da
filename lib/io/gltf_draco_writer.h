// Internal to the io module: the glTF writer's KHR_draco_mesh_compression
// form (DracoOptions::gltf_extension in io.h): the primitive as one Draco
// mesh in a buffer view, its accessors without data (the extension's
// README, "Conformance").
#pragma once

#include "draco_mesh.h"

#include <nlohmann/json.hpp>

#include <string>

namespace meshtex::io::gltf {

// Appends the Draco-compressed primitive of `v` (UVs in glTF's v-down
// convention, normals and tangents unit) to the document's arrays and
// buffer 0; returns the primitive (attributes, indices, mode, extension).
// Errors as encode_draco. Deterministic; O(vertices + indices) plus Draco.
nlohmann::ordered_json add_draco_primitive(nlohmann::ordered_json& accessors, nlohmann::ordered_json& buffer_views,
                                           std::string& bin, const VertexArrays& v, const DracoOptions& options);

// Lists KHR_draco_mesh_compression as used and required.
void finish_draco_document(nlohmann::ordered_json& doc);

}  // namespace meshtex::io::gltf
