// The seam length of a packed atlas (atlas_internal.h): the UV length of the
// chart-boundary sides that a face of another chart shares, in texels.
#include "atlas_internal.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace meshtex::uv {

namespace {

constexpr uint32_t kNoChart = UINT32_MAX;

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

// Per mesh edge (by its two vertices, so non-manifold and inconsistently
// oriented edges count too): the first two distinct charts with a side on it.
std::unordered_map<uint64_t, std::array<uint32_t, 2>> edge_charts(const Mesh& mesh, const std::vector<AtlasChart>& charts) {
    std::unordered_map<uint64_t, std::array<uint32_t, 2>> charts_of;
    for (uint32_t c = 0; c < charts.size(); ++c)
        for (uint32_t f : charts[c].faces)
            for (uint32_t k = 0, n = mesh.face_size(f), begin = mesh.face_begin(f); k < n; ++k) {
                const uint64_t key = edge_key(mesh.face_vertices[begin + k], mesh.face_vertices[begin + (k + 1) % n]);
                auto [it, fresh] = charts_of.try_emplace(key, std::array<uint32_t, 2>{c, kNoChart});
                if (!fresh && it->second[0] != c && it->second[1] == kNoChart) it->second[1] = c;
            }
    return charts_of;
}

}  // namespace

double seam_texels(const Mesh& mesh, const std::vector<AtlasChart>& charts, int resolution) {
    const auto charts_of = edge_charts(mesh, charts);
    double total = 0;
    for (const AtlasChart& chart : charts) {
        uint32_t corner = 0;
        for (uint32_t f : chart.faces) {
            const uint32_t n = mesh.face_size(f), begin = mesh.face_begin(f);
            for (uint32_t k = 0; k < n; ++k) {
                const auto& on = charts_of.at(edge_key(mesh.face_vertices[begin + k], mesh.face_vertices[begin + (k + 1) % n]));
                if (on[1] == kNoChart) continue;   // inside the chart, or on the mesh's border
                const Vec2 d = chart.uv[corner + (k + 1) % n] - chart.uv[corner + k];
                total += std::sqrt(d.x * d.x + d.y * d.y);
            }
            corner += n;
        }
    }
    return total * resolution;
}

}  // namespace meshtex::uv
