// Mesh statistics for meshtex-info and meshtex-check (see MeshStatistics in
// statistics.h). Topology comes from the edge table and two union-find passes;
// areas come from one deterministic parallel reduction over the faces.
//
// Choices the header leaves open:
// - bounds cover every position, isolated vertices included; uv_min/uv_max
//   cover the UV values that corners reference.
// - A face side whose two corners name the same vertex is no edge.
// - Fans are made of corners: two corners at a vertex are in one fan when
//   they are joined through a chain of manifold edges (used by exactly two
//   sides) around that vertex, whatever the faces' orientation.
// - Boundary loops are followed through fans: a boundary chain continues at a
//   vertex only into the boundary edge of the same fan. So a vertex with more
//   than two boundary edges splits them by fan: a bow tie has two loops, not
//   one figure eight. Fans are not joined across a non-manifold edge, so each
//   sheet hanging on such an edge contributes its own (open) chain, counted
//   as one loop: three triangles on one edge have three.
// - A face is degenerate when its area is at most 1e-12 times the squared
//   bounding-box diagonal; a UV face has zero area when its |signed area| is
//   at most 1e-12 times the squared UV-range diagonal.
// - A UV face is flipped when its signed area is negative (clockwise), since
//   UVs follow OBJ's counter-clockwise face winding: a correctly mapped face
//   is counter-clockwise in UV space, and a negative one shows its texture
//   mirrored. Zero-area UV faces are never flipped.
#include <meshtex/disjoint_sets.h>
#include <meshtex/edge_map.h>
#include <meshtex/statistics.h>

#include <cassert>

namespace meshtex {

static constexpr double relative_area_epsilon = 1e-12;
static constexpr uint32_t none = UINT32_MAX;

static void count_face_sizes(const Mesh& mesh, MeshStatistics& s) {
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t n = mesh.face_size(f);
        s.triangles += n == 3;
        s.quads += n == 4;
        s.polygons += n > 4;
    }
}

// Isolated vertices, connected components and the Euler characteristic;
// needs s.edges.
static void count_components(const Mesh& mesh, MeshStatistics& s) {
    std::vector<uint8_t> referenced(mesh.vertex_count(), 0);
    DisjointSets sets(mesh.vertex_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t begin = mesh.face_begin(f), first = mesh.face_vertices[begin];
        for (uint32_t c = begin; c < mesh.face_offsets[f + 1]; ++c) {
            referenced[mesh.face_vertices[c]] = 1;
            sets.join(first, mesh.face_vertices[c]);
        }
    }
    size_t used = 0;
    for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
        used += referenced[v];
        s.components += referenced[v] && sets.find(v) == v;
    }
    s.isolated_vertices = mesh.vertex_count() - used;
    s.euler_characteristic = (long long)used - (long long)s.edges + (long long)mesh.face_count();
}

// Joins the corners at each end of a manifold edge's two sides.
static void join_fans_across(const Mesh& mesh, EdgeSide a, EdgeSide b, DisjointSets& fans) {
    uint32_t a0 = a.corner, a1 = side_end_corner(mesh, a);
    uint32_t b0 = b.corner, b1 = side_end_corner(mesh, b);
    if (mesh.face_vertices[a0] == mesh.face_vertices[b0]) {
        fans.join(a0, b0), fans.join(a1, b1);
    } else {
        fans.join(a0, b1), fans.join(a1, b0);
    }
}

// A vertex is non-manifold when it lies on a non-manifold edge (flagged on
// entry) or its corners fall into more than one fan.
static size_t count_non_manifold_vertices(const Mesh& mesh, std::vector<uint8_t> non_manifold,
                                          DisjointSets& fans) {
    std::vector<uint32_t> first_fan(mesh.vertex_count(), none);
    for (uint32_t c = 0; c < mesh.corner_count(); ++c) {
        uint32_t v = mesh.face_vertices[c], fan = fans.find(c);
        if (first_fan[v] == none) first_fan[v] = fan;
        else if (first_fan[v] != fan) non_manifold[v] = 1;
    }
    return size_t(std::count(non_manifold.begin(), non_manifold.end(), 1));
}

