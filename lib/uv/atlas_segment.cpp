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

constexpr uint32_t kFree = UINT32_MAX;

// The faces being segmented (a subset of the mesh's, ascending) and which
// chart each has joined.
struct Segmentation {
    Segmentation(const AtlasSurface& s, const std::vector<uint32_t>& faces)
        : s(s), mesh(*s.mesh), faces(faces), all(faces.size() == s.mesh->face_count()), owner(faces.size(), kFree) {}

    // Local index of mesh face f in the subset, or kFree when outside it.
    uint32_t local(uint32_t f) const {
        if (f == kNoFace) return kFree;
        if (all) return f;   // every face, so the subset is the identity
        auto it = std::lower_bound(faces.begin(), faces.end(), f);
        return it != faces.end() && *it == f ? uint32_t(it - faces.begin()) : kFree;
    }

    const AtlasSurface& s;
    const Mesh& mesh;
    const std::vector<uint32_t>& faces;
    const bool all;
    std::vector<uint32_t> owner;   // per local face: its chart, or kFree
};

// How many faces of the chart growing use each vertex: an array over the
// mesh's vertices for the whole mesh, a map for the subset of one chart
// (split in two while the flattening runs, on every thread at once).
class VertexUse {
public:
    VertexUse(size_t vertices, bool dense) : dense_(dense) {
        if (dense) count_.assign(vertices, 0);
    }
    bool used(uint32_t v) const { return dense_ ? count_[v] > 0 : sparse_.count(v) > 0; }
    void add(uint32_t v) {
        if (!dense_) ++sparse_[v];
        else if (count_[v]++ == 0) touched_.push_back(v);
    }
    void clear() {
        for (uint32_t v : touched_) count_[v] = 0;
        touched_.clear();
        sparse_.clear();
    }

private:
    bool dense_;
    std::vector<uint32_t> count_, touched_;
    std::unordered_map<uint32_t, uint32_t> sparse_;
};

// Grows one chart at a time (its scratch is reused), reading the owners;
// the caller records the chart's faces as owned.
class ChartGrower {
public:
    ChartGrower(const Segmentation& seg, double cone_cos, double max_area)
        : seg_(seg), s_(seg.s), mesh_(seg.mesh), in_chart_(seg.faces.size(), 0),
          vertex_use_(seg.mesh.vertex_count(), seg.all), cone_cos_(cone_cos), max_area_(max_area) {}

    // Grows a chart from `seed` (a local index, free); returns its local faces.
    std::vector<uint32_t> grow(uint32_t seed) {
        ++stamp_;
        chart_normal_ = {};
        chart_area_ = 0;
        Queue queue;
        add(seed, queue);
        while (!queue.empty() && !full()) {
            const uint32_t f = queue.top().second;
            queue.pop();
            if (free(f) && accepts(f)) add(f, queue);
        }
        vertex_use_.clear();
        std::vector<uint32_t> members = std::move(members_);
        members_.clear();
        return members;
    }

private:
    static constexpr double kBoundaryWeight = 0.5;
    using Entry = std::pair<int64_t, uint32_t>;   // (decision_key of the cost, local face)
    using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

    // Whether the chart has reached max_area_ (rounded: a split of a
    // symmetric chart meets the half exactly).
    bool full() const { return max_area_ > 0 && decision_key(chart_area_, max_area_) >= decision_key(1); }

    bool mine(uint32_t local_face) const { return local_face != kFree && in_chart_[local_face] == stamp_; }
    // Free: in no chart, this one included.
    bool free(uint32_t local_face) const { return !mine(local_face) && seg_.owner[local_face] == kFree; }

    double deviation(uint32_t local_face) const {
        const double len = length(chart_normal_);
        return len > 0 ? 1 - dot(s_.normal[seg_.faces[local_face]], chart_normal_ * (1 / len)) : 0;
    }

