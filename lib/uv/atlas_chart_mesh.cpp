// A chart as the solver's indexed triangle list, and the isometric layout of
// a single face, and the disk test of a chart mesh (atlas_internal.h).
#include "atlas_internal.h"

#include <algorithm>
#include <cmath>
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

// The face's fan triangles unfolded about corner 0, each true to size: a
// non-planar polygon projected onto a plane can turn non-convex and its fan
// triangles overlap, while the unfolded fan keeps every triangle
// counter-clockwise as long as the angles at corner 0 sum below 2 pi.
std::vector<Vec2> flatten_face(const AtlasSurface& surface, uint32_t face) {
    const Mesh& mesh = *surface.mesh;
    const uint32_t begin = mesh.face_begin(face), n = mesh.face_size(face);
    auto position = [&](uint32_t k) { return surface.positions[mesh.face_vertices[begin + k]]; };
    const Vec3 origin = position(0);
    std::vector<Vec2> uv(n);
    double direction = 0;   // angle of corner k's edge from corner 0
    uv[1] = {length(position(1) - origin), 0};
    for (uint32_t k = 1; k + 1 < n; ++k) {
        const Vec3 a = position(k) - origin, b = position(k + 1) - origin;
        direction += std::atan2(length(cross(a, b)), dot(a, b));
        const double r = length(b);
        uv[k + 1] = {r * std::cos(direction), r * std::sin(direction)};
    }
    return uv;
}

}  // namespace meshtex::uv

namespace meshtex::uv {

// Euler characteristic V - E + F = 2 - 2 genus - loops is 1 for a connected
// surface only as a disk; the edge and vertex tests make it a surface
// (every edge on one or two triangles, oppositely directed, and no vertex
// where two boundary arcs pinch).
bool is_disk(const ChartMesh& cm) {
    std::unordered_map<uint64_t, int> use;   // (lower, higher vertex) -> +1 per lower-to-higher side, -1 per other
    std::unordered_map<uint64_t, int> count;
    for (const auto& t : cm.triangles)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = t[k], b = t[(k + 1) % 3];
            const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            use[key] += a < b ? 1 : -1;
            ++count[key];
        }
    std::vector<int> boundary_sides(cm.position.size(), 0);
    for (const auto& [key, n] : count) {
        if (n > 2 || (n == 2 && use[key] != 0)) return false;
        if (n == 1) ++boundary_sides[key >> 32], ++boundary_sides[key & 0xffffffffu];
    }
    for (int sides : boundary_sides)
        if (sides != 0 && sides != 2) return false;
    return int64_t(cm.position.size()) - int64_t(count.size()) + int64_t(cm.triangles.size()) == 1;
}

}  // namespace meshtex::uv
