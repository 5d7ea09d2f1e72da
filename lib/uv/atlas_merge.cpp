// Chart merging after the first flattening (atlas_internal.h), after
// xatlas' MergeCharts (jpcy/xatlas): neighbouring charts are joined when the
// joined chart is a disk and still flattens within the merge stretch bound
// (and fills enough of its convex hull, atlas.cpp).
// Region growing alone stops at its normal cone and leaves small charts
// between big ones; each of those costs a seam, gutter texels and a
// normal-map discontinuity.
//
// Rounds: every round lists the pairs of neighbouring charts with the cost
// of joining them, takes pairs best-first as long as neither chart is taken
// yet, flattens the joined charts (in parallel: each depends on its pair
// only) and keeps those that pass. A pair that failed is not tried again
// while both charts stand. The choice of pairs is sequential on rounded keys
// with first-face tie-breaks, so the thread count changes nothing.
#include "atlas_internal.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace meshtex::uv {

namespace {

// The cost of joining: the joined chart's normal spread (1 - |area-weighted
// mean normal|: 0 when flat) plus this weight times the part of the smaller
// chart's boundary that stays boundary. A small chart enclosed by a big one
// comes first, as does a flat pair along a long seam (xatlas weighs normal
// deviation and boundary length alike).
constexpr double kOpenBoundaryWeight = 0.5;

// Pairs beyond these bounds are not tried. Both keep the packing tight
// (measured on bunny, spot, kitten and teapot, docs/uv-mapping.md, "Stretch
// and chart merging"): merged up to the stretch bound alone, bunny's 92
// charts became 6 and its utilisation fell from 58 % to 52 %. A spread of
// 0.25 is that of a spherical cap of half-angle 60 degrees, the
// segmentation's default cone. They also bound the size of the solves.
constexpr double kMaxMergedSpread = 0.25;
constexpr double kMaxMergedShare = 0.2;   // of the surface's area

struct Node {
    AtlasChart chart;
    Vec3 normal_sum;   // area-weighted
    double area = 0;
    bool alive = true;
};

Node make_node(const AtlasSurface& s, AtlasChart chart) {
    Node node{std::move(chart), {}, 0, true};
    for (uint32_t f : node.chart.faces) node.normal_sum = node.normal_sum + s.normal[f] * s.area[f], node.area += s.area[f];
    return node;
}

double side_length(const AtlasSurface& s, uint32_t face, uint32_t k) {
    const Mesh& mesh = *s.mesh;
    const uint32_t begin = mesh.face_begin(face), n = mesh.face_size(face);
    return length(s.positions[mesh.face_vertices[begin + (k + 1) % n]] - s.positions[mesh.face_vertices[begin + k]]);
}

struct Boundaries {
    std::vector<double> perimeter;                      // per node
    std::map<std::pair<uint32_t, uint32_t>, double> seam;   // (lower node, higher node): shared length
};

Boundaries boundaries(const AtlasSurface& s, const std::vector<Node>& nodes, const std::vector<uint32_t>& owner) {
    const Mesh& mesh = *s.mesh;
    Boundaries b{std::vector<double>(nodes.size(), 0), {}};
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        if (!nodes[i].alive) continue;
        for (uint32_t f : nodes[i].chart.faces)
            for (uint32_t k = 0, n = mesh.face_size(f); k < n; ++k) {
                const uint32_t g = s.across[mesh.face_begin(f) + k];
                const uint32_t other = g == kNoFace ? kNoFace : owner[g];
                if (other == i) continue;
                const double l = side_length(s, f, k);
                b.perimeter[i] += l;
                if (other != kNoFace && i < other) b.seam[{i, other}] += l;
            }
    }
    return b;
}

struct Candidate {
    int64_t key;
    uint32_t first_a, first_b;   // the charts' first faces: the tie-break
    uint32_t a, b;
};

