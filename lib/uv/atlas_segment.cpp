// Chart segmentation by greedy region growing (atlas_internal.h). Written by
// hand: no Debian library segments a mesh into disk charts (CGAL 5.5's
// parameterization takes one disk; docs/uv-mapping.md, "Libraries").
//
// A chart grows best-first (smallest normal deviation, ties by face index)
// and a face joins only when the chart stays a disk: it must share with the
// chart one contiguous run of k of its n sides (0 < k < n) and touch the
// chart at exactly the k + 1 vertices of that run. Gluing a polygon to a disk
// along one boundary arc gives a disk, so by induction no chart is ever
// closed, annular or pinched at a vertex, and CGAL always gets a disk.
#include "atlas_internal.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace meshtex::uv {

namespace {

// Quantised so that the order does not hinge on the last bits, which the
// normalisation of a scaled or moved copy of the mesh may change.
int64_t quantised(double value) { return std::llround(value * 0x1p40); }

class ChartGrower {
public:
    ChartGrower(const AtlasSurface& s, const std::vector<uint32_t>& faces, double cone_cos, double max_area)
        : s_(s), mesh_(*s.mesh), faces_(faces), chart_of_(faces.size(), kFree), cone_cos_(cone_cos),
          max_area_(max_area) {}

    // Grows one chart from `seed` (a local index); returns its faces.
    AtlasChart grow(uint32_t seed) {
        const uint32_t id = charts_++;
        vertex_use_.clear();
        chart_normal_ = {};
        chart_area_ = 0;
        Queue queue;
        add(seed, id, queue);
        while (!queue.empty() && (max_area_ <= 0 || chart_area_ < max_area_)) {
            const uint32_t f = queue.top().second;
            queue.pop();
            if (chart_of_[f] == kFree && accepts(f, id)) add(f, id, queue);
        }
        AtlasChart chart;
        chart.faces = std::move(members_);
        members_.clear();
        std::sort(chart.faces.begin(), chart.faces.end());
        return chart;
    }

    bool free(uint32_t local) const { return chart_of_[local] == kFree; }

private:
    static constexpr uint32_t kFree = UINT32_MAX;
    static constexpr double kBoundaryWeight = 0.5;
    using Entry = std::pair<int64_t, uint32_t>;   // (quantised deviation, local face)
    using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

    // Local index of mesh face f in the subset, or kFree when outside it.
    uint32_t local(uint32_t f) const {
        if (f == kNoFace) return kFree;
        auto it = std::lower_bound(faces_.begin(), faces_.end(), f);
        return it != faces_.end() && *it == f ? uint32_t(it - faces_.begin()) : kFree;
    }

    double deviation(uint32_t local_face) const {
        const double len = length(chart_normal_);
        return len > 0 ? 1 - dot(s_.normal[faces_[local_face]], chart_normal_ * (1 / len)) : 0;
    }

    // Normal deviation, plus a penalty for the sides the face would add to
    // the chart's boundary: faces filling a notch come first, so boundaries
    // stay short and charts pack tightly (xatlas weighs straightness alike).
    double cost(uint32_t lf, uint32_t id) const {
        const uint32_t f = faces_[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        uint32_t shared = 0;
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t other = local(s_.across[begin + k]);
            shared += other != kFree && chart_of_[other] == id;
        }
        return deviation(lf) + kBoundaryWeight * double(n - shared) / n;
    }

    bool accepts(uint32_t lf, uint32_t id) const {
        const uint32_t f = faces_[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        if (cone_cos_ > -1 && 1 - deviation(lf) < cone_cos_) return false;
        uint32_t shared = 0, runs = 0, touching = 0;
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t other = local(s_.across[begin + k]);
            const uint32_t prev = local(s_.across[begin + (k + n - 1) % n]);
            const bool in = other != kFree && chart_of_[other] == id;
            const bool prev_in = prev != kFree && chart_of_[prev] == id;
            shared += in;
            runs += in && !prev_in;
            touching += vertex_use_.count(mesh_.face_vertices[begin + k]);
        }
        return shared > 0 && shared < n && runs == 1 && touching == shared + 1;
    }

