// The MESH_* rules on a mesh that was read: degenerate and duplicate faces,
// edges and vertices that are not manifold, orientation, boundaries,
// isolated vertices and tiny components. One edge map serves every edge
// rule; everything else is a pass over faces or vertices.
#include "mesh_rules.h"

#include <meshtex/disjoint_sets.h>
#include <meshtex/edge_map.h>

#include <algorithm>
#include <utility>

namespace meshtex::check {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Newell's vector area of a face (twice its area, for a planar polygon),
// relative to its first corner so that faces far from the origin keep
// their digits.
Vec3 face_area_vector(const Mesh& mesh, size_t f) {
    Vec3 n{};
    const uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
    const Vec3 origin = mesh.positions[mesh.face_vertices[begin]];
    for (uint32_t k = 1; k + 1 < size; ++k) {
        const Vec3 a = mesh.positions[mesh.face_vertices[begin + k]] - origin;
        const Vec3 b = mesh.positions[mesh.face_vertices[begin + k + 1]] - origin;
        n = n + cross(a, b);
    }
    return n;
}

void degenerate_faces(const MeshContext& m, FindingSink& sink) {
    const int rule = sink.rule("MESH_DEGENERATE_FACE");
    for (uint32_t f = 0; f < m.mesh.face_count(); ++f)
        if (m.face_area[f] <= m.degenerate_area) sink.add(rule, Pointer::face(f), fmt::arg("face", f));
}

// Faces over the same vertex set: keyed by a hash of their sorted vertices,
// dealt into shards by the hash's top bits (equal keys share a shard), and
// each shard sorted and compared exactly within runs of equal hashes, the
// shards in parallel. Chunks and shards are fixed, and the pairs found are
// sorted at the end, so the findings do not depend on the thread count.
constexpr int kShardBits = 8;
constexpr size_t kShards = size_t(1) << kShardBits;
constexpr size_t kFaceGrain = size_t(1) << 14;

using Keyed = std::pair<uint64_t, uint32_t>;   // (hash, face)

void sorted_vertices(const Mesh& mesh, uint32_t f, std::vector<uint32_t>& out) {
    out.assign(mesh.face_vertices.begin() + mesh.face_begin(f), mesh.face_vertices.begin() + mesh.face_offsets[f + 1]);
    std::sort(out.begin(), out.end());
}

// Every face keyed, grouped by shard (shard k is [begin[k], begin[k + 1]),
// in face order): each chunk of faces counts its faces per shard, so that
// it writes its own stretch of every shard.
std::vector<Keyed> faces_by_shard(const Mesh& mesh, std::vector<size_t>& begin) {
    const size_t faces = mesh.face_count(), chunks = (faces + kFaceGrain - 1) / kFaceGrain;
    std::vector<uint64_t> hash(faces);
    std::vector<size_t> counts(chunks * kShards, 0);   // per chunk and shard: then where they go
    parallel_for(faces, kFaceGrain, [&](size_t first, size_t last) {
        std::vector<uint32_t> sorted;
        size_t* count = counts.data() + first / kFaceGrain * kShards;
        for (size_t f = first; f < last; ++f) {
            sorted_vertices(mesh, uint32_t(f), sorted);
            uint64_t h = 1469598103934665603ull;   // FNV-1a over the sorted indices
            for (uint32_t v : sorted) h = (h ^ v) * 1099511628211ull;
            hash[f] = h;
            ++count[h >> (64 - kShardBits)];
        }
    });
    begin.assign(kShards + 1, 0);
    size_t total = 0;
    for (size_t k = 0; k < kShards; ++k) {
        begin[k] = total;
        for (size_t chunk = 0; chunk < chunks; ++chunk) total += std::exchange(counts[chunk * kShards + k], total);
    }
    begin[kShards] = total;
    std::vector<Keyed> keyed(faces);
    parallel_for(faces, kFaceGrain, [&](size_t first, size_t last) {
        size_t* next = counts.data() + first / kFaceGrain * kShards;
        for (size_t f = first; f < last; ++f) keyed[next[hash[f] >> (64 - kShardBits)]++] = {hash[f], uint32_t(f)};
    });
    return keyed;
}

// Sorts one shard and appends its (face, first face like it) pairs.
void shard_duplicates(const Mesh& mesh, Keyed* first, Keyed* last, std::vector<std::pair<uint32_t, uint32_t>>& out) {
    std::sort(first, last);   // the pairs are distinct (faces are), so their order is unique
    std::vector<uint32_t> vs, ws;
    for (Keyed* i = first; i < last;) {
        Keyed* j = i + 1;
        while (j < last && j->first == i->first) ++j;
        for (Keyed* a = i + 1; a < j; ++a) {
            sorted_vertices(mesh, a->second, vs);
            for (Keyed* b = i; b < a; ++b) {
                sorted_vertices(mesh, b->second, ws);
                if (vs == ws) {
                    out.push_back({a->second, b->second});
                    break;
                }
            }
        }
        i = j;
    }
}

void duplicate_faces(const Mesh& mesh, FindingSink& sink) {
    const int rule = sink.rule("MESH_DUPLICATE_FACE");
    if (!sink.enabled(rule)) return;
    std::vector<size_t> begin;
    std::vector<Keyed> keyed = faces_by_shard(mesh, begin);
    std::vector<std::vector<std::pair<uint32_t, uint32_t>>> found(kShards);
    parallel_for(kShards, 1, [&](size_t first, size_t last) {
        for (size_t k = first; k < last; ++k)
            shard_duplicates(mesh, keyed.data() + begin[k], keyed.data() + begin[k + 1], found[k]);
    });
    std::vector<std::pair<uint32_t, uint32_t>> duplicates;   // (face, first face like it)
    for (const auto& part : found) duplicates.insert(duplicates.end(), part.begin(), part.end());
    std::sort(duplicates.begin(), duplicates.end());
    for (auto [face, first] : duplicates) sink.add(rule, Pointer::face(face), fmt::arg("face", face), fmt::arg("first", first));
}

// The vertex a side starts at.
uint32_t side_start(const Mesh& mesh, EdgeSide side) { return mesh.face_vertices[side.corner]; }
uint32_t side_index(const Mesh& mesh, EdgeSide side) { return side.corner - mesh.face_begin(side.face); }

// Joins the corners at each end of a manifold edge across it: the corner of
// one side and the corner of the other at the same vertex.
void join_fans(const Mesh& mesh, EdgeSide a, EdgeSide b, DisjointSets& fans) {
    const uint32_t a0 = a.corner, a1 = side_end_corner(mesh, a);
    const uint32_t b0 = b.corner, b1 = side_end_corner(mesh, b);
    if (mesh.face_vertices[a0] == mesh.face_vertices[b1]) fans.join(a0, b1), fans.join(a1, b0);
    else fans.join(a0, b0), fans.join(a1, b1);
}

void edge_rules(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int non_manifold = sink.rule("MESH_NON_MANIFOLD_EDGE"), orientation = sink.rule("MESH_INCONSISTENT_ORIENTATION");
    const int boundary = sink.rule("MESH_BOUNDARY_EDGE"), bow_tie = sink.rule("MESH_NON_MANIFOLD_VERTEX");
    const EdgeMap& map = m.edges;
    DisjointSets fans(mesh.corner_count());
    for (size_t e = 0; e < map.edge_count(); ++e) {
        const EdgeSide* sides = map.sides.data() + map.side_offsets[e];
        const Edge edge = map.edges[e];
        const uint32_t uses = map.use_count(e);
        const auto where = [&](EdgeSide s) { return Pointer::edge(s.face, side_index(mesh, s)); };
        if (uses == 1 && m.settings.thresholds.closed) {
            sink.add(boundary, where(sides[0]), fmt::arg("v0", edge.v0), fmt::arg("v1", edge.v1));
        } else if (uses == 2) {
            join_fans(mesh, sides[0], sides[1], fans);
            if (side_start(mesh, sides[0]) == side_start(mesh, sides[1]))
                sink.add(orientation, where(sides[1]), fmt::arg("first", sides[0].face),
                         fmt::arg("face", sides[1].face), fmt::arg("v0", edge.v0), fmt::arg("v1", edge.v1));
        } else if (uses > 2) {
            sink.add(non_manifold, where(sides[0]), fmt::arg("v0", edge.v0), fmt::arg("v1", edge.v1),
                     fmt::arg("faces", uses));
        }
    }
    if (!sink.enabled(bow_tie)) return;
    // A vertex is a bow tie when its corners fall into more than one fan.
    std::vector<uint32_t> first_fan(mesh.vertex_count(), kNone);
    std::vector<std::pair<uint32_t, uint32_t>> extra;   // (vertex, fan) beyond the first
    for (uint32_t c = 0; c < mesh.corner_count(); ++c) {
        const uint32_t v = mesh.face_vertices[c], fan = fans.find(c);
        if (first_fan[v] == kNone) first_fan[v] = fan;
        else if (first_fan[v] != fan) extra.push_back({v, fan});
    }
    std::sort(extra.begin(), extra.end());
    extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
    for (size_t i = 0; i < extra.size();) {
        size_t j = i;
        while (j < extra.size() && extra[j].first == extra[i].first) ++j;
        sink.add(bow_tie, Pointer::vertex(extra[i].first), fmt::arg("vertex", extra[i].first),
                 fmt::arg("fans", j - i + 1));
        i = j;
    }
}

void isolated_vertices(const Mesh& mesh, FindingSink& sink) {
    const int rule = sink.rule("MESH_ISOLATED_VERTEX");
    std::vector<uint8_t> used(mesh.vertex_count(), 0);
    for (uint32_t v : mesh.face_vertices) used[v] = 1;
    for (uint32_t v = 0; v < mesh.vertex_count(); ++v)
        if (!used[v]) sink.add(rule, Pointer::vertex(v), fmt::arg("vertex", v));
}

// Components joined through shared vertices; each one's area against the
// whole surface.
void tiny_components(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int rule = sink.rule("MESH_TINY_COMPONENT");
    if (!sink.enabled(rule) || !(m.total_area > 0)) return;
    DisjointSets sets(mesh.vertex_count());
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t c = mesh.face_begin(f) + 1; c < mesh.face_offsets[f + 1]; ++c)
            sets.join(mesh.face_vertices[mesh.face_begin(f)], mesh.face_vertices[c]);
    struct Component {
        double area = 0;
        uint32_t faces = 0, first_face = kNone;
    };
    std::vector<uint32_t> index(mesh.vertex_count(), kNone);
    std::vector<Component> components;
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t root = sets.find(mesh.face_vertices[mesh.face_begin(f)]);
        if (index[root] == kNone) index[root] = uint32_t(components.size()), components.push_back({0, 0, f});
        Component& c = components[index[root]];
        c.area += m.face_area[f], ++c.faces;
    }
    if (components.size() < 2) return;
    for (const Component& c : components) {
        const double fraction = c.area / m.total_area;
        if (fraction < m.settings.thresholds.tiny_component)
            sink.add(rule, Pointer::face(c.first_face), fmt::arg("faces", c.faces), fmt::arg("face", c.first_face),
                     fmt::arg("fraction", fraction));
    }
}

