// meshtex texture: sampling images at UV coordinates. Point samplers
// (nearest, bilinear, bicubic) with repeat / clamp / mirror wrap, in the
// texel convention of DESIGN.md: texel (i, j), row j counted from the top,
// has its centre at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H, so sampling at
// a texel centre returns that texel's value under every filter.
#pragma once

#include <meshtex/core.h>

namespace meshtex::texture {

enum class Filter {
    Nearest,    // the texel whose square contains the point
    Bilinear,   // the 2 x 2 texels around the point, linear in each axis
    // The 4 x 4 texels around the point, Keys' cubic convolution with
    // a = -0.5 (Catmull-Rom): interpolating, C1, and exact for polynomials up
    // to degree 2 (Keys 1981, "Cubic convolution interpolation for digital
    // image processing"). Overshoots at steps, so results may leave the range
    // of the texels.
    Bicubic,
};

// What texel index outside [0, n) stands for. Applied to texel indices, as
// OpenGL's wrap modes are, so a filter's footprint wraps texel by texel.
enum class Wrap {
    Repeat,   // i mod n: the image tiles, u = 0 and u = 1 meet
    Clamp,    // the edge texel extends outward
    Mirror,   // the image reflects at each edge (period 2n, edge texels doubled)
};

struct Sampler {
    Filter filter = Filter::Bilinear;
    Wrap wrap = Wrap::Repeat;
};

// The texel index that index `i` (any finite value, as a double so that
// huge UVs cannot overflow an int) stands for in an axis of `n` > 0 texels.
int wrap_index(double i, int n, Wrap wrap);

// The value of `channel` of `image` at `uv` (OBJ convention, origin at the
// bottom left), in double. Preconditions (asserted): the image is not empty,
// 0 <= channel < image.channels, uv is finite. Cost: 1, 4 or 16 texel reads.
double sample(const Image& image, Vec2 uv, int channel, const Sampler& sampler);

}  // namespace meshtex::texture
