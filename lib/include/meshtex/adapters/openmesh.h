// meshtex adapters: a meshtex::Mesh as an OpenMesh polygon mesh, for the
// algorithms that need halfedge connectivity. Include only where OpenMesh is
// wanted; the rest of the library speaks in core.h types.
#pragma once

#include <meshtex/core.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <sstream>
#include <string>

namespace meshtex {

// Double precision throughout, like core.h. Texcoords and normals are
// requested per mesh (request_halfedge_texcoords2D(), ...), so their
// presence says whether the source mesh had them.
struct OpenMeshTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    using TexCoord2D = OpenMesh::Vec2d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<OpenMeshTraits>;

// Names of the custom properties that carry creases: edge sharpness and
// vertex corner sharpness (double, as core.h's EdgeCrease / VertexCorner).
inline constexpr const char* kOpenMeshCreaseProperty = "meshtex:crease";
inline constexpr const char* kOpenMeshCornerProperty = "meshtex:corner";

// The name of the halfedge property (OpenMesh::Vec2d) that carries UV set n
// for n >= 1 (Mesh::extra_uvs[n - 1]): "meshtex:uv1", "meshtex:uv2", ...
std::string openmesh_uv_set_property(size_t n);

// Builds the OpenMesh view of `mesh`. Vertex i and face f of the result are
// vertex i and face f of `mesh`. UVs and normals become halfedge texcoords
// and halfedge normals (the halfedge pointing at a corner's vertex inside
// the corner's face), so seams survive; creases and corners become the
// properties named above. A face OpenMesh cannot add (a "complex edge" or
// "complex vertex", or a face naming a vertex twice) is added on fresh
// copies of its vertices, after the original vertices, with one warning
// giving the count, as OpenMesh's own importer does silently. Creases on
// vertex pairs that are no edge of the result are dropped with a warning.
// Tangents are not carried. Cost O(corners).
PolyMesh to_openmesh(const Mesh& mesh, Diagnostics& diag);

// Converts back: positions, faces in order, halfedge (else vertex)
// texcoords and normals as face-varying channels with identical values
// shared, creases and UV sets 1, 2, ... (up to the first missing) from the
// properties above. Vertices duplicated by
// to_openmesh stay duplicated. Preconditions: consistent halfedge loops and
// no deleted elements (garbage_collection() done).
Mesh from_openmesh(const PolyMesh& polymesh);

// While alive, OpenMesh's omerr() and omlog() go to a string instead of
// std::cerr / std::clog, which are reconnected afterwards; std::clog itself
// is redirected too, because OpenMesh 9.0's OM writer prints "#bytes
// written" straight to it. Nests. Not thread-safe: the streams are
// process-wide.
class OpenMeshMessages {
public:
    OpenMeshMessages();
    ~OpenMeshMessages();
    OpenMeshMessages(const OpenMeshMessages&) = delete;
    OpenMeshMessages& operator=(const OpenMeshMessages&) = delete;
    // What was logged so far, on one line (newlines become "; ").
    std::string text();

private:
    std::ostringstream captured_;
    bool err_was_connected_ = false, log_was_connected_ = false;
    std::streambuf* saved_clog_ = nullptr;
};

}  // namespace meshtex
