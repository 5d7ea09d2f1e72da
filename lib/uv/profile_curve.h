// Internal to the uv module: the smooth curves meshtex-revolve can draw
// through a profile's points, and distances to a profile in its plane
// (x = radius, y = height).
#pragma once

#include <meshtex/uv.h>

#include <vector>

namespace meshtex::uv {

// A piecewise cubic curve over the points, evaluated span by span at a local
// parameter s in [0, 1]. Both kinds start at the first point and end at the
// last exactly:
// - CatmullRom: centripetal Catmull-Rom (alpha = 1/2) through every point,
//   ends extended by reflecting the neighbour; n - 1 spans.
// - BSpline: clamped uniform B-spline with the points as control points, of
//   degree min(3, n - 1); n - degree spans.
// Consecutive points must be distinct; at least 2 points.
class ProfileCurve {
public:
    ProfileCurve(const std::vector<Vec2>& points, ProfileSmoothing kind);

    int spans() const { return spans_; }
    Vec2 point(int span, double s) const;
    // d point / d s: never zero for distinct points except in contrived cases,
    // so callers fall back to a chord when it is.
    Vec2 derivative(int span, double s) const;

private:
    Vec2 de_boor(const std::vector<Vec2>& control, const double* knots, int degree, int span, double t) const;

    ProfileSmoothing kind_;
    int spans_ = 0;
    Vec2 first_, last_;
    // Catmull-Rom: per span the power-basis coefficients a + b s + c s^2 + d s^3.
    std::vector<Vec2> cubic_;
    // B-spline: control points, their derivative's control points, the knots.
    std::vector<Vec2> control_, derivative_control_;
    std::vector<double> knots_;
    int degree_ = 0;
};

// Euclidean distance from q to the segment a-b (a point when a == b).
double segment_distance(Vec2 q, Vec2 a, Vec2 b);

// Distance from a point to a smooth profile curve: nearest point of a dense
// polyline over the curve (kSamplesPerSpan per span), refined on the curve
// itself by a golden-section search around it, so the result is the true
// distance to well below the chord error of the dense polyline. Only the
// part of the curve between global parameters (span + s) `from` and `to` is
// searched, which keeps a measurement over a whole mesh linear in its size.
class CurveDistance {
public:
    static constexpr int kSamplesPerSpan = 256;
    explicit CurveDistance(const ProfileCurve& curve);
    double operator()(Vec2 q, double from, double to) const;
    // The smallest radius (x) among the dense samples: a smooth curve may dip
    // below the axis although its points do not.
    double min_radius() const;

private:
    double distance_at(Vec2 q, double g) const;

    const ProfileCurve& curve_;
    std::vector<Vec2> dense_;   // spans * kSamplesPerSpan + 1 points
};

}  // namespace meshtex::uv
