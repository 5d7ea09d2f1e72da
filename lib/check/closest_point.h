// The point of a triangle closest to a point, in plain double arithmetic:
// shared by the surface distances and the UV comparison of module check.
#pragma once

#include <meshtex/core.h>

#include <array>

namespace meshtex::diff {

// The point of triangle abc closest to p, as barycentric weights (the
// regions of Ericson, Real-Time Collision Detection, 5.1.5). abc must have
// area: a degenerate triangle can reach the interior case's zero division.
inline std::array<double, 3> closest_weights(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const double denom = 1 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return {1 - v - w, v, w};
}

// The distance from p to triangle abc (which must have area).
inline double triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
    const std::array<double, 3> w = closest_weights(p, a, b, c);
    return length(p - (a * w[0] + b * w[1] + c * w[2]));
}

}  // namespace meshtex::diff
