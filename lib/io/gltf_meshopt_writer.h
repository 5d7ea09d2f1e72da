// Internal to the io module: the glTF writer's EXT_meshopt_compression form
// (MeshoptOptions in io.h): quantised streams (KHR_mesh_quantization),
// compressed into buffer 0, decoding into a fallback buffer 1 that holds no
// data.
#pragma once

#include "draco_mesh.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace meshtex::io::gltf {

// What the primitive and its node need.
struct MeshoptPrimitive {
    nlohmann::ordered_json attributes;    // semantic -> accessor index
    size_t indices = 0;                   // accessor index
    std::array<double, 3> translation{};  // the node's dequantisation: p = translation + scale * q
    double scale = 1;
};

// Appends the accessors, buffer views and compressed bytes of `v` (UVs in
// glTF's v-down convention, normals and tangents unit) to the document's
// arrays and buffer 0; `fallback_bytes` grows by the decoded size the views
// take in buffer 1. Throws Error(Usage) naming MeshoptOptions' fields for
// bit counts out of range. Deterministic; O(vertices + indices).
MeshoptPrimitive add_meshopt_primitive(nlohmann::ordered_json& accessors, nlohmann::ordered_json& buffer_views,
                                       std::string& bin, uint64_t& fallback_bytes, const VertexArrays& v,
                                       const MeshoptOptions& options, Diagnostics& diag);

// Adds the fallback buffer 1 and both extensions, used and required, to a
// finished document whose "buffers" holds buffer 0.
void finish_meshopt_document(nlohmann::ordered_json& doc, uint64_t fallback_bytes);

}  // namespace meshtex::io::gltf