// Joins each boundary side's two corners, so a loop's fans become one set,
// and counts the sets. Consumes the fans.
static size_t count_boundary_loops(const Mesh& mesh, const EdgeMap& map, DisjointSets& fans) {
    std::vector<uint32_t> boundary_corners;
    for (size_t e = 0; e < map.edge_count(); ++e) {
        if (map.use_count(e) != 1) continue;
        EdgeSide side = map.sides[map.side_offsets[e]];
        fans.join(side.corner, side_end_corner(mesh, side));
        boundary_corners.push_back(side.corner);
    }
    for (uint32_t& c : boundary_corners) c = fans.find(c);
    std::sort(boundary_corners.begin(), boundary_corners.end());
    return size_t(std::unique(boundary_corners.begin(), boundary_corners.end()) - boundary_corners.begin());
}

static void analyse_edges(const Mesh& mesh, MeshStatistics& s) {
    EdgeMap map = build_edge_map(mesh);
    s.edges = map.edge_count();
    DisjointSets fans(mesh.corner_count());
    std::vector<uint8_t> on_non_manifold_edge(mesh.vertex_count(), 0);
    for (size_t e = 0; e < map.edge_count(); ++e) {
        uint32_t uses = map.use_count(e);
        if (uses == 1) {
            ++s.boundary_edges;
        } else if (uses == 2) {
            join_fans_across(mesh, map.sides[map.side_offsets[e]], map.sides[map.side_offsets[e] + 1], fans);
        } else {
            ++s.non_manifold_edges;
            on_non_manifold_edge[map.edges[e].v0] = on_non_manifold_edge[map.edges[e].v1] = 1;
        }
    }
    s.non_manifold_vertices = count_non_manifold_vertices(mesh, std::move(on_non_manifold_edge), fans);
    s.boundary_loops = count_boundary_loops(mesh, map, fans);
    s.manifold = s.non_manifold_edges == 0 && s.non_manifold_vertices == 0;
}

// chi = 2C - 2g - b. A non-orientable manifold gives a half-integer (a
// Moebius strip has genus 0.5).
static double genus(const MeshStatistics& s) {
    if (!s.manifold) return 0;
    return double(2 * (long long)s.components - (long long)s.boundary_loops - s.euler_characteristic) / 2;
}

static void find_uv_range(const Mesh& mesh, MeshStatistics& s) {
    for (uint32_t index : mesh.uv.indices) {
        const double* uv = mesh.uv.value(index);
        s.uv_min = {std::min(s.uv_min.x, uv[0]), std::min(s.uv_min.y, uv[1])};
        s.uv_max = {std::max(s.uv_max.x, uv[0]), std::max(s.uv_max.y, uv[1])};
    }
}

static bool has_repeated_vertex(const uint32_t* vertices, uint32_t n) {
    if (n <= 16) {
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = i + 1; j < n; ++j)
                if (vertices[i] == vertices[j]) return true;
        return false;
    }
    std::vector<uint32_t> sorted(vertices, vertices + n);
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Newell's method: the vector area of a polygon is half the sum of the cross
// products of consecutive corners, taken relative to the first corner so that
// far-from-origin meshes keep their precision.
static double polygon_area(const Mesh& mesh, uint32_t begin, uint32_t end) {
    Vec3 origin = mesh.positions[mesh.face_vertices[begin]], sum;
    for (uint32_t c = begin + 1; c + 1 < end; ++c)
        sum = sum + cross(mesh.positions[mesh.face_vertices[c]] - origin,
                          mesh.positions[mesh.face_vertices[c + 1]] - origin);
    return 0.5 * length(sum);
}

