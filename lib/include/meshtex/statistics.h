// meshtex core: counts, topology and areas of a mesh, as meshtex-info
// reports them.
#pragma once

#include <meshtex/core.h>

namespace meshtex {

// Mesh statistics (meshtex-info, meshtex-check). Edges are unordered vertex
// pairs; an edge used by one face is a boundary edge, by more than two faces
// non-manifold. A vertex is non-manifold when the faces around it do not
// form one fan (bow tie) or it lies on a non-manifold edge.

struct MeshStatistics {
    size_t vertices = 0, faces = 0, corners = 0, edges = 0;
    size_t triangles = 0, quads = 0, polygons = 0;   // faces by size: 3, 4, more
    size_t uv_values = 0, normal_values = 0, tangent_values = 0;
    size_t creases = 0, vertex_corners = 0;
    Box3 bounds;
    size_t components = 0;            // connected by shared vertices, isolated vertices excluded
    size_t isolated_vertices = 0;
    size_t boundary_edges = 0, boundary_loops = 0;
    size_t non_manifold_edges = 0, non_manifold_vertices = 0;
    long long euler_characteristic = 0;   // V - E + F over referenced vertices
    // genus from chi = 2C - 2g - b, meaningful only for manifold meshes
    double genus = 0;
    bool manifold = true;
    size_t degenerate_faces = 0;      // zero area (within 1e-12 of the bbox diagonal squared)
    size_t repeated_vertex_faces = 0; // a face naming the same vertex twice
    // UVs (present only if the mesh has them)
    Vec2 uv_min{HUGE_VAL, HUGE_VAL}, uv_max{-HUGE_VAL, -HUGE_VAL};
    double uv_area = 0;               // sum of |signed area| in UV space
    size_t flipped_uv_faces = 0;      // UV signed area negative (clockwise): texture mirrored
    size_t zero_area_uv_faces = 0;
    double surface_area = 0;
};

// The statistics of a mesh that passes find_mesh_defect() (asserted). Cost:
// one edge map (build_edge_map), union-find over the vertices and over the
// corners, and one parallel pass over the faces; the result does not depend
// on the thread count.
MeshStatistics compute_statistics(const Mesh& mesh);

}  // namespace meshtex
