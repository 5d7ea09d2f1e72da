// compare_meshes: the largest position, UV and normal differences between a
// reference mesh and another version of it, e.g. after Draco quantization.
//
// Same topology (identical face offsets and face_vertices): corner by
// corner, the Euclidean distance between the two positions, UVs and normals
// each corner refers to; topology_matches = true.
//
// Otherwise (Draco reorders faces and points): the referenced positions of
// each mesh are matched to the nearest referenced position of the other
// (k-d tree: O(n log n)), and max_position_error is the larger of the two
// one-sided maxima, the Hausdorff distance between the vertex sets. Each
// corner of `other` then compares its UV (normal) with those of every
// reference corner at its matched position and takes the smallest
// difference, so seams, where a position has several UVs, are not errors.
// Nearest matching cannot see an error larger than half the distance between
// neighbouring vertices (the point then matches a neighbour): the result is
// a lower bound there, exact for errors below it. topology_matches = false.
//
// A channel present in only one mesh gives an infinite error for it; absent
// from both, 0.
//
// Threads: the maxima are reductions over fixed chunks (a maximum does not
// depend on the order it is taken in), the nearest-point queries a parallel
// loop, and the two meshes are grouped and their trees built at the same
// time, the top levels of each tree in parallel too.
#include "flat_index.h"

#include <meshtex/io.h>

#include <array>
#include <cstring>
#include <numeric>