std::vector<Candidate> candidates(const std::vector<Node>& nodes, const Boundaries& b,
                                  const std::set<std::pair<uint32_t, uint32_t>>& failed, double total_area) {
    std::vector<Candidate> list;
    for (const auto& [pair, seam] : b.seam) {
        if (failed.count(pair)) continue;
        const Node &a = nodes[pair.first], &c = nodes[pair.second];
        const double spread = 1 - length(a.normal_sum + c.normal_sum) / (a.area + c.area);
        if (decision_key(spread) > decision_key(kMaxMergedSpread)) continue;
        if (decision_key(a.area + c.area, total_area) > decision_key(kMaxMergedShare)) continue;
        const double smaller = std::min(b.perimeter[pair.first], b.perimeter[pair.second]);
        const double open = smaller > 0 ? 1 - std::min(1.0, seam / smaller) : 0;
        list.push_back({decision_key(spread + kOpenBoundaryWeight * open), a.chart.faces[0], c.chart.faces[0],
                        pair.first, pair.second});
    }
    std::sort(list.begin(), list.end(), [](const Candidate& x, const Candidate& y) {
        return std::tie(x.key, x.first_a, x.first_b) < std::tie(y.key, y.first_a, y.first_b);
    });
    return list;
}

AtlasChart joined(const AtlasChart& a, const AtlasChart& b) {
    AtlasChart chart;
    std::merge(a.faces.begin(), a.faces.end(), b.faces.begin(), b.faces.end(), std::back_inserter(chart.faces));
    return chart;
}

}  // namespace

std::vector<AtlasChart> merge_charts(const AtlasSurface& s, std::vector<AtlasChart> charts,
                                     const std::function<std::optional<AtlasChart>(AtlasChart)>& flatten,
                                     size_t& merges) {
    std::vector<Node> nodes;
    std::vector<uint32_t> owner(s.mesh->face_count(), kNoFace);
    for (AtlasChart& chart : charts) {
        for (uint32_t f : chart.faces) owner[f] = uint32_t(nodes.size());
        nodes.push_back(make_node(s, std::move(chart)));
    }
    std::set<std::pair<uint32_t, uint32_t>> failed;   // node pairs; a merged chart is a new node
    double total_area = 0;
    for (const Node& node : nodes) total_area += node.area;
    for (;;) {
        const Boundaries b = boundaries(s, nodes, owner);
        std::vector<bool> taken(nodes.size(), false);
        std::vector<Candidate> batch;
        std::vector<AtlasChart> tries;
        for (const Candidate& c : candidates(nodes, b, failed, total_area)) {
            if (taken[c.a] || taken[c.b]) continue;
            AtlasChart chart = joined(nodes[c.a].chart, nodes[c.b].chart);
            if (!is_disk(make_chart_mesh(s, chart))) {
                failed.insert({c.a, c.b});
                continue;
            }
            taken[c.a] = taken[c.b] = true;
            batch.push_back(c);
            tries.push_back(std::move(chart));
        }
        if (batch.empty()) break;
        std::vector<std::optional<AtlasChart>> result(batch.size());
        parallel_for(batch.size(), 1, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) result[i] = flatten(std::move(tries[i]));
        });
        for (size_t i = 0; i < batch.size(); ++i) {
            if (!result[i]) {
                failed.insert({batch[i].a, batch[i].b});
                continue;
            }
            nodes[batch[i].a].alive = nodes[batch[i].b].alive = false;
            for (uint32_t f : result[i]->faces) owner[f] = uint32_t(nodes.size());
            nodes.push_back(make_node(s, std::move(*result[i])));
            ++merges;
        }
    }
    std::vector<AtlasChart> merged;
    for (Node& node : nodes)
        if (node.alive) merged.push_back(std::move(node.chart));
    std::sort(merged.begin(), merged.end(), [](const AtlasChart& a, const AtlasChart& b) { return a.faces[0] < b.faces[0]; });
    return merged;
}

}  // namespace meshtex::uv
