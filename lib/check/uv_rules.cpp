// The UV_* rules other than the overlap raster test: range, zero-area and
// mirrored faces, seams that were never split, stretch and texel density.
// Faces are measured as fans of triangles from their first corner.
#include "mesh_rules.h"

#include <algorithm>
#include <cmath>

namespace meshtex::check {

namespace {

constexpr size_t kFaceGrain = size_t(1) << 14;

Vec2 uv_at(const Mesh& mesh, uint32_t corner) {
    const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
    return {uv[0], uv[1]};
}

// The mean square of Sander et al.'s L2 stretch over the fan triangles of a
// face, weighted by surface area, of the map from UV to the surface; and the
// weight. For a triangle with UVs (s, t) the Jacobian columns are
//   Ss = (q1 (t2 - t3) + q2 (t3 - t1) + q3 (t1 - t2)) / 2A
//   St = (q1 (s3 - s2) + q2 (s1 - s3) + q3 (s2 - s1)) / 2A
// and L2^2 = (Ss.Ss + St.St) / 2 (Sander, Snyder, Gortler, Hoppe 2001).
std::pair<double, double> face_stretch(const Mesh& mesh, uint32_t f) {
    const uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
    double sum = 0, weight = 0;
    for (uint32_t k = 1; k + 1 < size; ++k) {
        const uint32_t c[3] = {begin, begin + k, begin + k + 1};
        Vec3 q[3];
        Vec2 p[3];
        for (int i = 0; i < 3; ++i) q[i] = mesh.positions[mesh.face_vertices[c[i]]] - mesh.positions[mesh.face_vertices[begin]], p[i] = uv_at(mesh, c[i]);
        const double twice_uv = cross2(p[1] - p[0], p[2] - p[0]);
        const double area = 0.5 * length(cross(q[1] - q[0], q[2] - q[0]));
        if (twice_uv == 0 || area == 0) continue;
        const Vec3 ss = (q[0] * (p[1].y - p[2].y) + q[1] * (p[2].y - p[0].y) + q[2] * (p[0].y - p[1].y)) * (1 / twice_uv);
        const Vec3 st = (q[0] * (p[2].x - p[1].x) + q[1] * (p[0].x - p[2].x) + q[2] * (p[1].x - p[0].x)) * (1 / twice_uv);
        sum += 0.5 * (dot(ss, ss) + dot(st, st)) * area;
        weight += area;
    }
    return {sum, weight};
}

// The area-weighted median of (value, weight) pairs: the smallest value at
// which the running weight of the sorted values reaches half the total, or
// 0 with no weight. A weighted quickselect (expected O(n)) rather than a sort.
double weighted_median(std::vector<std::pair<double, double>> values) {
    double target = 0;
    for (const auto& v : values) target += v.second;
    target *= 0.5;
    auto lo = values.begin(), hi = values.end();
    if (lo == hi) return 0;
    while (hi - lo > 1) {
        const auto mid = lo + (hi - lo) / 2;
        std::nth_element(lo, mid, hi);
        double left = 0;
        for (auto it = lo; it != mid; ++it) left += it->second;
        if (left >= target) hi = mid;
        else target -= left, lo = mid;
    }
    return lo->first;
}

void out_of_range(const Mesh& mesh, FindingSink& sink, const Thresholds& t) {
    const int rule = sink.rule("UV_OUT_OF_RANGE");
    if (t.allow_tiling) return;
    for (uint32_t i = 0; i < mesh.uv.value_count(); ++i) {
        const double u = mesh.uv.values[2 * i], v = mesh.uv.values[2 * i + 1];
        if (u < 0 || u > 1 || v < 0 || v > 1)
            sink.add(rule, Pointer::uv(i), fmt::arg("index", i), fmt::arg("u", u), fmt::arg("v", v));
    }
}

void face_rules(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int zero = sink.rule("UV_ZERO_AREA_FACE"), flipped = sink.rule("UV_FLIPPED_FACE");
    const int spans = sink.rule("UV_SPANS_HALF_TEXTURE");
    const std::vector<double>& area = m.uv_area;
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (size_t i = 0; i < mesh.uv.value_count(); ++i) {
        lo = {std::min(lo.x, mesh.uv.values[2 * i]), std::min(lo.y, mesh.uv.values[2 * i + 1])};
        hi = {std::max(hi.x, mesh.uv.values[2 * i]), std::max(hi.y, mesh.uv.values[2 * i + 1])};
    }
    const Vec2 extent = hi - lo;
    const double zero_area = 1e-12 * std::max(1.0, extent.x * extent.x + extent.y * extent.y);
    const uv::Charts& charts = m.charts();
    std::vector<double> chart_area(charts.count, 0);
    for (uint32_t f = 0; f < mesh.face_count(); ++f) chart_area[charts.chart_of_face[f]] += area[f];

    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const bool degenerate = m.face_area[f] <= m.degenerate_area;
        if (std::abs(area[f]) <= zero_area) {
            if (!degenerate) sink.add(zero, Pointer::face(f), fmt::arg("face", f));
        } else {
            const uint32_t chart = charts.chart_of_face[f];
            if (area[f] * chart_area[chart] < 0)
                sink.add(flipped, Pointer::face(f), fmt::arg("face", f), fmt::arg("chart", chart));
        }
        Vec2 flo{HUGE_VAL, HUGE_VAL}, fhi{-HUGE_VAL, -HUGE_VAL};
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const Vec2 p = uv_at(mesh, c);
            flo = {std::min(flo.x, p.x), std::min(flo.y, p.y)}, fhi = {std::max(fhi.x, p.x), std::max(fhi.y, p.y)};
        }
        const Vec2 span = fhi - flo;
        if (span.x > 0.5 || span.y > 0.5) {
            const bool u = span.x >= span.y;
            sink.add(spans, Pointer::face(f), fmt::arg("face", f), fmt::arg("extent", u ? span.x : span.y),
                     fmt::arg("axis", u ? "u" : "v"));
        }
    }
}

