// Ring points of a profile (revolve_internal.h): the points of a polyline,
// or samples of a smooth curve, each with its arc length from the start of
// the profile, from which v is made (the arc-length fraction along the
// profile, accumulated in double: even texel density along it).
#include "revolve_internal.h"

#include <algorithm>

namespace meshtex::uv {

static Vec2 unit(Vec2 v) { return v * (1 / norm(v)); }
static Vec2 direction_or(Vec2 v, Vec2 fallback) {
    double l = norm(v);
    return l > 0 && std::isfinite(l) ? v * (1 / l) : unit(fallback);
}

std::vector<RingPoint> polyline_rings(const std::vector<Vec2>& points) {
    std::vector<RingPoint> rings(points.size());
    for (size_t k = 0; k < points.size(); ++k) {
        rings[k].p = points[k];
        rings[k].parameter = double(k);
        if (k > 0) {
            rings[k].below = unit(points[k] - points[k - 1]);
            rings[k].arc = rings[k - 1].arc + norm(points[k] - points[k - 1]);
        }
        if (k + 1 < points.size()) rings[k].above = unit(points[k + 1] - points[k]);
    }
    rings.front().below = rings.front().above;
    rings.back().above = rings.back().below;
    return rings;
}

// The curve's speed |C'(g)| at global parameter g = span + s.
static double speed(const ProfileCurve& curve, double g) {
    int span = std::clamp(int(g), 0, curve.spans() - 1);
    return norm(curve.derivative(span, g - span));
}

// 8-point Gauss-Legendre quadrature of the speed over [a, b] (Abramowitz and
// Stegun, table 25.4): exact for polynomials of degree 15, and the speed of a
// cubic is the square root of a quartic, smooth wherever it is not zero.
static double gauss_legendre(const ProfileCurve& curve, double a, double b) {
    constexpr double kNodes[] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    constexpr double kWeights[] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    double middle = (a + b) / 2, half = (b - a) / 2, sum = 0;
    for (int k = 0; k < 4; ++k)
        sum += kWeights[k] * (speed(curve, middle - half * kNodes[k]) + speed(curve, middle + half * kNodes[k]));
    return sum * half;
}

// Arc length over [a, b] within one span: halves until the two halves agree
// with the whole to 1e-14 relative. Only where the speed nearly vanishes (a
// cusp) does this go deep, and then along one path of halvings.
static double arc_length(const ProfileCurve& curve, double a, double b, double whole, int depth) {
    constexpr int kMaxDepth = 30;
    double middle = (a + b) / 2;
    double left = gauss_legendre(curve, a, middle), right = gauss_legendre(curve, middle, b);
    if (std::abs(left + right - whole) <= 1e-14 * (left + right) || depth == kMaxDepth) return left + right;
    return arc_length(curve, a, middle, left, depth + 1) + arc_length(curve, middle, b, right, depth + 1);
}

// Arc length between global parameters g0 <= g1, cut at span boundaries,
// where the curve is only C1 or C2 and the quadrature would lose its order.
static double arc_length(const ProfileCurve& curve, double g0, double g1) {
    double total = 0;
    while (g0 < g1) {
        double end = std::min(g1, std::floor(g0) + 1);
        total += arc_length(curve, g0, end, gauss_legendre(curve, g0, end), 0);
        g0 = end;
    }
    return total;
}

static RingPoint curve_ring(const ProfileCurve& curve, int span, double s) {
    Vec2 d = curve.derivative(span, s);
    return {curve.point(span, s), d, d, span + s};
}

// Adds the samples of [s0, s1) of one span: the interval is accepted when
// the curve is within `budget` of its chord at seven interior parameters,
// else cut into k equal parts, k from the chord error's quadratic decrease
// with the interval's length, so the pieces land near the budget rather
// than anywhere down to a quarter of it as halving would.
static void sample_adaptively(const ProfileCurve& curve, int span, double s0, double s1, double budget, int depth,
                              std::vector<RingPoint>& rings) {
    constexpr int kChecks = 8, kMaxDepth = 24, kMaxParts = 16;
    Vec2 a = curve.point(span, s0), b = curve.point(span, s1);
    double error = 0;
    for (int k = 1; k < kChecks; ++k)
        error = std::max(error, segment_distance(curve.point(span, s0 + (s1 - s0) * k / kChecks), a, b));
    if (error <= budget || depth == kMaxDepth) {
        rings.push_back(curve_ring(curve, span, s0));
        if (rings.size() > kMaxRings)
            revolve_usage_error("the tolerance is too small: the profile needs too many samples");
        return;
    }
    int parts = std::clamp(int(std::ceil(std::sqrt(error / budget))), 2, kMaxParts);
    for (int k = 0; k < parts; ++k)
        sample_adaptively(curve, span, s0 + (s1 - s0) * k / parts, k + 1 == parts ? s1 : s0 + (s1 - s0) * (k + 1) / parts,
                          budget, depth + 1, rings);
}

// Tangents are the curve's derivative; where it vanishes, the chord to the
// neighbours. Arc lengths are integrated between consecutive kept rings.
std::vector<RingPoint> curve_rings(const ProfileCurve& curve, int samples_per_span, double budget, double epsilon) {
    if (budget == 0 && double(curve.spans()) * samples_per_span >= double(kMaxRings))
        revolve_usage_error("too many samples per span for this profile");
    std::vector<RingPoint> sampled;
    for (int span = 0; span < curve.spans(); ++span) {
        if (budget > 0) {
            sample_adaptively(curve, span, 0, 1, budget, 0, sampled);
        } else {
            for (int k = 0; k < samples_per_span; ++k)
                sampled.push_back(curve_ring(curve, span, double(k) / samples_per_span));
        }
    }
    sampled.push_back(curve_ring(curve, curve.spans() - 1, 1));
    // A curve can pass close to a sample twice; such samples are one ring.
    std::vector<RingPoint> rings{sampled.front()};
    for (size_t k = 1; k < sampled.size(); ++k) {
        if (norm(sampled[k].p - rings.back().p) > epsilon)
            rings.push_back(sampled[k]);
        else if (k + 1 == sampled.size())
            rings.back() = sampled[k];   // keep the exact end point
    }
    for (size_t k = 0; k < rings.size(); ++k) {
        Vec2 chord = rings[std::min(k + 1, rings.size() - 1)].p - rings[k == 0 ? 0 : k - 1].p;
        rings[k].below = rings[k].above = direction_or(rings[k].below, chord);
        if (k > 0) rings[k].arc = rings[k - 1].arc + arc_length(curve, rings[k - 1].parameter, rings[k].parameter);
    }
    return rings;
}

}  // namespace meshtex::uv
