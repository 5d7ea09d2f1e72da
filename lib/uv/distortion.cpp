// Distortion metrics of a UV layout (uv.h, "Distortion metrics";
// normalised as xatlas' computeMetrics). Stretch follows Sander, Snyder, Gortler
// and Hoppe, "Texture Mapping Progressive Meshes", SIGGRAPH 2001, section 3:
// per triangle the Jacobian of UV -> 3D has columns Ss = dq/du, St = dq/dv,
// and with a = Ss.Ss, b = Ss.St, c = St.St its singular values are
// Gamma, gamma = sqrt(((a + c) +- sqrt((a - c)^2 + 4b^2)) / 2).
//
// Degeneracy is judged per triangle by its shape, so it does not depend on
// the mesh's scale: a triangle whose doubled area is at most 1e-12 times its
// longest edge squared (height below 1e-12 of its length) has no usable
// Jacobian, in UV (degenerate_uv) or in 3D (degenerate_3d); it is left out of
// every stretch, angle, area and density figure (its L-infinity stretch
// would be infinite) but still rasterized for the overlap test.
#include <meshtex/uv.h>

#include "overlap.h"

#include <algorithm>
#include <cmath>

namespace meshtex::uv {

static constexpr double kDegenerate = 1e-12;
static constexpr int kMaxOverlapResolution = 16384;   // a 256 MB grid

namespace {

// One fan triangle's contribution. Figures are meaningful only when usable.
struct TriangleStretch {
    bool degenerate_uv = false, degenerate_3d = false;
    double area_3d = 0, area_uv = 0;
    double mean_square = 0;    // (Gamma^2 + gamma^2) / 2 = (a + c) / 2
    double gamma_max = 0;      // Gamma
    double conformality = 0;   // Gamma / gamma
    bool usable() const { return !degenerate_uv && !degenerate_3d; }
};

// Sums over the usable triangles of a range of faces, combined in chunk order.
struct Sums {
    size_t triangles = 0, degenerate_uv = 0, degenerate_3d = 0, spanning = 0;
    double area_3d = 0, area_uv = 0, mean_square = 0, conformality = 0, gamma_max = 0;

