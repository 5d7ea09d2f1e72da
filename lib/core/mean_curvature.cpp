// Signed mean curvature per vertex (curvature.h): the cotangent
// Laplace-Beltrami operator with mixed Voronoi areas of Meyer, Desbrun,
// Schroeder and Barr, "Discrete Differential-Geometry Operators for
// Triangulated 2-Manifolds" (VisMath 2002/2003), section 3.3 (equation 8, the
// mean curvature normal K) and section 3.4 (figure 4, the mixed area).
//
// The faces are computed in parallel into one record per triangle corner;
// the records are then summed into their vertices in corner order on one
// thread, so no sum depends on how the faces were split between threads.
#include <meshtex/curvature.h>
#include <meshtex/edge_map.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex {

namespace {

// One triangle corner's share of its vertex's sums.
struct CornerShare {
    Vec3 laplacian;    // sum over the corner's two edges of cot(opposite angle) (p_v - p_other)
    double area = 0;   // the corner's part of the vertex's mixed area
};

}  // namespace

// A triangle is degenerate when twice its area is at most this times its
// longest edge squared: its smallest angle is then below about 1e-12 radians
// and its cotangents are dominated by rounding.
static constexpr double degenerate_ratio = 1e-12;
static constexpr size_t grain = 4096;

// The three corner shares of triangle p[0..2] (in scaled units) and its
// vector area (twice its area along its normal); all zero when degenerate.
static Vec3 triangle_shares(const Vec3 p[3], CornerShare share[3]) {
    // edge[i] is the edge opposite corner i, running from i+1 to i+2.
    const Vec3 edge[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
    const double squared[3] = {dot(edge[0], edge[0]), dot(edge[1], edge[1]), dot(edge[2], edge[2])};
    const Vec3 normal = cross(edge[2], p[2] - p[0]);
    const double twice_area = length(normal);
    if (!(twice_area > degenerate_ratio * std::max({squared[0], squared[1], squared[2]}))) {
        for (int i = 0; i < 3; ++i) share[i] = {};
        return {};
    }
    // cot of the angle at corner i: dot / |cross| of the two edges leaving it.
    double cot[3];
    for (int i = 0; i < 3; ++i) cot[i] = -dot(edge[(i + 1) % 3], edge[(i + 2) % 3]) / twice_area;
    const bool obtuse = cot[0] < 0 || cot[1] < 0 || cot[2] < 0;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        // edge[k] runs from i to j, edge[j] from k to i.
        share[i].laplacian = edge[j] * cot[j] - edge[k] * cot[k];
        if (!obtuse)   // the Voronoi region of corner i inside the triangle
            share[i].area = (squared[j] * cot[j] + squared[k] * cot[k]) / 8;
        else           // Meyer's figure 4: half the area at the obtuse corner, a quarter at the others
            share[i].area = twice_area / (cot[i] < 0 ? 4 : 8);
    }
    return normal;
}

// `mesh` with its polygons fanned into triangles as triangulate() does;
// channels, creases and materials left out.
static Mesh triangle_mesh(const Mesh& mesh) {
    Mesh triangles;
    triangles.positions = mesh.positions;
    triangles.face_offsets = mesh.face_offsets;
    triangles.face_vertices = mesh.face_vertices;
    triangulate(triangles);
    return triangles;
}

// Per vertex: the summed Laplacian term, mixed area and vector area; per
// triangle whether it has area (is not degenerate).
struct VertexSums {
    std::vector<Vec3> laplacian, normal;
    std::vector<double> area;
    std::vector<uint8_t> face_has_area;
};

