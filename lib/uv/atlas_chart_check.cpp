// Validation of one flattened chart (atlas_internal.h; docs/uv-mapping.md,
// "Validation"): finite UVs, no degenerate or flipped triangle, vertex angle
// sums (boundary at most 2 pi, interior 2 pi: xatlas' overlaps without
// flips show up only here), no crossing boundary edges, and Sander's L2 and
// L-infinity stretch (Sander et al. 2001, as in distortion.cpp), and how much
// of its convex hull the chart fills.
#include "atlas_internal.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <unordered_map>

namespace meshtex::uv {

static constexpr double kDegenerate = 1e-12;    // as distortion.cpp: doubled area vs longest side squared
static constexpr double kAngleSlack = 1e-6;     // radians

namespace {

struct Segment {
    Vec2 a, b;
    uint32_t va, vb;   // local vertices
};

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross2(b - a, c - a); }

bool segments_meet(const Segment& s, const Segment& t) {
    const double o1 = orient(s.a, s.b, t.a), o2 = orient(s.a, s.b, t.b);
    const double o3 = orient(t.a, t.b, s.a), o4 = orient(t.a, t.b, s.b);
    if (o1 == 0 && o2 == 0) {   // collinear: meet when the boxes overlap
        return std::max(std::min(s.a.x, s.b.x), std::min(t.a.x, t.b.x)) <= std::min(std::max(s.a.x, s.b.x), std::max(t.a.x, t.b.x)) &&
               std::max(std::min(s.a.y, s.b.y), std::min(t.a.y, t.b.y)) <= std::min(std::max(s.a.y, s.b.y), std::max(t.a.y, t.b.y));
    }
    return ((o1 <= 0 && o2 >= 0) || (o1 >= 0 && o2 <= 0)) && ((o3 <= 0 && o4 >= 0) || (o3 >= 0 && o4 <= 0));
}

// Sweep over x: each segment meets only those whose x ranges overlap its own.
// Segments sharing a vertex (neighbours along the loop) are not compared.
bool any_crossing(std::vector<Segment> segments) {
    auto lo = [](const Segment& s) { return std::min(s.a.x, s.b.x); };
    auto hi = [](const Segment& s) { return std::max(s.a.x, s.b.x); };
    std::sort(segments.begin(), segments.end(), [&](const Segment& s, const Segment& t) { return lo(s) < lo(t); });
    for (size_t i = 0; i < segments.size(); ++i)
        for (size_t j = i + 1; j < segments.size() && lo(segments[j]) <= hi(segments[i]); ++j) {
            const Segment &s = segments[i], &t = segments[j];
            if (s.va == t.va || s.va == t.vb || s.vb == t.va || s.vb == t.vb) continue;
            if (segments_meet(s, t)) return true;
        }
    return false;
}

double squared(Vec2 v) { return v.x * v.x + v.y * v.y; }

// Twice the area of the convex hull of the points (Andrew's monotone chain).
double hull_area2(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return std::tie(a.x, a.y) < std::tie(b.x, b.y); });
    if (p.size() < 3) return 0;
    std::vector<Vec2> hull(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross2(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = p[i];
    }
    double area = 0;
    for (size_t i = 0; i + 1 < k; ++i) area += cross2(hull[i], hull[i + 1]);
    return area;
}


}  // namespace

ChartCheck check_chart(const AtlasSurface& surface, const AtlasChart& chart, const ChartMesh& cm) {
    const Mesh& mesh = *surface.mesh;
    ChartCheck check;
    for (Vec2 p : chart.uv) check.finite &= std::isfinite(p.x) && std::isfinite(p.y);
    if (!check.finite) return check;

    std::vector<double> angle(cm.vertex.size(), 0.0), signed_area;
    std::unordered_map<uint64_t, uint32_t> side_use;
    double mean_square = 0, linf2 = 0;
    uint32_t first = 0;
    for (uint32_t f : chart.faces) {
        const uint32_t n = mesh.face_size(f), begin = mesh.face_begin(f);
        for (uint32_t k = 0; k < n; ++k) {
            uint32_t a = cm.corner_vertex[first + k], b = cm.corner_vertex[first + (k + 1) % n];
            ++side_use[(uint64_t(std::min(a, b)) << 32) | std::max(a, b)];
        }
        for (uint32_t k = 1; k + 1 < n; ++k) {
            const uint32_t c[3] = {first, first + k, first + k + 1};
            const Vec2 p[3] = {chart.uv[c[0]], chart.uv[c[1]], chart.uv[c[2]]};
            const Vec3 q[3] = {surface.positions[mesh.face_vertices[begin]],
                               surface.positions[mesh.face_vertices[begin + k]],
                               surface.positions[mesh.face_vertices[begin + k + 1]]};
            const Vec2 d1 = p[1] - p[0], d2 = p[2] - p[0];
            const double doubled = cross2(d1, d2);
            const double longest = std::max({squared(d1), squared(d2), squared(d2 - d1)});
            signed_area.push_back(doubled);
            if (!(std::abs(doubled) > kDegenerate * longest)) {
                ++check.degenerate;
                continue;
            }
            for (int i = 0; i < 3; ++i) {
                const Vec2 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
                angle[cm.corner_vertex[c[i]]] += std::atan2(std::abs(cross2(u, v)), u.x * v.x + u.y * v.y);
            }
            // Jacobian of UV -> 3D (distortion.cpp's measure_triangle).
            const Vec3 e1 = q[1] - q[0], e2 = q[2] - q[0];
            const Vec3 ss = (e1 * d2.y - e2 * d1.y) * (1 / doubled), st = (e2 * d1.x - e1 * d2.x) * (1 / doubled);
            const double a = dot(ss, ss), b = dot(ss, st), cc = dot(st, st);
            const double area_3d = 0.5 * length(cross(e1, e2));
            mean_square += 0.5 * (a + cc) * area_3d;
            linf2 = std::max(linf2, 0.5 * ((a + cc) + std::sqrt((a - cc) * (a - cc) + 4 * b * b)));
            check.area_3d += area_3d;
            check.area_uv += 0.5 * doubled;
        }
        first += n;
    }
    for (double s : signed_area) check.flipped += check.area_uv >= 0 ? s < 0 : s > 0;

    std::vector<bool> boundary(cm.vertex.size(), false);
    std::vector<Segment> segments;
    first = 0;
    for (uint32_t f : chart.faces) {
        const uint32_t n = mesh.face_size(f);
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t ca = first + k, cb = first + (k + 1) % n;
            const uint32_t a = cm.corner_vertex[ca], b = cm.corner_vertex[cb];
            if (side_use[(uint64_t(std::min(a, b)) << 32) | std::max(a, b)] != 1) continue;
            boundary[a] = boundary[b] = true;
            segments.push_back({chart.uv[ca], chart.uv[cb], a, b});
        }
        first += n;
    }
    const double full = 2 * std::numbers::pi;
    for (size_t v = 0; v < angle.size(); ++v)
        check.bad_angle_vertices += boundary[v] ? angle[v] > full + kAngleSlack : std::abs(angle[v] - full) > kAngleSlack;
    check.boundary_crosses = any_crossing(std::move(segments));

    if (check.area_3d > 0 && check.area_uv != 0) {
        const double norm = std::abs(check.area_uv) / check.area_3d;
        check.l2 = std::sqrt(mean_square / check.area_3d * norm);
        check.linf = std::sqrt(linf2 * norm);
    }
    if (const double hull = hull_area2(chart.uv); hull > 0) check.fill = 2 * std::abs(check.area_uv) / hull;
    return check;
}

}  // namespace meshtex::uv
