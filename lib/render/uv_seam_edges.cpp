// UV seam edges for the preview's --show-seams overlay. Written by hand: a
// sort of the corners' edges is all it takes, and an OpenMesh halfedge view
// would refuse the non-manifold edges a preview must still show.
#include "preview_scene.h"

#include <algorithm>
#include <tuple>

namespace meshtex::render::detail {

namespace {

// One polygon edge as seen from one face: its ends in ascending position
// index, the UV index at each of those ends, and the corner it starts at.
struct CornerEdge {
    uint32_t low, high;         // position indices, low < high (or equal for a degenerate edge)
    uint32_t uv_low, uv_high;   // UV indices at low and high
    uint32_t corner;

    auto key() const { return std::tie(low, high); }
};

}  // namespace

std::vector<uint8_t> uv_seam_edges(const Mesh& mesh) {
    std::vector<CornerEdge> edges;
    edges.reserve(mesh.corner_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
        for (uint32_t e = 0; e < n; ++e) {
            const uint32_t a = begin + e, b = begin + (e + 1) % n;
            uint32_t va = mesh.face_vertices[a], vb = mesh.face_vertices[b];
            uint32_t ta = mesh.uv.indices[a], tb = mesh.uv.indices[b];
            if (vb < va) std::swap(va, vb), std::swap(ta, tb);
            edges.push_back({va, vb, ta, tb, a});
        }
    }
    std::sort(edges.begin(), edges.end(), [](const CornerEdge& x, const CornerEdge& y) {
        return std::tie(x.low, x.high, x.corner) < std::tie(y.low, y.high, y.corner);
    });
    std::vector<uint8_t> seam(mesh.corner_count(), 0);
    for (size_t i = 0; i < edges.size();) {
        size_t j = i + 1;
        while (j < edges.size() && edges[j].key() == edges[i].key()) ++j;
        const bool shared_uvs = j - i == 2 && edges[i].uv_low == edges[i + 1].uv_low &&
                                edges[i].uv_high == edges[i + 1].uv_high;
        if (!shared_uvs)
            for (size_t k = i; k < j; ++k) seam[edges[k].corner] = 1;
        i = j;
    }
    return seam;
}

}  // namespace meshtex::render::detail
