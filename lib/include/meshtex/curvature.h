// meshtex core: discrete curvature of a triangle mesh at its vertices, what
// the transfer bake's curvature map interpolates.
#pragma once

#include <meshtex/core.h>

#include <string>
#include <vector>

namespace meshtex {

// Signed mean curvature H = (k1 + k2) / 2 at every vertex of a triangle mesh (1 / object units),
// positive where the surface bends away from its normal as on a sphere seen from outside with
// outward (counter-clockwise) faces: a sphere of radius R gives +1/R.
//
// One value per position (mesh.positions), so corners that differ only in
// UVs or normals share it. The mean curvature normal is the cotangent
// Laplace-Beltrami operator over mixed Voronoi areas of Meyer, Desbrun,
// Schroeder and Barr (2003), K(v) = 1 / (2 A_mixed) sum_j (cot a_j + cot b_j)
// (p_v - p_j); |H| = |K| / 2, and H takes the sign of dot(K, n) with n the
// area-weighted vertex normal (on a convex surface with outward faces K
// points along n). Faces of more than three corners are fanned into
// triangles first (triangulate(), on a copy); every face on an edge counts,
// so non-manifold edges need no care.
//
// A degenerate triangle (twice its area at most 1e-12 times its longest
// edge squared, so that its cotangents would be rounding noise) contributes
// nothing, neither to the sums nor to the boundary. Where the formula means
// nothing, on a boundary vertex (on an edge that exactly one triangle with
// area uses) and on a vertex with no triangle area around it, the value is
// the mean of the values of its edge neighbours (in the triangulated mesh)
// that have their own, weighted by their mixed areas, or 0 when no
// neighbour has one (a strip one triangle wide, a vertex no face uses).
// This is one pass over the edges, not repeated outwards.
//
// Positions are taken in units of power_of_two_unit(largest_coordinate), so
// meshes of any ordinary size (1e-100 to 1e100) neither overflow nor
// underflow and scaling a mesh by a power of two scales H exactly.
// Precondition: the mesh passes find_mesh_defect() (asserted). Cost:
// O(corners) plus one edge map (build_edge_map); the per-face work is a
// parallel_for and the result does not depend on the thread count.
// Errors: Error(InvalidInput, name) for a mesh without faces.
std::vector<double> mean_curvature(const Mesh& mesh, const std::string& name);

}  // namespace meshtex