static VertexSums sum_at_vertices(const Mesh& triangles, double scale) {
    const std::vector<Vec3>& positions = triangles.positions;
    const size_t face_count = triangles.face_count();
    std::vector<CornerShare> shares(3 * face_count);
    std::vector<Vec3> face_normal(face_count);
    parallel_for(face_count, grain, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const uint32_t* v = &triangles.face_vertices[3 * f];
            const Vec3 p[3] = {positions[v[0]] * scale, positions[v[1]] * scale, positions[v[2]] * scale};
            face_normal[f] = triangle_shares(p, &shares[3 * f]);
        }
    });
    VertexSums sums{std::vector<Vec3>(positions.size()), std::vector<Vec3>(positions.size()),
                    std::vector<double>(positions.size(), 0.0), std::vector<uint8_t>(face_count)};
    for (size_t f = 0; f < face_count; ++f) sums.face_has_area[f] = face_normal[f] != Vec3{};
    for (size_t c = 0; c < shares.size(); ++c) {
        const uint32_t v = triangles.face_vertices[c];
        sums.laplacian[v] = sums.laplacian[v] + shares[c].laplacian;
        sums.area[v] += shares[c].area;
        sums.normal[v] = sums.normal[v] + face_normal[c / 3];
    }
    return sums;
}

// Vertices on an edge that exactly one triangle with area uses. Degenerate
// triangles are left out here too, so a zero-area sliver hung on an edge
// makes no boundary of the surface it touches.
static std::vector<uint8_t> boundary_vertices(const EdgeMap& edges, const std::vector<uint8_t>& face_has_area,
                                              size_t vertex_count) {
    std::vector<uint8_t> boundary(vertex_count, 0);
    for (size_t e = 0; e < edges.edge_count(); ++e) {
        uint32_t uses = 0;
        for (uint32_t s = edges.side_offsets[e]; s < edges.side_offsets[e + 1]; ++s)
            uses += face_has_area[edges.sides[s].face];
        if (uses == 1) boundary[edges.edges[e].v0] = boundary[edges.edges[e].v1] = 1;
    }
    return boundary;
}

// Gives every vertex without a value of its own (has_value 0) the mean of
// its edge neighbours' values that have one, weighted by their mixed areas,
// or 0 when no neighbour has one. Edges in sorted order: deterministic.
static void fill_from_neighbours(const EdgeMap& edges, const std::vector<uint8_t>& has_value,
                                 const std::vector<double>& area, std::vector<double>& h) {
    std::vector<double> weighted(h.size(), 0.0), weight(h.size(), 0.0);
    auto take = [&](uint32_t to, uint32_t from) {
        if (has_value[to] || !has_value[from]) return;
        weighted[to] += area[from] * h[from];
        weight[to] += area[from];
    };
    for (const Edge& e : edges.edges) take(e.v0, e.v1), take(e.v1, e.v0);
    for (size_t v = 0; v < h.size(); ++v)
        if (!has_value[v]) h[v] = weight[v] > 0 ? weighted[v] / weight[v] : 0;
}

std::vector<double> mean_curvature(const Mesh& mesh, const std::string& name) {
    if (mesh.face_count() == 0)
        throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to measure curvature on");
    assert(find_mesh_defect(mesh).empty());
    // Power-of-two units: squares of coordinates stay in range and no digit changes.
    const double unit = power_of_two_unit(largest_coordinate(mesh.positions));
    const Mesh triangles = triangle_mesh(mesh);
    const VertexSums sums = sum_at_vertices(triangles, 1 / unit);
    const EdgeMap edges = build_edge_map(triangles);
    const std::vector<uint8_t> boundary = boundary_vertices(edges, sums.face_has_area, mesh.vertex_count());
    std::vector<uint8_t> has_value(mesh.vertex_count(), 0);
    std::vector<double> h(mesh.vertex_count(), 0.0);
    parallel_for(h.size(), grain, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            has_value[v] = !boundary[v] && sums.area[v] > 0;
            if (!has_value[v]) continue;
            // |H| = |K| / 2 with K = laplacian / (2 A); back from scaled units to object units.
            const double magnitude = length(sums.laplacian[v]) / (4 * sums.area[v]) / unit;
            h[v] = dot(sums.laplacian[v], sums.normal[v]) < 0 ? -magnitude : magnitude;
        }
    });
    fill_from_neighbours(edges, has_value, sums.area, h);
    return h;
}

}  // namespace meshtex