// Whether a face has UV and surface area, so that stretch and density mean
// something for it, and its texels per unit length.
bool measured(const MeshContext& m, size_t f) { return std::abs(m.uv_area[f]) > 0 && m.face_area[f] > m.degenerate_area; }
double density_of(const MeshContext& m, size_t f) {
    return std::sqrt(std::abs(m.uv_area[f]) / m.face_area[f]) * m.settings.thresholds.resolution;
}
// The faces the rules judge: measured, and of a density that did not
// underflow to 0.
bool judged(const MeshContext& m, size_t f) { return measured(m, f) && density_of(m, f) != 0; }

// (density, surface area) of the measured faces, in face order: each chunk
// counts its faces, then writes its own stretch.
std::vector<std::pair<double, double>> weighted_densities(const MeshContext& m) {
    const size_t faces = m.mesh.face_count(), chunks = (faces + kFaceGrain - 1) / kFaceGrain;
    std::vector<size_t> begin(chunks + 1, 0);
    parallel_for(faces, kFaceGrain, [&](size_t first, size_t last) {
        for (size_t f = first; f < last; ++f) begin[first / kFaceGrain + 1] += measured(m, f);
    });
    for (size_t c = 0; c < chunks; ++c) begin[c + 1] += begin[c];
    std::vector<std::pair<double, double>> weighted(begin[chunks]);
    parallel_for(faces, kFaceGrain, [&](size_t first, size_t last) {
        size_t at = begin[first / kFaceGrain];
        for (size_t f = first; f < last; ++f)
            if (measured(m, f)) weighted[at++] = {density_of(m, f), m.face_area[f]};
    });
    return weighted;
}

// Stretch and density per face; both are relative figures of the map from
// UV to the surface, so faces with no UV or no surface area are skipped
// (other rules report them). The per-face figures are found in parallel
// chunks, the median beside them; the sums and the median take the faces
// in order, as they always have, so every figure is the same to the bit.
// Only the faces over the stretch limit are kept: on a million faces every
// array a worker allocates is thousands of page faults.
void stretch_and_density(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const Thresholds& t = m.settings.thresholds;
    const int stretch = sink.rule("UV_STRETCH"), range = sink.rule("UV_TEXEL_DENSITY_RANGE");
    const int variation = sink.rule("UV_TEXEL_DENSITY_VARIATION");
    std::vector<std::pair<double, double>> weighted = weighted_densities(m);
    if (weighted.empty()) return;
    double uv_total = 0, surface_total = 0;
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        if (measured(m, f)) uv_total += std::abs(m.uv_area[f]), surface_total += m.face_area[f];
    // Scaled so the mesh's mean density reads 1 (Sander's normalisation).
    const double scale = std::sqrt(uv_total / surface_total);
    double median = 0;
    const size_t chunks = sink.enabled(stretch) ? (mesh.face_count() + kFaceGrain - 1) / kFaceGrain : 0;
    std::vector<std::vector<std::pair<uint32_t, double>>> stretched(chunks);   // per chunk: (face, L2) over the limit
    parallel_for(1 + chunks, 1, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            if (i == 0) {
                median = weighted_median(std::move(weighted));
                continue;
            }
            for (size_t f = (i - 1) * kFaceGrain; f < std::min(mesh.face_count(), i * kFaceGrain); ++f) {
                if (!judged(m, f)) continue;
                auto [sum, weight] = face_stretch(mesh, uint32_t(f));
                const double l2 = weight > 0 ? std::sqrt(sum / weight) * scale : 0;
                if (l2 > t.max_stretch) stretched[i - 1].push_back({uint32_t(f), l2});
            }
        }
    });
    size_t chunk = 0, next = 0;   // the next face over the stretch limit
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        if (!judged(m, f)) continue;
        while (chunk < chunks && next == stretched[chunk].size()) ++chunk, next = 0;
        if (chunk < chunks && stretched[chunk][next].first == f) {
            sink.add(stretch, Pointer::face(f), fmt::arg("face", f), fmt::arg("stretch", stretched[chunk][next].second),
                     fmt::arg("limit", t.max_stretch));
            ++next;
        }
        const double density = density_of(m, f);
        if (t.density_max > 0 && (density < t.density_min || density > t.density_max))
            sink.add(range, Pointer::face(f), fmt::arg("face", f), fmt::arg("density", density),
                     fmt::arg("resolution", t.resolution), fmt::arg("min", t.density_min),
                     fmt::arg("max", t.density_max));
        const double ratio = std::max(density / median, median / density);
        if (ratio > t.max_density_ratio)
            sink.add(variation, Pointer::face(f), fmt::arg("face", f), fmt::arg("ratio", density / median),
                     fmt::arg("limit", t.max_density_ratio));
    }
}

}  // namespace

void check_uv_layout(const MeshContext& m, FindingSink& sink) {
    if (!m.mesh.uv.present()) {
        sink.add(sink.rule("UV_MISSING"), Pointer{});
        return;
    }
    out_of_range(m.mesh, sink, m.settings.thresholds);
    face_rules(m, sink);
}

void check_uv_density(const MeshContext& m, FindingSink& sink) {
    if (m.mesh.uv.present()) stretch_and_density(m, sink);
}

void check_uvs(const MeshContext& m, FindingSink& sink) {
    check_uv_layout(m, sink);
    if (m.mesh.uv.present()) check_uv_overlap(m, sink);
    check_uv_density(m, sink);
}

}  // namespace meshtex::check
