// Internal: the one encoding every normal map of this module uses.
#pragma once

#include <meshtex/core.h>

namespace meshtex::normalmap {

// The levels of an output depth: 2^bits - 1, or 0 for float (no rounding).
inline float quantisation_levels(int bits) { return bits == 8 ? 255.0f : bits == 16 ? 65535.0f : 0.0f; }

// An encoded value e = n * 0.5 + 0.5 rounded to the nearest of `levels`
// (> 0). e is positive, so truncating e * levels + 0.5 rounds, and unlike
// floor it vectorises.
inline float quantise(float e, float levels) { return float(int(e * levels + 0.5f)) / levels; }

// n * 0.5 + 0.5 per channel, quantised for bits 8 and 16.
inline void encode_normal(Vec3 n, int bits, float* out) {
    const float levels = quantisation_levels(bits);
    const double v[3] = {n.x, n.y, n.z};
    for (int c = 0; c < 3; ++c) {
        float e = float(v[c] * 0.5 + 0.5);
        out[c] = levels > 0 ? quantise(e, levels) : e;
    }
}

}  // namespace meshtex::normalmap
