// The rule passes over a mesh, each adding its findings to a sink, and the
// per-face figures they share. Internal to the check module.
#pragma once

#include <meshtex/edge_map.h>
#include <meshtex/uv.h>

#include "findings.h"

#include <mutex>
#include <optional>

namespace meshtex::check {

struct MeshContext {
    MeshContext(const Mesh& mesh, const Settings& settings);
    const Mesh& mesh;
    const Settings& settings;
    std::vector<double> face_area;     // surface area per face
    std::vector<Vec3> face_normal;     // unit geometric normal, zero for a degenerate face
    double total_area = 0;
    double degenerate_area = 0;        // at or below: zero area (1e-12 of the squared diagonal)
    EdgeMap edges;                     // built once for every edge rule and the UV charts
    std::vector<double> uv_area;       // signed UV area per face (counter-clockwise positive), if UVs

    // The UV charts, found on first use from the edge map; thread-safe (the
    // rule groups run at once).
    const uv::Charts& charts() const;

private:
    mutable std::once_flag charts_once_;
    mutable std::optional<uv::Charts> charts_;
};

// MESH_DEGENERATE_FACE ... MESH_TINY_COMPONENT (mesh_rules.cpp).
void check_topology(const MeshContext& mesh, FindingSink& sink);
// UV_* (uv_rules.cpp): check_uv_layout, then check_uv_overlap when the mesh
// has UVs, then check_uv_density. The three may run at once, into sinks of
// their own.
void check_uvs(const MeshContext& mesh, FindingSink& sink);
// UV_MISSING, UV_OUT_OF_RANGE, UV_ZERO_AREA_FACE, UV_FLIPPED_FACE, UV_SPANS_HALF_TEXTURE.
void check_uv_layout(const MeshContext& mesh, FindingSink& sink);
// UV_OVERLAP (uv_overlap.cpp); needs UVs.
void check_uv_overlap(const MeshContext& mesh, FindingSink& sink);
// UV_STRETCH, UV_TEXEL_DENSITY_RANGE, UV_TEXEL_DENSITY_VARIATION (nothing without UVs).
void check_uv_density(const MeshContext& mesh, FindingSink& sink);
// NORMAL_* and TANGENT_* but TANGENT_NOT_MIKKTSPACE (vector_rules.cpp).
void check_vectors(const MeshContext& mesh, FindingSink& sink);
// TANGENT_NOT_MIKKTSPACE (tangent_space_rules.cpp), on a mesh with tangents,
// normals and UVs (nothing otherwise): after check_vectors' findings.
void check_tangent_space(const MeshContext& mesh, FindingSink& sink);
// NORMAL_MAP_GREEN_FLIPPED (normal_map_convention.cpp): decodes the bound normal maps.
void check_normal_map_convention(const MeshContext& mesh, FindingSink& sink);
// The correlation of a tangent-space normal map's two cross derivatives
// (normal_map_convention.cpp): +1 for a gradient field with green up, -1
// with green down, near 0 where the map does not tell. Cost O(texels).
double green_curl_correlation(const Image& map);

}  // namespace meshtex::check
