// Fractal sums of Perlin noise (fBm and Perlin's 1985 turbulence) with
// frequency clamping after Peachey (Ebert et al., "Texturing & Modeling: A
// Procedural Approach", ch. 2): octaves above the footprint's Nyquist limit
// fade out over one octave and are replaced by their mean.
#include <meshtex/solid.h>

#include <cassert>
#include <cmath>

namespace meshtex::texture {

namespace {

[[maybe_unused]] bool valid(const FractalOptions& o) {
    return o.octaves >= 0 && o.octaves <= 30 && o.lacunarity >= 1 && std::isfinite(o.lacunarity) &&
           std::isfinite(o.gain);
}

// Sums gain^i (w_i f(n_i) + (1 - w_i) mean) in octave order. With
// lacunarity >= 1 frequencies never fall, so once a weight reaches 0 every
// later octave is its mean alone and needs no noise.
template <class Shape>
double fractal_sum(Vec3 p, const FractalOptions& o, double footprint, double mean, Shape shape) {
    assert(valid(o));
    double sum = 0, amplitude = 1, frequency = 1;
    int i = 0;
    for (; i < o.octaves; ++i) {
        double w = octave_weight(frequency, footprint);
        if (w <= 0) break;
        double n = shape(perlin_noise(p * frequency + octave_offset(i)));
        // Weight 1 adds exactly the unclamped term, so footprint 0 is the plain sum.
        sum += w >= 1 ? amplitude * n : amplitude * (w * n + (1 - w) * mean);
        amplitude *= o.gain;
        frequency *= o.lacunarity;
    }
    if (mean != 0)
        for (; i < o.octaves; ++i) {
            sum += amplitude * mean;
            amplitude *= o.gain;
        }
    return sum;
}

}  // namespace

Vec3 octave_offset(int octave) {
    // Fractional parts of multiples of irrationals (1 - 1/phi, 1 - 1/sqrt 2,
    // 1 - sqrt 3 / 2) never return to the lattice: no two octaves share a zero.
    double i = octave;
    return {i * 0.3819660112501051, i * 0.2928932188134524, i * 0.1339745962155614};
}

double octave_weight(double frequency, double footprint) {
    if (!(footprint > 0)) return 1;
    // 2 (c - f) / c with c = 0.5 / footprint.
    return std::clamp(2 - 4 * frequency * footprint, 0.0, 1.0);
}

double fbm(Vec3 p, const FractalOptions& options, double footprint) {
    return fractal_sum(p, options, footprint, 0.0, [](double n) { return n; });
}

double turbulence(Vec3 p, const FractalOptions& options, double footprint) {
    return fractal_sum(p, options, footprint, kPerlinMeanAbs, [](double n) { return std::abs(n); });
}

// The slope part of the kept octaves and the spread of the dropped ones,
// taken as independent (root sum of squares). A uniform spread of width W
// has standard deviation W / sqrt(12).
static double fractal_width(const FractalOptions& o, double footprint, double octave_std) {
    assert(valid(o));
    if (!(footprint > 0)) return 0;
    double slopes = 0, spread = 0, amplitude = 1, frequency = 1;
    for (int i = 0; i < o.octaves; ++i) {
        double w = octave_weight(frequency, footprint);
        double slope = amplitude * frequency * w, dropped = amplitude * (1 - w);
        slopes += slope * slope;
        spread += dropped * dropped;
        amplitude *= o.gain;
        frequency *= o.lacunarity;
    }
    double a = kPerlinRmsGradient * footprint, b = std::sqrt(12.0) * octave_std;
    // An infinite footprint keeps no octave: avoid inf * 0.
    double kept = slopes > 0 ? a * a * slopes : 0.0;
    return std::sqrt(kept + b * b * spread);
}

double fbm_width(const FractalOptions& options, double footprint) {
    return fractal_width(options, footprint, kPerlinStd);
}

double turbulence_width(const FractalOptions& options, double footprint) {
    return fractal_width(options, footprint, kPerlinStdAbs);
}

}  // namespace meshtex::texture
