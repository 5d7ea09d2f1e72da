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

#include <algorithm>
#include <cassert>
#include <cmath>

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

// Coordinates in units of 2^e, e the exponent of the largest |value| among
// them: exact (a power of two changes no digit), and at most 2 in size, so
// the squares and cross products of far or huge meshes (1e308) do not
// overflow and those of tiny ones (1e-300, denormals) do not underflow.
// Applied as two factors, since 2^-e alone overflows for denormal values.
class ExactScale {
public:
    explicit ExactScale(double largest) {
        exponent_ = largest > 0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
        first_ = std::ldexp(1.0, std::clamp(-exponent_, -1000, 1000));
        second_ = std::ldexp(1.0, -exponent_ - std::clamp(-exponent_, -1000, 1000));
    }
    Vec3 operator()(Vec3 p) const { return p * first_ * second_; }
    Vec2 operator()(Vec2 p) const { return p * first_ * second_; }
    // An area measured in scaled units, in the mesh's own: inf or 0 only
    // when the area itself is beyond double's range.
    double area(double scaled) const { return std::ldexp(scaled, 2 * exponent_); }

private:
    int exponent_ = 0;
    double first_ = 1, second_ = 1;
};

// |v| without underflow or overflow in the squares: computed in units of
// the power of two of its largest component (exact), like std::hypot.
static double exact_length(Vec3 v) {
    const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(largest > 0) || !std::isfinite(largest)) return largest;
    const int e = std::ilogb(largest);
    const Vec3 u{std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e)};
    return std::ldexp(std::sqrt(dot(u, u)), e);
}

// Newell's method: the vector area of a polygon is half the sum of the cross
// products of consecutive corners, taken relative to one corner so that
// far-from-origin meshes keep their precision: the first, or for a triangle
// the one between its two shortest sides, whose cross product loses least
// (a sliver whose short side is 1 and long ones 1e308 keeps its area). In
// `scale`'s units.
static double polygon_area(const Mesh& mesh, uint32_t begin, uint32_t end, const ExactScale& scale) {
    auto corner = [&](uint32_t c) { return scale(mesh.positions[mesh.face_vertices[c]]); };
    if (end - begin == 3) {
        const Vec3 p[3] = {corner(begin), corner(begin + 1), corner(begin + 2)};
        auto opposite = [&](int k) { const Vec3 d = p[(k + 1) % 3] - p[(k + 2) % 3]; return dot(d, d); };
        const int k = opposite(0) >= opposite(1) && opposite(0) >= opposite(2) ? 0 : opposite(1) >= opposite(2) ? 1 : 2;
        return 0.5 * exact_length(cross(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]));
    }
    const Vec3 origin = corner(begin);
    Vec3 sum;
    for (uint32_t c = begin + 1; c + 1 < end; ++c) sum = sum + cross(corner(c) - origin, corner(c + 1) - origin);
    return 0.5 * exact_length(sum);
}

// Shoelace formula over the face's UV corners, counter-clockwise positive,
// in `scale`'s units.
static double uv_signed_area(const Mesh& mesh, uint32_t begin, uint32_t end, const ExactScale& scale) {
    auto uv = [&](uint32_t c) {
        const double* p = mesh.uv.value(mesh.uv.indices[c]);
        return scale(Vec2{p[0], p[1]});
    };
    Vec2 origin = uv(begin);
    double sum = 0;
    for (uint32_t c = begin + 1; c + 1 < end; ++c) sum += cross2(uv(c) - origin, uv(c + 1) - origin);
    return 0.5 * sum;
}

struct FaceMeasures {
    double surface_area = 0, uv_area = 0;   // in the scales' units
    size_t degenerate = 0, repeated_vertex = 0, flipped_uv = 0, zero_area_uv = 0;
};

static void measure_faces(const Mesh& mesh, MeshStatistics& s) {
    auto squared_diagonal = [](Vec3 size) { return size.x * size.x + size.y * size.y + size.z * size.z; };
    const ExactScale scale(largest_coordinate(mesh.positions));
    const Vec3 size = s.bounds.empty() ? Vec3{} : scale(s.bounds.max) - scale(s.bounds.min);
    const double min_area = relative_area_epsilon * squared_diagonal(size);
    const bool has_uv = mesh.uv.present();
    const ExactScale uv_scale(std::max({std::abs(s.uv_min.x), std::abs(s.uv_min.y), std::abs(s.uv_max.x),
                                        std::abs(s.uv_max.y)}));
    const Vec2 uv_size = uv_scale(s.uv_max) - uv_scale(s.uv_min);
    const double min_uv_area = has_uv ? relative_area_epsilon * squared_diagonal({uv_size.x, uv_size.y, 0}) : 0;
    auto chunk = [&](size_t first, size_t last) {
        FaceMeasures m;
        for (size_t f = first; f < last; ++f) {
            uint32_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
            double area = polygon_area(mesh, begin, end, scale);
            m.surface_area += area;
            m.degenerate += area <= min_area;
            m.repeated_vertex += has_repeated_vertex(&mesh.face_vertices[begin], end - begin);
            if (!has_uv) continue;
            double uv_area = uv_signed_area(mesh, begin, end, uv_scale);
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
    s.surface_area = scale.area(m.surface_area), s.uv_area = uv_scale.area(m.uv_area);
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
