// Internal to the io module: glTF materials, textures, samplers and images
// (glTF 2.0 spec, sections 3.8 and 3.9) as the writer emits them.
#pragma once

#include "side_file_names.h"

#include <meshtex/io.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <string_view>
#include <vector>

namespace meshtex::io {

// The arrays of a glTF document that describe a mesh's materials.
struct GltfMaterials {
    nlohmann::ordered_json materials = nlohmann::ordered_json::array();
    nlohmann::ordered_json textures = nlohmann::ordered_json::array();
    nlohmann::ordered_json samplers = nlohmann::ordered_json::array();
    nlohmann::ordered_json images = nlohmann::ordered_json::array();
    std::vector<std::string> extensions_used;   // sorted, no duplicates
};

// Where a writer puts the images that have bytes.
struct GltfImagePlacement {
    // Stores bytes as a buffer view and returns its index (GLB, embedded
    // .gltf); unset: images go to `files` as side files named by `names`.
    std::function<size_t(std::string_view bytes)> add_buffer_view;
    ImageFileNames* names = nullptr;
    std::vector<SideFile>* files = nullptr;
};

// Every material of `mesh` in glTF form, in mesh.materials order (so face
// material indices are glTF material indices), with textures, samplers and
// images shared where equal. Textures the glTF cannot hold are dropped with
// a warning each: all of them when the mesh has no UVs, those of images that
// are neither PNG nor JPEG (glTF's core image types); a texture on a UV set
// the mesh lacks is bound to TEXCOORD_0, with a warning.
GltfMaterials write_gltf_materials(const Mesh& mesh, const GltfImagePlacement& placement, Diagnostics& diag);

}  // namespace meshtex::io