    // Normal deviation, plus a penalty for the sides the face would add to
    // the chart's boundary: faces filling a notch come first, so boundaries
    // stay short and charts pack tightly (xatlas weighs straightness alike).
    double cost(uint32_t lf) const {
        const uint32_t f = seg_.faces[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        uint32_t shared = 0;
        for (uint32_t k = 0; k < n; ++k) shared += mine(seg_.local(s_.across[begin + k]));
        return deviation(lf) + kBoundaryWeight * double(n - shared) / n;
    }

    bool accepts(uint32_t lf) const {
        const uint32_t f = seg_.faces[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        if (cone_cos_ > -1 && decision_key(1 - deviation(lf)) < decision_key(cone_cos_)) return false;
        uint32_t shared = 0, runs = 0, touching = 0;
        for (uint32_t k = 0; k < n; ++k) {
            const bool in = mine(seg_.local(s_.across[begin + k]));
            const bool prev_in = mine(seg_.local(s_.across[begin + (k + n - 1) % n]));
            shared += in;
            runs += in && !prev_in;
            touching += vertex_use_.used(mesh_.face_vertices[begin + k]);
        }
        return shared > 0 && shared < n && runs == 1 && touching == shared + 1;
    }

    void add(uint32_t lf, Queue& queue) {
        const uint32_t f = seg_.faces[lf], begin = mesh_.face_begin(f), n = mesh_.face_size(f);
        in_chart_[lf] = stamp_;
        members_.push_back(lf);
        chart_normal_ = chart_normal_ + s_.normal[f] * s_.area[f];
        chart_area_ += s_.area[f];
        for (uint32_t k = 0; k < n; ++k) vertex_use_.add(mesh_.face_vertices[begin + k]);
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t other = seg_.local(s_.across[begin + k]);
            if (other != kFree && free(other) && !s_.degenerate[seg_.faces[other]])
                queue.push({decision_key(cost(other)), other});
        }
    }

    const Segmentation& seg_;
    const AtlasSurface& s_;
    const Mesh& mesh_;
    std::vector<uint32_t> in_chart_;     // == stamp_: in the chart growing
    uint32_t stamp_ = 0;
    VertexUse vertex_use_;
    std::vector<uint32_t> members_;      // local faces of the chart growing
    Vec3 chart_normal_;
    double chart_area_ = 0;
    double cone_cos_, max_area_;
};

// Local indices of the non-degenerate faces, largest area first (ties by index).
std::vector<uint32_t> seed_order(const AtlasSurface& s, const std::vector<uint32_t>& faces) {
    std::vector<uint32_t> order;
    double largest = 0;
    for (uint32_t i = 0; i < faces.size(); ++i)
        if (!s.degenerate[faces[i]]) order.push_back(i), largest = std::max(largest, s.area[faces[i]]);
    std::vector<int64_t> key(faces.size(), 0);
    for (uint32_t i : order) key[i] = decision_key(s.area[faces[i]], largest);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] > key[b]; });
    return order;
}

// The chart's faces as mesh faces, ascending.
AtlasChart chart_of(const Segmentation& seg, const std::vector<uint32_t>& members) {
    AtlasChart chart;
    for (uint32_t lf : members) chart.faces.push_back(seg.faces[lf]);
    std::sort(chart.faces.begin(), chart.faces.end());
    return chart;
}

}  // namespace

// One chart after another, each from the next seed no earlier chart took:
// a chart depends on what the earlier ones took. (Growing the next seeds'
// charts at once against the charts so far, and keeping each that relied
// only on faces left free, gives the same charts; on bunny and kitten it
// was slower than this loop, the charts beside one another as often as not.)
std::vector<AtlasChart> grow_charts(const AtlasSurface& surface, const std::vector<uint32_t>& faces, double cone_cos,
                                    double max_area) {
    Segmentation seg(surface, faces);
    ChartGrower grower(seg, cone_cos, max_area);
    std::vector<AtlasChart> charts;
    for (uint32_t seed : seed_order(surface, faces)) {
        if (seg.owner[seed] != kFree) continue;
        const std::vector<uint32_t> members = grower.grow(seed);
        for (uint32_t lf : members) seg.owner[lf] = uint32_t(charts.size());
        charts.push_back(chart_of(seg, members));
    }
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
    // The farthest by a rounded key, ties to the lowest face.
    std::vector<double> distance2(chart.faces.size());
    double largest = 0;
    for (uint32_t i = 0; i < chart.faces.size(); ++i) {
        const Vec3 d = face_centroid(surface, chart.faces[i]) - centre;
        distance2[i] = dot(d, d), largest = std::max(largest, distance2[i]);
    }
    uint32_t seed = 0;
    int64_t farthest = -1;
    for (uint32_t i = 0; i < chart.faces.size() && largest > 0; ++i)
        if (const int64_t key = decision_key(distance2[i], largest); key > farthest) farthest = key, seed = i;
    const Segmentation seg(surface, chart.faces);
    std::vector<AtlasChart> parts{chart_of(seg, ChartGrower(seg, -2, 0.5 * total).grow(seed))};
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
