// A chart as the solver's indexed triangle list, and the isometric layout of
// a single face (atlas_internal.h).
#include "atlas_internal.h"

#include <unordered_map>

namespace meshtex::uv {

ChartMesh make_chart_mesh(const AtlasSurface& surface, const AtlasChart& chart) {
    const Mesh& mesh = *surface.mesh;
    ChartMesh cm;
    std::unordered_map<uint32_t, uint32_t> local;
    for (uint32_t f : chart.faces) {
        const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
        const uint32_t first = uint32_t(cm.corner_vertex.size());
        for (uint32_t c = begin; c < begin + n; ++c) {
            const uint32_t v = mesh.face_vertices[c];
            auto [it, fresh] = local.try_emplace(v, uint32_t(cm.vertex.size()));
            if (fresh) cm.vertex.push_back(v), cm.position.push_back(surface.positions[v]);
            cm.corner_vertex.push_back(it->second);
        }
        for (uint32_t k = 1; k + 1 < n; ++k)
            cm.triangles.push_back({cm.corner_vertex[first], cm.corner_vertex[first + k], cm.corner_vertex[first + k + 1]});
    }
    return cm;
}

// In the plane of the face's normal: x along its first side, y = n x x, so
// a counter-clockwise face stays counter-clockwise.
std::vector<Vec2> flatten_face(const AtlasSurface& surface, uint32_t face) {
    const Mesh& mesh = *surface.mesh;
    const uint32_t begin = mesh.face_begin(face), n = mesh.face_size(face);
    const Vec3 origin = surface.positions[mesh.face_vertices[begin]];
    Vec3 x = surface.positions[mesh.face_vertices[begin + 1]] - origin;
    x = x * (1 / length(x));
    const Vec3 y = cross(surface.normal[face], x);
    std::vector<Vec2> uv(n);
    for (uint32_t k = 0; k < n; ++k) {
        const Vec3 d = surface.positions[mesh.face_vertices[begin + k]] - origin;
        uv[k] = {dot(d, x), dot(d, y)};
    }
    return uv;
}

}  // namespace meshtex::uv