// Shoelace formula over the face's UV corners, counter-clockwise positive.
static double uv_signed_area(const Mesh& mesh, uint32_t begin, uint32_t end) {
    auto uv = [&](uint32_t c) {
        const double* p = mesh.uv.value(mesh.uv.indices[c]);
        return Vec2{p[0], p[1]};
    };
    Vec2 origin = uv(begin);
    double sum = 0;
    for (uint32_t c = begin + 1; c + 1 < end; ++c) sum += cross2(uv(c) - origin, uv(c + 1) - origin);
    return 0.5 * sum;
}

struct FaceMeasures {
    double surface_area = 0, uv_area = 0;
    size_t degenerate = 0, repeated_vertex = 0, flipped_uv = 0, zero_area_uv = 0;
};

static void measure_faces(const Mesh& mesh, MeshStatistics& s) {
    auto squared_diagonal = [](double dx, double dy, double dz) { return dx * dx + dy * dy + dz * dz; };
    Vec3 size = s.bounds.empty() ? Vec3{} : s.bounds.size();
    double min_area = relative_area_epsilon * squared_diagonal(size.x, size.y, size.z);
    bool has_uv = mesh.uv.present();
    double min_uv_area = has_uv ? relative_area_epsilon * squared_diagonal(s.uv_max.x - s.uv_min.x,
                                                                           s.uv_max.y - s.uv_min.y, 0)
                                : 0;
    auto chunk = [&](size_t first, size_t last) {
        FaceMeasures m;
        for (size_t f = first; f < last; ++f) {
            uint32_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
            double area = polygon_area(mesh, begin, end);
            m.surface_area += area;
            m.degenerate += area <= min_area;
            m.repeated_vertex += has_repeated_vertex(&mesh.face_vertices[begin], end - begin);
            if (!has_uv) continue;
            double uv_area = uv_signed_area(mesh, begin, end);
            m.uv_area += std::abs(uv_area);
            bool zero = std::abs(uv_area) <= min_uv_area;
            m.zero_area_uv += zero;
            m.flipped_uv += !zero && uv_area < 0;
        }
        return m;
    };
    auto combine = [](FaceMeasures a, const FaceMeasures& b) {
        a.surface_area += b.surface_area, a.uv_area += b.uv_area;
        a.degenerate += b.degenerate, a.repeated_vertex += b.repeated_vertex;
        a.flipped_uv += b.flipped_uv, a.zero_area_uv += b.zero_area_uv;
        return a;
    };
    FaceMeasures m = parallel_reduce(mesh.face_count(), 1 << 14, FaceMeasures{}, chunk, combine);
    s.surface_area = m.surface_area, s.uv_area = m.uv_area;
    s.degenerate_faces = m.degenerate, s.repeated_vertex_faces = m.repeated_vertex;
    s.flipped_uv_faces = m.flipped_uv, s.zero_area_uv_faces = m.zero_area_uv;
}

// An absent channel (no corner indices) has no values, whatever its array holds.
static size_t value_count(const Channel& channel) { return channel.present() ? channel.value_count() : 0; }

MeshStatistics compute_statistics(const Mesh& mesh) {
    assert(find_mesh_defect(mesh).empty());
    MeshStatistics s;
    s.vertices = mesh.vertex_count();
    s.faces = mesh.face_count();
    s.corners = mesh.corner_count();
    s.uv_values = value_count(mesh.uv);
    s.normal_values = value_count(mesh.normal);
    s.tangent_values = value_count(mesh.tangent);
    s.creases = mesh.creases.size();
    s.vertex_corners = mesh.corners.size();
    s.bounds = bounding_box(mesh.positions);
    count_face_sizes(mesh, s);
    analyse_edges(mesh, s);
    count_components(mesh, s);
    s.genus = genus(s);
    find_uv_range(mesh, s);
    measure_faces(mesh, s);
    return s;
}

}  // namespace meshtex