    void add(uint32_t lf, uint32_t id, Queue& queue) {
        const uint32_t f = faces_[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        chart_of_[lf] = id;
        members_.push_back(f);
        chart_normal_ = chart_normal_ + s_.normal[f] * s_.area[f];
        chart_area_ += s_.area[f];
        for (uint32_t k = 0; k < n; ++k) ++vertex_use_[mesh_.face_vertices[begin + k]];
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t other = local(s_.across[begin + k]);
            if (other != kFree && chart_of_[other] == kFree && !s_.degenerate[faces_[other]])
                queue.push({quantised(cost(other, id)), other});
        }
    }

    const AtlasSurface& s_;
    const Mesh& mesh_;
    const std::vector<uint32_t>& faces_;
    std::vector<uint32_t> chart_of_;
    std::unordered_map<uint32_t, uint32_t> vertex_use_;
    std::vector<uint32_t> members_;   // mesh faces of the chart growing
    Vec3 chart_normal_;
    double chart_area_ = 0;
    double cone_cos_, max_area_;
    uint32_t charts_ = 0;
};

// Local indices of the non-degenerate faces, largest area first (ties by index).
std::vector<uint32_t> seed_order(const AtlasSurface& s, const std::vector<uint32_t>& faces) {
    std::vector<uint32_t> order;
    double largest = 0;
    for (uint32_t i = 0; i < faces.size(); ++i)
        if (!s.degenerate[faces[i]]) order.push_back(i), largest = std::max(largest, s.area[faces[i]]);
    std::vector<int64_t> key(faces.size(), 0);
    for (uint32_t i : order) key[i] = quantised(s.area[faces[i]] / largest);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] > key[b]; });
    return order;
}

}  // namespace

std::vector<AtlasChart> grow_charts(const AtlasSurface& surface, const std::vector<uint32_t>& faces, double cone_cos,
                                    double max_area) {
    ChartGrower grower(surface, faces, cone_cos, max_area);
    std::vector<AtlasChart> charts;
    for (uint32_t seed : seed_order(surface, faces))
        if (grower.free(seed)) charts.push_back(grower.grow(seed));
    return charts;
}

static Vec3 face_centroid(const AtlasSurface& s, uint32_t f) {
    const Mesh& mesh = *s.mesh;
    Vec3 sum;
    for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) sum = sum + s.positions[mesh.face_vertices[c]];
    return sum * (1.0 / mesh.face_size(f));
}

std::vector<AtlasChart> split_chart(const AtlasSurface& surface, const AtlasChart& chart) {
    Vec3 centre;
    double total = 0;
    for (uint32_t f : chart.faces) centre = centre + face_centroid(surface, f) * surface.area[f], total += surface.area[f];
    centre = centre * (1 / total);
    uint32_t seed = 0;
    int64_t farthest = -1;
    for (uint32_t i = 0; i < chart.faces.size(); ++i) {
        const Vec3 d = face_centroid(surface, chart.faces[i]) - centre;
        const int64_t key = quantised(dot(d, d));
        if (key > farthest) farthest = key, seed = i;
    }
    ChartGrower half(surface, chart.faces, -2, 0.5 * total);
    std::vector<AtlasChart> parts{half.grow(seed)};
    std::vector<uint32_t> rest;
    std::set_difference(chart.faces.begin(), chart.faces.end(), parts[0].faces.begin(), parts[0].faces.end(),
                        std::back_inserter(rest));
    if (rest.empty()) {
        // The half took everything (its last face held most of the area):
        // single faces always make progress.
        parts.clear();
        for (uint32_t f : chart.faces) parts.push_back(AtlasChart{{f}, {}});
        return parts;
    }
    for (AtlasChart& part : grow_charts(surface, rest, -2)) parts.push_back(std::move(part));
    return parts;
}

}  // namespace meshtex::uv
