// Measuring a revolved mesh against the true surface of revolution, and the
// search for the cheapest mesh within a tolerance (revolve_internal.h;
// docs/uv-mapping.md, "Surfaces of revolution").
#include "revolve_internal.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

namespace meshtex::uv {

// The distance from a point of the mesh to the surface of revolution is the
// distance, in the profile plane, from (its distance to the axis, its height)
// to the profile, since the nearest surface point lies in the point's own
// meridian. Sampled on a 9 x 9 grid per face (corners and edge midpoints
// included), on the faces of column 0, each against the profile part it was
// made from.
double measure_distance(const RevolvedMesh& revolved, const Frame& frame, const ProfileDistance& distance,
                        double give_up) {
    constexpr int kGrid = 8;
    const Mesh& mesh = revolved.result.mesh;
    double worst = 0;
    auto visit = [&](Vec3 p, std::pair<double, double> part) {
        double h = dot(p, frame.axis);
        Vec2 q{length(p - frame.axis * h), h};
        worst = std::max(worst, distance(q, part.first, part.second));
    };
    for (size_t k = 0; k < revolved.measured_faces.size() && worst <= give_up; ++k) {
        size_t f = revolved.measured_faces[k];
        auto part = revolved.face_parameters[k];
        const uint32_t* v = &mesh.face_vertices[mesh.face_begin(f)];
        Vec3 a = mesh.positions[v[0]], b = mesh.positions[v[1]], c = mesh.positions[v[2]];
        for (int s = 0; s <= kGrid; ++s)
            for (int t = 0; t <= kGrid; ++t) {
                double x = double(s) / kGrid, y = double(t) / kGrid;
                if (mesh.face_size(f) == 4) {   // bilinear over a, b, c, d
                    Vec3 d = mesh.positions[v[3]];
                    visit((a * (1 - x) + b * x) * (1 - y) + (d * (1 - x) + c * x) * y, part);
                } else if (s + t <= kGrid) {
                    visit(a + (b - a) * x + (c - a) * y, part);
                }
            }
    }
    return worst;
}

// Rotation error of the chord between two columns at radius r: the sagitta
// r (1 - cos(step / 2)), written as 2 r sin^2(step / 4) to keep its digits.
static double rotation_error(double r, double sweep, int n) {
    double s = std::sin(sweep / (4.0 * n));
    return 2 * r * s * s;
}

// The smallest N (3 or more for a full turn) whose rotation error is within budget.
int segments_for(double r_max, double sweep, double budget, bool full_turn) {
    int least = full_turn ? 3 : 1;
    double ratio = budget / (2 * r_max);
    if (ratio >= 1) return least;
    double estimate = std::ceil(sweep / (4 * std::asin(std::sqrt(ratio))));
    if (!(estimate <= kMaxSegments))
        revolve_usage_error(fmt::format("the tolerance {} needs more than {} segments", budget, kMaxSegments));
    int n = std::max(least, int(estimate));
    while (n > least && rotation_error(r_max, sweep, n - 1) <= budget) --n;
    while (rotation_error(r_max, sweep, n) > budget) ++n;
    return n;
}

double max_radius(const std::vector<RingPoint>& points) {
    double r = 0;
    for (const RingPoint& p : points) r = std::max(r, p.p.x);
    return r;
}

namespace {

// A way to sample the profile: adaptive within `budget` (samples_per_span
// unused), or uniform with `samples_per_span` (budget 0).
struct Sampling {
    int samples_per_span = 1;
    double budget = 0;
    std::vector<RingPoint> rings;   // kept for adaptive samplings, made again when needed for uniform ones
    size_t bands = 0;
    int least_n = 0;                // fewer segments fail: the rotation alone exceeds T at the widest ring
    int failed = 0;                 // the most segments measured to fail
};

struct Candidate {
    size_t sampling;
    int n;
    double faces;
};

}  // namespace

// A smooth profile within a tolerance T: the rotation and the profile's
// sampling share T. Their errors do not simply add (the rotation's is largest
// at the widest ring, the sampling's in the middle of a chord), so rather
// than a fixed half each, candidates are tried in order of the faces they
// would make, and the first whose measured distance meets T is kept. The
// candidates are adaptive samplings within a grid of fractions of T and
// uniform samplings of 1 to 128 points per span (on a gently curved profile
// these can be cheaper than adaptive ones, whose pieces end at the spans'
// ends), each with the N of a grid of fractions of T for the rotation.
// Between the grid's N a cheaper one may meet T: once a candidate does, each
// sampling's largest N that would be cheaper is measured, and if it meets T,
// the smallest N that does is found by bisection (the distance falls as N
// grows). Should no candidate meet T, the profile's share is halved from T/2
// until the measurement meets T.
RevolveResult revolve_within_tolerance(const ProfileCurve& curve, const RevolveOptions& options, double epsilon,
                                       double sweep, const MakeMesh& make) {
    constexpr double kFractions[] = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.98, 1.0};
    constexpr int kUniform[] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128};
    const double t = options.tolerance;
    const bool full_turn = options.sweep_degrees == 360;
    const double faces_per_quad = options.triangulate ? 2 : 1;
    std::vector<Sampling> samplings;
    auto add_sampling = [&](int samples_per_span, double budget) {
        samplings.emplace_back();
        samplings.back().samples_per_span = samples_per_span;
        samplings.back().budget = budget;
    };
    for (double profile_share : kFractions)
        if (profile_share < 1) add_sampling(options.samples_per_span, profile_share * t);
    for (int samples : kUniform)
        if (double(curve.spans()) * samples < double(kMaxRings)) add_sampling(samples, 0);

    std::vector<Candidate> candidates;
    std::set<std::pair<size_t, int>> listed;   // one candidate per (sampling, N)
    for (size_t k = 0; k < samplings.size(); ++k) {
        Sampling& sampling = samplings[k];
        std::vector<RingPoint> rings = curve_rings(curve, sampling.samples_per_span, sampling.budget, epsilon);
        sampling.bands = rings.size() - 1;
        sampling.least_n = segments_for(max_radius(rings), sweep, t, full_turn);
        for (double rotation_share : kFractions) {
            int n = segments_for(max_radius(rings), sweep, rotation_share * t, full_turn);
            double faces = double(sampling.bands) * n;
            if (faces * faces_per_quad <= kMaxFaces && listed.insert({k, n}).second)
                candidates.push_back({k, n, faces});
        }
        if (sampling.budget > 0) sampling.rings = std::move(rings);
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.faces < b.faces; });

    std::optional<RevolveResult> best;
    double best_faces = HUGE_VAL;
    std::vector<RingPoint> remade;
    auto meets = [&](size_t k, int n) {
        Sampling& sampling = samplings[k];
        if (sampling.budget == 0) remade = curve_rings(curve, sampling.samples_per_span, 0, epsilon);
        RevolveResult result = make(sampling.budget > 0 ? sampling.rings : remade, n, t);
        if (result.max_distance > t) {
            sampling.failed = std::max(sampling.failed, n);
            return false;
        }
        best = std::move(result);
        best_faces = double(sampling.bands) * n;
        return true;
    };
    for (const Candidate& c : candidates)
        if (meets(c.sampling, c.n)) break;
    if (best) {
        for (size_t k = 0; k < samplings.size(); ++k) {
            int fails = std::max(samplings[k].failed, samplings[k].least_n - 1);
            int cheaper = int(std::ceil(best_faces / double(samplings[k].bands))) - 1;
            if (cheaper <= fails || !meets(k, cheaper)) continue;
            while (cheaper - fails > 1) {
                int middle = fails + (cheaper - fails) / 2;
                if (meets(k, middle))
                    cheaper = middle;
                else
                    fails = middle;
            }
        }
        return std::move(*best);
    }
    constexpr int kAttempts = 8;
    RevolveResult result;
    double profile_budget = t / 2;
    for (int attempt = 1; attempt <= kAttempts; ++attempt, profile_budget /= 2) {
        std::vector<RingPoint> rings = curve_rings(curve, options.samples_per_span, profile_budget, epsilon);
        // The last attempt is measured in full: it is what the caller reports.
        result = make(rings, segments_for(max_radius(rings), sweep, t / 2, full_turn),
                      attempt == kAttempts ? HUGE_VAL : t);
        if (result.max_distance <= t) break;
    }
    return result;
}

}  // namespace meshtex::uv
