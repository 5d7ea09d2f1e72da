// Mesh statistics (placeholder until implemented).
#include <meshtex/core.h>

namespace meshtex {

MeshStatistics compute_statistics(const Mesh& mesh) {
    MeshStatistics s;
    s.vertices = mesh.vertex_count();
    s.faces = mesh.face_count();
    s.corners = mesh.corner_count();
    return s;
}

}  // namespace meshtex
