// Internal: the one encoding every normal map of this module uses.
#pragma once

#include <meshtex/core.h>

namespace meshtex::normalmap {

// n * 0.5 + 0.5 per channel; for bits 8 and 16 rounded to the nearest of
// 2^bits - 1 levels (values are positive, so truncating e * L + 0.5 rounds).
inline void encode_normal(Vec3 n, int bits, float* out) {
    const float levels = bits == 8 ? 255.0f : bits == 16 ? 65535.0f : 0.0f;
    const double v[3] = {n.x, n.y, n.z};
    for (int c = 0; c < 3; ++c) {
        float e = float(v[c] * 0.5 + 0.5);
        out[c] = levels > 0 ? float(int(e * levels + 0.5f)) / levels : e;
    }
}

}  // namespace meshtex::normalmap
