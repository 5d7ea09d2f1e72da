// Internal: a texel square clipped against a triangle (Sutherland-Hodgman),
// and barycentric weights, in double.
#pragma once

#include <meshtex/raster.h>

namespace meshtex::raster {

struct Overlap {
    double area = 0;   // of texel square [x, x+1) x [y, y+1) inside the triangle
    Vec2 centroid;
};

Overlap clip_square(const TexelTriangle& triangle, int x, int y);

struct Barycentric {
    double b1 = 0, b2 = 0;
    bool valid = false;   // false for a triangle of zero area
};

Barycentric barycentric(const TexelTriangle& triangle, Vec2 p);

}  // namespace meshtex::raster
