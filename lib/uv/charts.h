// UV charts: the faces of a mesh grouped into UV-connected components.
// Internal to the uv module (used by the distortion metrics).
#pragma once

#include <meshtex/core.h>
#include <meshtex/edge_map.h>

#include <vector>

namespace meshtex::uv {

struct Charts {
    std::vector<uint32_t> chart_of_face;   // chart index per face, numbered in order of first face
    size_t count = 0;
};

// Two faces are in one chart when they share an edge whose ends have the same
// UV index in both faces (a seam, where the UV indices differ, separates
// them); charts are the connected components of that relation. A face shares
// no edge with itself, so every face is in exactly one chart. The mesh must
// pass find_mesh_defect() and have UVs. Cost: one edge map (build_edge_map)
// plus near-linear union-find; independent of the thread count.
Charts find_charts(const Mesh& mesh);
// The same from an edge map the caller already built (build_edge_map).
Charts find_charts(const Mesh& mesh, const EdgeMap& map);

}  // namespace meshtex::uv
