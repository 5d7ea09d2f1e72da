// Analytic box filters of the periodic profiles that solid textures are
// made of (sine stripes, the ring sawtooth), over the width of their
// argument: the integral of the profile across the box divided by its width.
#include <meshtex/solid.h>

#include <cmath>
#include <numbers>

namespace meshtex::texture {

static double box_sinc(double width) {
    // Mean of sin over a box of this width around a, relative to sin(a):
    // sin(t) / t with t = width / 2. Past the first zero the box's negative
    // lobe would invert the stripes' contrast; we fade to grey instead.
    double t = width / 2;
    return t < std::numbers::pi ? std::sin(t) / t : 0.0;
}

double filtered_sin(double a, double width) {
    if (!(width > 0)) return std::sin(a);
    return std::sin(a) * box_sinc(width);
}

double filtered_cos(double a, double width) {
    if (!(width > 0)) return std::cos(a);
    return std::cos(a) * box_sinc(width);
}

double filtered_frac(double a, double width) {
    // The sawtooth is periodic, so filter its phase b in [0, 1): the integral
    // F(t) = floor(t) / 2 + frac(t)^2 / 2 then stays small and the difference
    // loses only eps / width.
    double b = a - std::floor(a);
    // Within one tooth the sawtooth is linear: its mean is the centre value.
    if (!(width > 1e-12) || (b - 0.5 * width >= 0 && b + 0.5 * width < 1)) return b;
    auto F = [](double t) {
        double f = std::floor(t), r = t - f;
        return 0.5 * f + 0.5 * r * r;
    };
    return (F(b + 0.5 * width) - F(b - 0.5 * width)) / width;
}

double stripes(double s, double width) {
    constexpr double pi = std::numbers::pi;
    return 0.5 + 0.5 * filtered_sin(pi * s, pi * width);
}

}  // namespace meshtex::texture