namespace meshtex {

namespace {

double coordinate(Vec3 p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
double distance2(Vec3 a, Vec3 b) { return dot(a - b, a - b); }

// A balanced k-d tree stored implicitly: the node of range [lo, hi) of
// `order_` is its middle element, split on the axis of the range's largest
// extent.
class PointTree {
public:
    explicit PointTree(const std::vector<Vec3>& points) : points_(points), order_(points.size()), axis_(points.size()) {
        std::iota(order_.begin(), order_.end(), 0u);
        build(0, order_.size(), kParallelLevels);
    }

    // Index of the point nearest `q` (the lowest index among equals); the
    // tree must not be empty.
    uint32_t nearest(Vec3 q) const {
        uint32_t best = order_[0];
        double best_d2 = distance2(q, points_[best]);
        search(0, order_.size(), q, best, best_d2);
        return best;
    }

private:
    // Levels whose two subtrees are built in parallel; below, ranges are
    // small enough that one thread per subtree keeps the cores busy.
    static constexpr int kParallelLevels = 4;
    static constexpr size_t kParallelRange = 1 << 14;

    // A node's two subtrees are disjoint ranges of order_, and what
    // nth_element leaves in a range depends only on the range, so building
    // them at once gives the tree a single thread builds.
    void build(size_t lo, size_t hi, int parallel_levels) {
        if (hi - lo < 2) return;
        Box3 box;
        for (size_t i = lo; i < hi; ++i) {
            const Vec3& p = points_[order_[i]];
            box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
            box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
        }
        const Vec3 size = box.size();
        const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
        const size_t mid = lo + (hi - lo) / 2;
        std::nth_element(order_.begin() + lo, order_.begin() + mid, order_.begin() + hi, [&](uint32_t a, uint32_t b) {
            double ca = coordinate(points_[a], axis), cb = coordinate(points_[b], axis);
            return ca < cb || (ca == cb && a < b);
        });
        axis_[mid] = uint8_t(axis);
        if (parallel_levels == 0 || hi - lo < kParallelRange) {
            build(lo, mid, 0);
            build(mid + 1, hi, 0);
            return;
        }
        parallel_for(2, 1, [&](size_t begin, size_t end) {
            for (size_t side = begin; side < end; ++side)
                side == 0 ? build(lo, mid, parallel_levels - 1) : build(mid + 1, hi, parallel_levels - 1);
        });
    }

    void search(size_t lo, size_t hi, Vec3 q, uint32_t& best, double& best_d2) const {
        if (lo >= hi) return;
        const size_t mid = lo + (hi - lo) / 2;
        const uint32_t index = order_[mid];
        const double d2 = distance2(q, points_[index]);
        if (d2 < best_d2 || (d2 == best_d2 && index < best)) best = index, best_d2 = d2;
        if (hi - lo == 1) return;
        const double diff = coordinate(q, axis_[mid]) - coordinate(points_[index], axis_[mid]);
        const bool left_first = diff < 0;
        search(left_first ? lo : mid + 1, left_first ? mid : hi, q, best, best_d2);
        if (diff * diff <= best_d2) search(left_first ? mid + 1 : lo, left_first ? hi : mid, q, best, best_d2);
    }

    const std::vector<Vec3>& points_;
    std::vector<uint32_t> order_;
    std::vector<uint8_t> axis_;
};

// The distinct (bit-identical) referenced positions of a mesh and, for each,
// the corners at it (CSR).
struct PositionCorners {
    std::vector<Vec3> positions;
    std::vector<uint32_t> unique_of_vertex;  // kNone for unreferenced vertices
    std::vector<uint32_t> begin;             // positions.size() + 1
    std::vector<uint32_t> corners;
};

constexpr uint32_t kNone = UINT32_MAX;

// Corners between progress reports in the serial loops.
constexpr size_t kCornersPerReport = size_t(1) << 16;

PositionCorners group_corners(const Mesh& mesh, ProgressCounter& progress) {
    PositionCorners g;
    g.unique_of_vertex.assign(mesh.vertex_count(), kNone);
    io::FlatIndex<uint64_t, 3> unique_of_bits(mesh.vertex_count());
    std::vector<uint32_t> counts;
    for (size_t c = 0; c < mesh.face_vertices.size(); ++c) {
        if (c % kCornersPerReport == kCornersPerReport - 1) progress.add(kCornersPerReport);
        const uint32_t v = mesh.face_vertices[c];
        uint32_t& u = g.unique_of_vertex[v];
        if (u == kNone) {
            std::array<uint64_t, 3> bits;
            std::memcpy(bits.data(), &mesh.positions[v], sizeof bits);
            auto [index, added] = unique_of_bits.insert(bits);
            if (added) {
                g.positions.push_back(mesh.positions[v]);
                counts.push_back(0);
            }
            u = index;
        }
        ++counts[u];
    }
    g.begin.assign(g.positions.size() + 1, 0);
    for (size_t u = 0; u < counts.size(); ++u) g.begin[u + 1] = g.begin[u] + counts[u];
    g.corners.resize(mesh.corner_count());
    std::vector<uint32_t> fill(g.begin.begin(), g.begin.end() - 1);
    for (size_t c = 0; c < mesh.corner_count(); ++c)
        g.corners[fill[g.unique_of_vertex[mesh.face_vertices[c]]]++] = uint32_t(c);
    return g;
}

// For each point of `queries`, the index of its nearest point in `targets`.
std::vector<uint32_t> match_nearest(const std::vector<Vec3>& queries, const std::vector<Vec3>& targets,
                                    ProgressCounter& progress) {
    std::vector<uint32_t> match(queries.size());
    if (targets.empty()) return match;
    PointTree tree(targets);
    parallel_for(
        queries.size(), 4096,
        [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) match[i] = tree.nearest(queries[i]);
        },
        progress);
    return match;
}

double channel_distance(const Channel& a, size_t corner_a, const Channel& b, size_t corner_b) {
    const double* va = a.value(a.indices[corner_a]);
    const double* vb = b.value(b.indices[corner_b]);
    double sum = 0;
    for (int k = 0; k < std::min(a.dimension, b.dimension); ++k) sum += (va[k] - vb[k]) * (va[k] - vb[k]);
    return std::sqrt(sum);
}

bool same_topology(const Mesh& a, const Mesh& b) {
    return a.face_offsets == b.face_offsets && a.face_vertices == b.face_vertices;
}

// Items per chunk of the parallel maxima.
constexpr size_t kMaxGrain = size_t(1) << 15;

// The largest of value(i) over [0, count), in parallel (NaN never wins,
// as in a serial std::max from 0).
template <class Value>
double parallel_max(size_t count, Value value) {
    return parallel_reduce(
        count, kMaxGrain, 0.0,
        [&](size_t begin, size_t end) {
            double worst = 0;
            for (size_t i = begin; i < end; ++i) worst = std::max(worst, value(i));
            return worst;
        },
        [](double a, double b) { return std::max(a, b); });
}

MeshDifference compare_corners(const Mesh& reference, const Mesh& other) {
    MeshDifference d;
    d.topology_matches = true;
    const size_t uv_sets = std::min(uv_set_count(reference), uv_set_count(other));
    const size_t corners = reference.corner_count();
    d.max_position_error = parallel_max(corners, [&](size_t c) {
        const uint32_t v = reference.face_vertices[c];
        return length(reference.positions[v] - other.positions[v]);
    });
    for (size_t n = 0; n < uv_sets; ++n)
        d.max_uv_error = std::max(d.max_uv_error, parallel_max(corners, [&](size_t c) {
                                      return channel_distance(uv_set(reference, n), c, uv_set(other, n), c);
                                  }));
    if (reference.normal.present() && other.normal.present())
        d.max_normal_error =
            parallel_max(corners, [&](size_t c) { return channel_distance(reference.normal, c, other.normal, c); });
    return d;
}

// The largest, over corners of `other`, of the smallest difference between
// its `channel` value and those of the reference corners at its match.
double matched_channel_error(const PositionCorners& ref_groups, const Channel& ref_channel, const Mesh& other,
                             const PositionCorners& other_groups, const Channel& other_channel,
                             const std::vector<uint32_t>& match) {
    return parallel_max(other.corner_count(), [&](size_t c) {
        const uint32_t u = match[other_groups.unique_of_vertex[other.face_vertices[c]]];
        double best = HUGE_VAL;
        for (uint32_t k = ref_groups.begin[u]; k < ref_groups.begin[u + 1]; ++k)
            best = std::min(best, channel_distance(ref_channel, ref_groups.corners[k], other_channel, c));
        return best;
    });
}

// Progress in corners grouped and positions matched, both sides: the
// matched positions are at most the vertices, and finish() covers the rest.
MeshDifference compare_matched(const Mesh& reference, const Mesh& other, ProgressCounter& progress) {
    MeshDifference d;
    // Each side's grouping (a serial hash pass) on a thread of its own.
    PositionCorners ref, oth;
    parallel_for(2, 1, [&](size_t begin, size_t end) {
        for (size_t side = begin; side < end; ++side) (side == 0 ? ref : oth) = group_corners(side == 0 ? reference : other, progress);
    });
    if (ref.positions.empty() || oth.positions.empty()) {
        d.max_position_error = ref.positions.size() == oth.positions.size() ? 0 : HUGE_VAL;
        return d;
    }
    // The two directions at once: each builds its tree on one thread.
    std::vector<uint32_t> to_ref, to_other;
    parallel_for(2, 1, [&](size_t begin, size_t end) {
        for (size_t side = begin; side < end; ++side)
            (side == 0 ? to_ref : to_other) =
                side == 0 ? match_nearest(oth.positions, ref.positions, progress)
                          : match_nearest(ref.positions, oth.positions, progress);
    });
    d.max_position_error = std::max(
        parallel_max(to_ref.size(), [&](size_t i) { return length(oth.positions[i] - ref.positions[to_ref[i]]); }),
        parallel_max(to_other.size(), [&](size_t i) { return length(ref.positions[i] - oth.positions[to_other[i]]); }));
    for (size_t n = 0, sets = std::min(uv_set_count(reference), uv_set_count(other)); n < sets; ++n)
        d.max_uv_error = std::max(d.max_uv_error, matched_channel_error(ref, uv_set(reference, n), other, oth,
                                                                        uv_set(other, n), to_ref));
    if (reference.normal.present() && other.normal.present())
        d.max_normal_error = matched_channel_error(ref, reference.normal, other, oth, other.normal, to_ref);
    return d;
}

}  // namespace

MeshDifference compare_meshes(const Mesh& reference, const Mesh& other, const ProgressSink& sink) {
    const bool same = same_topology(reference, other);
    ProgressCounter progress(sink, same ? 1 : reference.corner_count() + other.corner_count() +
                                                  reference.vertex_count() + other.vertex_count());
    MeshDifference d = same ? compare_corners(reference, other) : compare_matched(reference, other, progress);
    progress.finish();
    if (reference.uv.present() != other.uv.present()) d.max_uv_error = HUGE_VAL;
    if (reference.normal.present() != other.normal.present()) d.max_normal_error = HUGE_VAL;
    return d;
}

}  // namespace meshtex
