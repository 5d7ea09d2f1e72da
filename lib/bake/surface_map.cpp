// Texel space to surface for the solid bake. Folding across a seam is
// Blender's "adjacent faces" margin (texture_margin.cc) done in 3D: rather
// than copying texels from the other chart, the gutter point is unrolled
// onto the neighbouring face and the texture evaluated there, so the gutter
// holds what the other side of the seam holds (docs/solid-textures.md).
#include "surface_map.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace meshtex::bake {

namespace {

SurfaceTriangle set_up(const raster::TexelTriangle& t, const Vec3 p[3]) {
    SurfaceTriangle s;
    for (int i = 0; i < 3; ++i) s.t[i] = t.p[i], s.p[i] = p[i];
    const Vec2 d1 = t.p[1] - t.p[0], d2 = t.p[2] - t.p[0];
    const double det = cross2(d1, d2);
    if (!(std::abs(det) > 1e-12) || !std::isfinite(det)) return s;
    // (b1, b2) = D^-1 (q - t0) with D = [d1 d2].
    s.db1 = Vec2{d2.y, -d2.x} * (1 / det);
    s.db2 = Vec2{-d1.y, d1.x} * (1 / det);
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const Vec3 dx = e1 * s.db1.x + e2 * s.db2.x, dy = e1 * s.db1.y + e2 * s.db2.y;
    s.footprint = std::max(length(dx), length(dy));
    s.valid = std::isfinite(s.footprint);
    return s;
}

void plane_weights(const SurfaceTriangle& s, Vec2 q, double b[3]) {
    const Vec2 d = q - s.t[0];
    b[1] = s.db1.x * d.x + s.db1.y * d.y;
    b[2] = s.db2.x * d.x + s.db2.y * d.y;
    b[0] = 1 - b[1] - b[2];
}

Vec3 affine(const SurfaceTriangle& s, const double b[3]) {
    return s.p[0] + (s.p[1] - s.p[0]) * b[1] + (s.p[2] - s.p[0]) * b[2];
}

bool same_uv(const Mesh& m, uint32_t a, uint32_t b) {
    const double *x = m.uv.value(a), *y = m.uv.value(b);
    return x[0] == y[0] && x[1] == y[1];
}

}  // namespace

