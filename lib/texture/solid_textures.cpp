// The built-in solid textures: marble (Perlin 1985), wood rings, granite
// (RenderMan Companion) and a 3D checkerboard, each filtered over a
// footprint (see solid.h).
#include <meshtex/solid.h>

#include <cassert>
#include <cmath>

namespace meshtex::texture {

double marble(Vec3 p, const MarbleOptions& o, double footprint) {
    FractalOptions fractal{o.octaves, 2, 0.5};
    double t = turbulence(p * o.scale, fractal, footprint * o.scale);
    double s = o.frequency * p.x + o.distortion * t;
    if (!(footprint > 0)) return stripes(s);
    double width = o.frequency * footprint + o.distortion * turbulence_width(fractal, footprint * o.scale);
    return stripes(s, width);
}

double wood(Vec3 p, const WoodOptions& o, double footprint) {
    FractalOptions fractal{o.octaves, 2, 0.5};
    double r = std::sqrt(p.x * p.x + p.y * p.y);
    double s = o.frequency * r + o.distortion * fbm(p * o.scale, fractal, footprint * o.scale);
    if (!(footprint > 0)) return filtered_frac(s, 0);
    // The radius changes by at most the footprint.
    double width = o.frequency * footprint + o.distortion * fbm_width(fractal, footprint * o.scale);
    return filtered_frac(s, width);
}

double granite(Vec3 p, const GraniteOptions& o, double footprint) {
    // |0.5 - (0.5 + 0.5 n)| / f = 0.5 |n| / f: half a turbulence at 4 p.
    double scale = 4 * o.scale;
    return 0.5 * turbulence(p * scale, {o.octaves, 2, 0.5}, footprint * scale);
}

// The square wave (-1)^floor(t) averaged over [t - w/2, t + w/2]. Its integral
// G(t) is a triangle wave of period 2 (frac(t) on even cells, 1 - frac(t) on
// odd ones), so the mean is (G(t + w/2) - G(t - w/2)) / w.
static double filtered_square(double t, double w) {
    double b = t - 2 * std::floor(0.5 * t);   // phase in [0, 2)
    // A box inside one cell sees a constant: keep the value exact.
    if (!(w > 1e-12) || std::floor(b - 0.5 * w) == std::floor(b + 0.5 * w)) return std::floor(b) == 0 ? 1.0 : -1.0;
    auto G = [](double s) {
        double c = s - 2 * std::floor(0.5 * s);
        return c < 1 ? c : 2 - c;
    };
    return (G(b + 0.5 * w) - G(b - 0.5 * w)) / w;
}

double checker(Vec3 p, const CheckerOptions& o, double footprint) {
    assert(o.size > 0);
    double w = footprint > 0 ? footprint / o.size : 0;
    // The parity of the cell index sum is the product of three square waves,
    // and a box filter over a cube is separable.
    double s = filtered_square(p.x / o.size, w) * filtered_square(p.y / o.size, w) *
               filtered_square(p.z / o.size, w);
    return 0.5 + 0.5 * s;
}

}  // namespace meshtex::texture
