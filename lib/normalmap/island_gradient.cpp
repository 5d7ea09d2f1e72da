// Island-aware derivatives: the highest-order stencil of the chosen filter
// whose taps all lie in the texel's island, down to one-sided first order;
// Sobel and Scharr smooth across only over rows (columns) of the island,
// their weights renormalised.
#include "island_gradient.h"

#include <meshtex/disjoint_sets.h>

#include <cmath>
#include <map>

namespace meshtex::normalmap {

IslandGradient::IslandGradient(const HeightPlane& field, const raster::TexelCoverage& coverage, const Mesh& m,
                               const ImageOptions& options)
    : field_(field), coverage_(coverage), filter_(options.filter) {
    const uint32_t n = uint32_t(m.face_count());
    DisjointSets islands(n);
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_owner;
    for (uint32_t f = 0; f < n; ++f)
        for (int i = 0; i < 3; ++i) {
            uint32_t a = m.uv.indices[3 * f + uint32_t(i)], b = m.uv.indices[3 * f + uint32_t((i + 1) % 3)];
            auto [it, added] = edge_owner.emplace(std::minmax(a, b), f);
            if (!added) islands.join(f, it->second);
        }
    island_of_triangle_.resize(n);
    for (uint32_t f = 0; f < n; ++f) island_of_triangle_[f] = islands.find(f);
}

bool IslandGradient::same_island(int x, int y, uint32_t island) const {
    if (x < 0 || y < 0 || x >= coverage_.width || y >= coverage_.height) return false;
    const raster::TexelSample& s = coverage_.at(x, y);
    return s.coverage != raster::Coverage::None && island_of_triangle_[s.triangle] == island;
}

double IslandGradient::along(int x, int y, int dx, int dy, uint32_t island) const {
    auto in = [&](int k) { return same_island(x + k * dx, y + k * dy, island); };
    auto h = [&](int k) { return double(field_.at(x + k * dx, y + k * dy)); };
    if (filter_ == Filter::Forward) {
        if (in(1)) return h(1) - h(0);
        if (in(-1)) return h(0) - h(-1);
        return 0;
    }
    if (filter_ == Filter::Central4 && in(-2) && in(-1) && in(1) && in(2))
        return (h(-2) - 8 * h(-1) + 8 * h(1) - h(2)) / 12;
    if (in(-1) && in(1)) return (h(1) - h(-1)) / 2;
    if (in(1) && in(2)) return (-3 * h(0) + 4 * h(1) - h(2)) / 2;
    if (in(-1) && in(-2)) return (3 * h(0) - 4 * h(-1) + h(-2)) / 2;
    if (in(1)) return h(1) - h(0);
    if (in(-1)) return h(0) - h(-1);
    return 0;
}

Vec2 IslandGradient::at(int x, int y) const {
    uint32_t island = island_of_triangle_[coverage_.at(x, y).triangle];
    if (filter_ != Filter::Sobel && filter_ != Filter::Scharr)
        return {along(x, y, 1, 0, island), along(x, y, 0, 1, island)};
    const double side = filter_ == Filter::Sobel ? 1 : 3, centre = filter_ == Filter::Sobel ? 2 : 10;
    double gx = centre * along(x, y, 1, 0, island), gy = centre * along(x, y, 0, 1, island);
    double wx = centre, wy = centre;
    for (int k : {-1, 1}) {
        if (same_island(x, y + k, island)) gx += side * along(x, y + k, 1, 0, island), wx += side;
        if (same_island(x + k, y, island)) gy += side * along(x + k, y, 0, 1, island), wy += side;
    }
    return {gx / wx, gy / wy};
}

}  // namespace meshtex::normalmap
