// Smooth profile curves and distances to them (profile_curve.h).
#include "profile_curve.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::uv {

static double norm(Vec2 v) { return std::hypot(v.x, v.y); }

// Centripetal Catmull-Rom span from p1 to p2 as a cubic Hermite span: the
// non-uniform Catmull-Rom tangents (Barry and Goldman's pyramid written out)
// scaled by the span's knot interval, then converted to the power basis.
static void catmull_rom_span(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, Vec2* coefficients) {
    double dt0 = std::sqrt(norm(p1 - p0)), dt1 = std::sqrt(norm(p2 - p1)), dt2 = std::sqrt(norm(p3 - p2));
    Vec2 m1 = (p1 - p0) * (1 / dt0) - (p2 - p0) * (1 / (dt0 + dt1)) + (p2 - p1) * (1 / dt1);
    Vec2 m2 = (p2 - p1) * (1 / dt1) - (p3 - p1) * (1 / (dt1 + dt2)) + (p3 - p2) * (1 / dt2);
    m1 = m1 * dt1;
    m2 = m2 * dt1;
    coefficients[0] = p1;
    coefficients[1] = m1;
    coefficients[2] = (p2 - p1) * 3 - m1 * 2 - m2;
    coefficients[3] = (p1 - p2) * 2 + m1 + m2;
}

ProfileCurve::ProfileCurve(const std::vector<Vec2>& points, ProfileSmoothing kind)
    : kind_(kind), first_(points.front()), last_(points.back()) {
    assert(points.size() >= 2 && kind != ProfileSmoothing::None);
    int n = int(points.size());
    if (kind == ProfileSmoothing::CatmullRom) {
        spans_ = n - 1;
        cubic_.resize(4 * size_t(spans_));
        auto at = [&](int i) {   // the ends reflected: P[-1] = 2 P[0] - P[1]
            if (i < 0) return points[0] * 2 - points[1];
            if (i >= n) return points[n - 1] * 2 - points[n - 2];
            return points[i];
        };
        for (int k = 0; k < spans_; ++k) catmull_rom_span(at(k - 1), at(k), at(k + 1), at(k + 2), &cubic_[4 * k]);
        return;
    }
    // Clamped uniform knots: degree + 1 zeros, 1 .. n - degree - 1, degree + 1 copies of n - degree.
    degree_ = std::min(3, n - 1);
    spans_ = n - degree_;
    control_ = points;
    for (int i = 0; i < n + degree_ + 1; ++i) knots_.push_back(std::clamp(i - degree_, 0, spans_));
    // The derivative is a B-spline of degree - 1 over the inner knots (Piegl and Tiller, eq. 3.7).
    for (int i = 0; i + 1 < n; ++i)
        derivative_control_.push_back((points[i + 1] - points[i]) *
                                      (degree_ / (knots_[i + degree_ + 1] - knots_[i + 1])));
}

// de Boor's algorithm (The NURBS Book, A3.1 in triangular form) for the knot
// interval [knots[span + degree], knots[span + degree + 1]).
Vec2 ProfileCurve::de_boor(const std::vector<Vec2>& control, const double* knots, int degree, int span,
                           double t) const {
    Vec2 d[4];
    for (int r = 0; r <= degree; ++r) d[r] = control[span + r];
    int k = span + degree;
    for (int r = 1; r <= degree; ++r)
        for (int j = degree; j >= r; --j) {
            double left = knots[j + k - degree], right = knots[j + 1 + k - r];
            double alpha = (t - left) / (right - left);
            d[j] = d[j - 1] * (1 - alpha) + d[j] * alpha;
        }
    return d[degree];
}

Vec2 ProfileCurve::point(int span, double s) const {
    if (span == 0 && s == 0) return first_;
    if (span == spans_ - 1 && s == 1) return last_;
    if (kind_ == ProfileSmoothing::CatmullRom) {
        const Vec2* c = &cubic_[4 * size_t(span)];
        return c[0] + (c[1] + (c[2] + c[3] * s) * s) * s;
    }
    return de_boor(control_, knots_.data(), degree_, span, span + s);
}

Vec2 ProfileCurve::derivative(int span, double s) const {
    if (kind_ == ProfileSmoothing::CatmullRom) {
        const Vec2* c = &cubic_[4 * size_t(span)];
        return c[1] + (c[2] * 2 + c[3] * (3 * s)) * s;
    }
    // Knot spacing is 1, so d/ds = d/dt.
    return de_boor(derivative_control_, knots_.data() + 1, degree_ - 1, span, span + s);
}

double segment_distance(Vec2 q, Vec2 a, Vec2 b) {
    Vec2 ab = b - a, aq = q - a;
    double length2 = ab.x * ab.x + ab.y * ab.y;
    double t = length2 > 0 ? std::clamp((aq.x * ab.x + aq.y * ab.y) / length2, 0.0, 1.0) : 0.0;
    return norm(q - (a + ab * t));
}

CurveDistance::CurveDistance(const ProfileCurve& curve) : curve_(curve) {
    for (int span = 0; span < curve.spans(); ++span)
        for (int k = 0; k < kSamplesPerSpan; ++k) dense_.push_back(curve.point(span, double(k) / kSamplesPerSpan));
    dense_.push_back(curve.point(curve.spans() - 1, 1));
}

double CurveDistance::min_radius() const {
    double r = HUGE_VAL;
    for (Vec2 p : dense_) r = std::min(r, p.x);
    return r;
}

double CurveDistance::distance_at(Vec2 q, double g) const {
    int span = std::clamp(int(g), 0, curve_.spans() - 1);
    return norm(curve_.point(span, g - span) - q);
}

double CurveDistance::operator()(Vec2 q, double from, double to) const {
    const double step = 1.0 / kSamplesPerSpan;
    size_t first = size_t(std::max(0.0, std::floor(from / step)));
    size_t last = std::min(dense_.size() - 1, size_t(std::max(0.0, std::ceil(to / step))));
    size_t nearest = first;
    double best = HUGE_VAL;
    for (size_t k = first; k < last; ++k) {
        double d = segment_distance(q, dense_[k], dense_[k + 1]);
        if (d < best) best = d, nearest = k;
    }
    // Golden-section search for the closest curve point over the parameter
    // range of the nearest dense segment and its two neighbours.
    double lo = std::max(0.0, (double(nearest) - 1) * step);
    double hi = std::min(double(curve_.spans()), (double(nearest) + 2) * step);
    const double ratio = (std::sqrt(5.0) - 1) / 2;
    double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    double f1 = distance_at(q, x1), f2 = distance_at(q, x2);
    for (int iteration = 0; iteration < 32; ++iteration) {
        if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1;
            x1 = hi - ratio * (hi - lo), f1 = distance_at(q, x1);
        } else {
            lo = x1, x1 = x2, f1 = f2;
            x2 = lo + ratio * (hi - lo), f2 = distance_at(q, x2);
        }
    }
    return std::min({f1, f2, norm(dense_[nearest] - q), norm(dense_[std::min(nearest + 1, last)] - q)});
}

}  // namespace meshtex::uv
