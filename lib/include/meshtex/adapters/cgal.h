// meshtex adapters: a meshtex::Mesh as a CGAL Surface_mesh, for the CGAL
// algorithms (Polygon Mesh Processing, parameterization). CGAL is heavy to
// compile: include this only where a CGAL algorithm runs, in a translation
// unit built with -frounding-math (CGAL's filtered predicates need it).
#pragma once

#include <meshtex/core.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

namespace meshtex {

// Plain double arithmetic: no GMP-backed exact kernel in meshtex.
using CgalKernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// Property maps to_cgal adds:
//   face -> index of the meshtex face it came from (uint32_t), always;
//   halfedge -> uv (Point_2) / normal (Vector_3) of the corner at the
//   halfedge's target inside its face, when the mesh has them.
inline constexpr const char* kCgalSourceFaceMap = "f:meshtex_face";
inline constexpr const char* kCgalUvMap = "h:meshtex_uv";
inline constexpr const char* kCgalNormalMap = "h:meshtex_normal";

// Builds the Surface_mesh of `mesh`: vertex i is Vertex_index(i), faces are
// added in order. Faces Surface_mesh rejects (non-manifold edge or vertex,
// a vertex named twice) are left out and reported in one warning with their
// count; the source face map says which meshtex face each face is. Creases
// and tangents are not carried. Cost O(corners).
CgalMesh to_cgal(const Mesh& mesh, Diagnostics& diag);

// Converts back: live vertices and faces in index order (removed elements
// skipped and the rest renumbered), uv and normals from the maps above
// when present, identical values shared.
Mesh from_cgal(const CgalMesh& sm);

}  // namespace meshtex