    void add(const TriangleStretch& t) {
        ++triangles;
        degenerate_uv += t.degenerate_uv;
        degenerate_3d += t.degenerate_3d;
        if (!t.usable()) return;
        area_3d += t.area_3d;
        area_uv += t.area_uv;
        mean_square += t.mean_square * t.area_3d;
        conformality += t.conformality * t.area_3d;
        gamma_max = std::max(gamma_max, t.gamma_max);
    }
    friend Sums operator+(Sums a, const Sums& b) {
        a.triangles += b.triangles, a.degenerate_uv += b.degenerate_uv, a.degenerate_3d += b.degenerate_3d;
        a.spanning += b.spanning;
        a.area_3d += b.area_3d, a.area_uv += b.area_uv, a.mean_square += b.mean_square;
        a.conformality += b.conformality, a.gamma_max = std::max(a.gamma_max, b.gamma_max);
        return a;
    }
};

// A usable triangle's UV area per unit of surface area (the squared texel
// density) and its surface area, the weight of the density percentiles.
struct Density {
    double ratio, weight;
};

}  // namespace

static double squared(Vec2 v) { return v.x * v.x + v.y * v.y; }

static Vec2 corner_uv(const Mesh& mesh, uint32_t corner) {
    const double* v = mesh.uv.value(mesh.uv.indices[corner]);
    return {v[0], v[1]};
}

static TriangleStretch measure_triangle(const Vec3 q[3], const Vec2 p[3]) {
    TriangleStretch t;
    const Vec3 e1 = q[1] - q[0], e2 = q[2] - q[0];
    const Vec2 d1 = p[1] - p[0], d2 = p[2] - p[0];
    const double cross_3d = length(cross(e1, e2));
    const double cross_uv = cross2(d1, d2);
    const double longest_3d = std::max({dot(e1, e1), dot(e2, e2), dot(e2 - e1, e2 - e1)});
    const double longest_uv = std::max({squared(d1), squared(d2), squared(d2 - d1)});
    t.degenerate_3d = !(cross_3d > kDegenerate * longest_3d);
    t.degenerate_uv = !(std::abs(cross_uv) > kDegenerate * longest_uv);
    if (!t.usable()) return t;
    t.area_3d = 0.5 * cross_3d;
    t.area_uv = 0.5 * std::abs(cross_uv);
    // [e1 e2] = J [d1 d2], so J = [e1 e2] [d1 d2]^-1.
    const Vec3 ss = (e1 * d2.y - e2 * d1.y) * (1 / cross_uv);
    const Vec3 st = (e2 * d1.x - e1 * d2.x) * (1 / cross_uv);
    const double a = dot(ss, ss), b = dot(ss, st), c = dot(st, st);
    const double gamma_sq = 0.5 * ((a + c) + std::sqrt((a - c) * (a - c) + 4 * b * b));
    t.mean_square = 0.5 * (a + c);
    t.gamma_max = std::sqrt(gamma_sq);
    // Gamma * gamma = |Ss x St| = A3d / Auv; dividing by it avoids the
    // cancellation of the closed form's difference for gamma.
    t.conformality = gamma_sq * t.area_uv / t.area_3d;
    return t;
}

// Face f's signed UV area (shoelace over its fan) and whether its UV extent
// exceeds half the texture in u or v. The area is 0 when the face is
// degenerate in UV by the shape rule above (its UV bounding box's diagonal
// standing in for the longest edge).
static double face_uv_area(const Mesh& mesh, size_t f, bool& spanning) {
    const uint32_t c0 = mesh.face_begin(f), size = mesh.face_size(f);
    const Vec2 origin = corner_uv(mesh, c0);
    Vec2 lo = origin, hi = origin;
    double doubled = 0;
    for (uint32_t k = 1; k < size; ++k) {
        Vec2 p = corner_uv(mesh, c0 + k);
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        if (k + 1 < size) doubled += cross2(p - origin, corner_uv(mesh, c0 + k + 1) - origin);
    }
    spanning = hi.x - lo.x > 0.5 || hi.y - lo.y > 0.5;
    return std::abs(doubled) > kDegenerate * squared(hi - lo) ? 0.5 * doubled : 0;
}

// Faces whose UV orientation disagrees with their chart's net (area-weighted)
// orientation, so a mirrored chart is not flipped. A chart whose signed
// areas cancel exactly is taken as counter-clockwise.
static size_t count_flipped(const Charts& charts, const std::vector<double>& face_area) {
    std::vector<double> net(charts.count, 0.0);
    for (size_t f = 0; f < face_area.size(); ++f) net[charts.chart_of_face[f]] += face_area[f];
    size_t flipped = 0;
    for (size_t f = 0; f < face_area.size(); ++f) {
        double reference = net[charts.chart_of_face[f]];
        flipped += reference < 0 ? face_area[f] > 0 : face_area[f] < 0;
    }
    return flipped;
}

static bool by_ratio(Density a, Density b) { return a.ratio < b.ratio; }

// The smallest ratio whose cumulative weight, in ascending order of ratio,
// reaches `target` (0 < target <= the total): a weighted quickselect, O(n)
// rather than a sort's O(n log n). Reorders `d`.
static double weighted_percentile(std::vector<Density>& d, double target) {
    auto first = d.begin(), last = d.end();
    double below = 0;   // weight before `first` in ascending order
    while (last - first > 1) {
        auto middle = first + (last - first) / 2;
        std::nth_element(first, middle, last, by_ratio);
        double left = 0;
        for (auto it = first; it != middle; ++it) left += it->weight;
        if (below + left >= target) {
            last = middle;
        } else if (below + left + middle->weight >= target) {
            return middle->ratio;
        } else {
            below += left + middle->weight;
            first = middle + 1;
        }
    }
    return first->ratio;
}

// Texel density and area distortion from the usable triangles' ratios:
// density sqrt(ratio); area distortion the surface-weighted mean of
// max(s, 1/s) with s = ratio / (sum Auv / sum A3d); spread p95 / p5 of the
// density with surface-area weights.
static void measure_density(std::vector<Density> densities, const Sums& sums, DistortionMetrics& m) {
    if (densities.empty()) return;
    const double mean_ratio = sums.area_uv / sums.area_3d;
    double weighted = 0;
    for (const Density& d : densities) {
        double s = d.ratio / mean_ratio;
        weighted += std::max(s, 1 / s) * d.weight;
    }
    m.area_distortion = weighted / sums.area_3d;
    auto [lowest, highest] = std::minmax_element(densities.begin(), densities.end(), by_ratio);
    m.density_min = std::sqrt(lowest->ratio);
    m.density_max = std::sqrt(highest->ratio);
    const double p95 = weighted_percentile(densities, 0.95 * sums.area_3d);
    const double p5 = weighted_percentile(densities, 0.05 * sums.area_3d);
    m.density_spread = std::sqrt(p95 / p5);
}

// The per-face pass: sums over every fan triangle, each face's signed UV
// area and each usable triangle's density (a weight of -1 marks the others).
// Fan triangles of face f are numbered from face_begin(f) - 2f.
static Sums measure_faces(const Mesh& mesh, std::vector<double>& face_area, std::vector<Density>& densities) {
    face_area.resize(mesh.face_count());
    densities.resize(mesh.corner_count() - 2 * mesh.face_count());
    auto chunk = [&](size_t begin, size_t end) {
        Sums s;
        for (size_t f = begin; f < end; ++f) {
            bool spanning = false;
            face_area[f] = face_uv_area(mesh, f, spanning);
            s.spanning += spanning;
            const uint32_t c0 = mesh.face_begin(f), size = mesh.face_size(f);
            for (uint32_t k = 1; k + 1 < size; ++k) {
                const uint32_t c[3] = {c0, c0 + k, c0 + k + 1};
                const Vec3 q[3] = {mesh.positions[mesh.face_vertices[c[0]]], mesh.positions[mesh.face_vertices[c[1]]],
                                   mesh.positions[mesh.face_vertices[c[2]]]};
                const Vec2 p[3] = {corner_uv(mesh, c[0]), corner_uv(mesh, c[1]), corner_uv(mesh, c[2])};
                const TriangleStretch t = measure_triangle(q, p);
                s.add(t);
                densities[c0 - 2 * f + k - 1] = t.usable() ? Density{t.area_uv / t.area_3d, t.area_3d} : Density{0, -1};
            }
        }
        return s;
    };
    return parallel_reduce(mesh.face_count(), 4096, Sums{}, chunk, [](Sums a, const Sums& b) { return a + b; });
}

DistortionMetrics measure_distortion(const Mesh& mesh, const DistortionOptions& options) {
    if (!mesh.uv.present()) throw Error(ExitStatus::Usage, "", "the mesh has no UVs to measure");
    if (options.overlap_resolution < 0 || options.overlap_resolution > kMaxOverlapResolution)
        throw Error(ExitStatus::Usage, "",
                    "the overlap resolution must be between 0 and " + std::to_string(kMaxOverlapResolution));
    std::vector<double> face_area;
    std::vector<Density> densities;
    const Sums sums = measure_faces(mesh, face_area, densities);

    DistortionMetrics m;
    m.triangles = sums.triangles;
    m.degenerate_uv = sums.degenerate_uv;
    m.degenerate_3d = sums.degenerate_3d;
    m.spanning = sums.spanning;
    if (sums.area_3d > 0) {
        const double scale = std::sqrt(sums.area_uv / sums.area_3d);
        m.l2_stretch = std::sqrt(sums.mean_square / sums.area_3d) * scale;
        m.linf_stretch = sums.gamma_max * scale;
        m.angle_distortion = sums.conformality / sums.area_3d;
    }
    std::erase_if(densities, [](Density d) { return d.weight < 0; });
    measure_density(std::move(densities), sums, m);

    const Charts charts = find_charts(mesh);
    m.charts = charts.count;
    m.flipped = count_flipped(charts, face_area);

    m.overlap_resolution = options.overlap_resolution;
    if (options.overlap_resolution > 0) {
        OverlapTexelCounts coverage = measure_overlap(mesh, options.overlap_resolution);
        m.overlap_texels = coverage.overlapped;
        m.overlap_fraction = coverage.covered ? double(coverage.overlapped) / double(coverage.covered) : 0;
    }
    return m;
}

}  // namespace meshtex::uv