// Signed UV area of a face, relative to its first corner.
double signed_uv_area(const Mesh& mesh, uint32_t f) {
    auto uv_at = [&](uint32_t c) {
        const double* uv = mesh.uv.value(mesh.uv.indices[c]);
        return Vec2{uv[0], uv[1]};
    };
    const uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
    const Vec2 o = uv_at(begin);
    double twice = 0;
    for (uint32_t k = 1; k + 1 < size; ++k) twice += cross2(uv_at(begin + k) - o, uv_at(begin + k + 1) - o);
    return 0.5 * twice;
}

}  // namespace

MeshContext::MeshContext(const Mesh& mesh_, const Settings& settings_) : mesh(mesh_), settings(settings_) {
    const size_t faces = mesh.face_count();
    face_area.resize(faces);
    face_normal.resize(faces);
    if (mesh.uv.present()) uv_area.resize(faces);
    parallel_for(faces, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const Vec3 n = face_area_vector(mesh, f);
            const double twice = length(n);
            face_area[f] = 0.5 * twice;
            face_normal[f] = twice > 0 ? n * (1 / twice) : Vec3{};
            if (!uv_area.empty()) uv_area[f] = signed_uv_area(mesh, uint32_t(f));
        }
    });
    for (double a : face_area) total_area += a;   // in face order, as the rules always summed it
    const double diagonal = length(bounding_box(mesh.positions).size());
    degenerate_area = 1e-12 * diagonal * diagonal;
    edges = build_edge_map(mesh);
}

const uv::Charts& MeshContext::charts() const {
    std::call_once(charts_once_, [&] { charts_ = uv::find_charts(mesh, edges); });
    return *charts_;
}

void check_topology(const MeshContext& m, FindingSink& sink) {
    degenerate_faces(m, sink);
    duplicate_faces(m.mesh, sink);
    edge_rules(m, sink);
    isolated_vertices(m.mesh, sink);
    tiny_components(m, sink);
}

}  // namespace meshtex::check
