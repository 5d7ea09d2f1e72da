// Internal: the filters of normalmap.h as per-position stencils along one
// axis, borders included, so the row loops never test for edges.
#pragma once

#include <meshtex/normalmap.h>

#include <vector>

namespace meshtex::normalmap {

// One stencil at one position: absolute texel indices and their weights.
struct Taps {
    int count = 0;
    int index[5] = {};
    float weight[5] = {};
};

// A stencil for every position of an axis of n texels, and the pattern the
// interior positions share (offsets from the position), which the loops run
// without gathering.
struct AxisStencil {
    std::vector<Taps> at;        // n entries
    int margin = 0;              // positions [margin, n - margin) use `interior`
    Taps interior;               // index[] holds offsets
};

// The derivative along an axis: Forward, Central or Central4 as named; Sobel
// and Scharr differentiate with Central. Clamp uses one-sided stencils of the
// same order at the ends, exact on a ramp.
AxisStencil derivative_stencil(Filter filter, Wrap wrap, int n);

// The smoothing across the derivative: (1 2 1)/4 for Sobel, (3 10 3)/16 for
// Scharr, the identity otherwise. Clamp replicates the edge texel.
AxisStencil smoothing_stencil(Filter filter, Wrap wrap, int n);

}  // namespace meshtex::normalmap