SurfaceMap::SurfaceMap(const Mesh& mesh, int width, int height, bool fold) : fold_(fold) {
    const size_t n = mesh.face_count();
    texel_triangles_.resize(n);
    triangles_.resize(n);
    across_.assign(3 * n, {});
    for (size_t f = 0; f < n; ++f) {
        Vec3 p[3];
        for (int i = 0; i < 3; ++i) {
            const double* t = mesh.uv.value(mesh.uv.indices[3 * f + size_t(i)]);
            texel_triangles_[f].p[i] = raster::uv_to_texel({t[0], t[1]}, width, height);
            p[i] = mesh.positions[mesh.face_vertices[3 * f + size_t(i)]];
        }
        triangles_[f] = set_up(texel_triangles_[f], p);
    }
    // Edges by position indices; an edge of exactly two triangles links them.
    std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, int>>> edges;
    for (uint32_t f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k) {
            uint32_t a = mesh.face_vertices[3 * f + size_t(k + 1) % 3], b = mesh.face_vertices[3 * f + size_t(k + 2) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back({f, k});
        }
    for (const auto& [key, users] : edges) {
        if (users.size() != 2) continue;
        for (int side = 0; side < 2; ++side) {
            auto [f, k] = users[size_t(side)];
            auto [g, l] = users[size_t(1 - side)];
            if (!triangles_[g].valid) continue;
            // The UVs of this edge's endpoints on both sides, matched by vertex.
            const uint32_t fa = 3 * f + uint32_t(k + 1) % 3, fb = 3 * f + uint32_t(k + 2) % 3;
            const uint32_t ga = 3 * g + uint32_t(l + 1) % 3, gb = 3 * g + uint32_t(l + 2) % 3;
            const bool straight = mesh.face_vertices[fa] == mesh.face_vertices[ga];
            const uint32_t ma = straight ? ga : gb, mb = straight ? gb : ga;
            const bool shared = same_uv(mesh, mesh.uv.indices[fa], mesh.uv.indices[ma]) &&
                                same_uv(mesh, mesh.uv.indices[fb], mesh.uv.indices[mb]);
            across_[3 * f + uint32_t(k)] = {g, uint8_t(l), shared};
        }
    }
}

Vec3 SurfaceMap::fold(Vec3 q, uint32_t id, int k) const {
    const SurfaceTriangle& s = triangles_[id];
    const Across& a = across_[3 * id + uint32_t(k)];
    const Vec3 A = s.p[(k + 1) % 3], B = s.p[(k + 2) % 3], edge = B - A;
    const double l2 = dot(edge, edge);
    if (!(l2 > 0)) return q;
    const Vec3 foot = A + edge * (dot(q - A, edge) / l2);
    const double distance = length(q - foot);
    // Into the neighbour: its far corner's offset from the edge line.
    const Vec3 c = triangles_[a.triangle].p[a.corner] - A;
    Vec3 inward = c - edge * (dot(c, edge) / l2);
    const double l = length(inward);
    if (!(l > 0)) return q;
    return foot + inward * (distance / l);
}

SurfaceMap::Continuation SurfaceMap::continuation(Vec2 q, uint32_t id) const {
    // Walk across edges shared in UV (a quad's diagonal, a chart's interior)
    // until q lies inside, or past a seam or boundary. Eight steps cover any
    // fan around a vertex of degree 8; beyond, the last plane is extended.
    for (int step = 0;; ++step) {
        double b[3];
        plane_weights(triangles_[id], q, b);
        const int k = int(std::min_element(b, b + 3) - b);
        if (b[k] >= 0) return {id, -1};
        const Across& a = across_[3 * id + uint32_t(k)];
        if (a.triangle == kNone || step == 8) return {id, -1};   // a mesh boundary: extend the plane
        if (!a.uv_shared) return {id, fold_ ? k : -1};
        // A sliver (stretched 4 times more than this triangle) is no guide
        // for what lies past it: its plane leaves the surface within a texel
        // or two. Extend this triangle's plane instead.
        if (triangles_[a.triangle].footprint > 4 * triangles_[id].footprint) return {id, -1};
        id = a.triangle;
    }
}

Vec3 SurfaceMap::point(Vec2 q, const Continuation& c) const {
    double b[3];
    plane_weights(triangles_[c.triangle], q, b);
    const Vec3 extended = affine(triangles_[c.triangle], b);
    return c.fold_edge < 0 ? extended : fold(extended, c.triangle, c.fold_edge);
}

void SurfaceMap::weights(Vec2 q, uint32_t id, double b[3]) const { plane_weights(triangles_[id], q, b); }

Vec3 SurfaceMap::point(Vec2 q, uint32_t id, bool& folded) const {
    const Continuation c = continuation(q, id);
    folded = c.fold_edge >= 0;
    return point(q, c);
}

std::vector<uint32_t> nearest_covered(const raster::TexelCoverage& coverage, int rings, bool conservative) {
    const int w = coverage.width, h = coverage.height;
    std::vector<uint32_t> nearest(coverage.texels.size(), UINT32_MAX);
    std::vector<size_t> frontier, next;
    for (size_t t = 0; t < coverage.texels.size(); ++t)
        if (coverage.texels[t].coverage == raster::Coverage::Centre ||
            (conservative && coverage.texels[t].coverage == raster::Coverage::Conservative))
            nearest[t] = uint32_t(t), frontier.push_back(t);
    std::vector<uint8_t> queued(coverage.texels.size(), 0);
    for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
        next.clear();
        for (size_t t : frontier) {
            const int x = int(t % size_t(w)), y = int(t / size_t(w));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const size_t n = size_t(ny) * size_t(w) + size_t(nx);
                    if (nearest[n] != UINT32_MAX || queued[n]) continue;
                    queued[n] = 1;
                    next.push_back(n);
                }
        }
        // Sorted, so ties resolve the same whatever the frontier's order.
        std::sort(next.begin(), next.end());
        std::vector<uint32_t> chosen(next.size(), UINT32_MAX);
        for (size_t i = 0; i < next.size(); ++i) {
            const int x = int(next[i] % size_t(w)), y = int(next[i] / size_t(w));
            double best = HUGE_VAL;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const uint32_t seed = nearest[size_t(ny) * size_t(w) + size_t(nx)];
                    if (seed == UINT32_MAX) continue;
                    const double sx = double(seed % uint32_t(w)) - x, sy = double(seed / uint32_t(w)) - y;
                    const double d = sx * sx + sy * sy;
                    if (d < best || (d == best && seed < chosen[i])) best = d, chosen[i] = seed;
                }
        }
        for (size_t i = 0; i < next.size(); ++i) nearest[next[i]] = chosen[i];
        frontier.swap(next);
    }
    return nearest;
}

}  // namespace meshtex::bake
