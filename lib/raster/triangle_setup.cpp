// Triangle setup for one tile.
// Coverage (Pineda 1988, "A Parallel Algorithm for Polygon Rasterization";
// D3D11 functional spec 3.4.2, "Rasterization Rules") comes from the snapped
// integer vertices alone, so it is exact and the same for every triangle
// sharing an edge.
// Interpolation comes from the submitted triangle's clip-space corners, in 2D
// homogeneous coordinates (Olano and Greer 1997, "Triangle scan conversion
// using 2D homogeneous coordinates"): with columns c_i = (x_i, y_i, w_i), a
// point of the triangle seen at NDC n = (nx, ny) is w (nx, ny, 1) = M b, so
// b_i / w = (M^-1 (nx, ny, 1))_i is affine in the pixel, and 1/w is their
// sum. These planes do not depend on clipping or snapping: pieces of a
// clipped triangle interpolate exactly like the whole would, and grazing
// planes do not magnify the 1/512 px snapping error into texels.
#include "viewport.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::raster::detail {

namespace {

struct Source {
    ScreenVertex v[3];
    uint32_t triangle;
};

Source source_of(const Binning& binning, uint32_t entry) {
    if (entry & kClippedEntry) {
        const ClippedTriangle& t = binning.clipped[entry & ~kClippedEntry];
        return {{t.v[0], t.v[1], t.v[2]}, t.triangle};
    }
    const uint32_t* index = binning.indices + size_t(entry) * 3;
    return {{binning.vertices[index[0]], binning.vertices[index[1]], binning.vertices[index[2]]}, entry};
}

// y down, triangle wound so that E_01(p2) > 0: an edge is top-left when it
// goes up, or is horizontal and goes right (D3D11's rule). Other edges need
// E > 0, i.e. E - 1 >= 0 in integers.
int64_t fill_rule_bias(const ScreenVertex& i, const ScreenVertex& j) {
    int64_t dy = int64_t(j.sy) - i.sy, dx = int64_t(j.sx) - i.sx;
    return dy < 0 || (dy == 0 && dx > 0) ? 0 : -1;
}

// The pixels of `tile` inside the triangle's bounding box (pixel x has its
// centre at 256 x + 128 in fixed point); false if there are none.
bool pixel_rect(const Binning& binning, const ScreenVertex (&v)[3], size_t tile, TriangleSetup& s) {
    const int tx = int(tile % size_t(binning.tiles_x)), ty = int(tile / size_t(binning.tiles_x));
    const int64_t lo_x = std::min({v[0].sx, v[1].sx, v[2].sx}), hi_x = std::max({v[0].sx, v[1].sx, v[2].sx});
    const int64_t lo_y = std::min({v[0].sy, v[1].sy, v[2].sy}), hi_y = std::max({v[0].sy, v[1].sy, v[2].sy});
    const int64_t half = kSubPixel / 2;
    s.x0 = int(std::max<int64_t>((lo_x + half - 1) >> kSubPixelBits, tx * kTileSize));
    s.y0 = int(std::max<int64_t>((lo_y + half - 1) >> kSubPixelBits, ty * kTileSize));
    s.x1 = int(std::min<int64_t>((hi_x - half) >> kSubPixelBits, std::min(binning.width, (tx + 1) * kTileSize) - 1));
    s.y1 = int(std::min<int64_t>((hi_y - half) >> kSubPixelBits, std::min(binning.height, (ty + 1) * kTileSize) - 1));
    return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// Edge k is opposite vertex k: E_ij(p) = (xj - xi)(py - yi) - (yj - yi)(px - xi)
// at the centre of pixel (x0, y0), biased by the fill rule. Every product
// fits int64 (viewport.h). False if the rectangle is wholly outside an edge;
// `inside` tells whether it is wholly inside all three.
bool edge_functions(const ScreenVertex (&v)[3], TriangleSetup& s) {
    const int64_t px = int64_t(s.x0) * kSubPixel + kSubPixel / 2, py = int64_t(s.y0) * kSubPixel + kSubPixel / 2;
    const int64_t w = s.x1 - s.x0, h = s.y1 - s.y0;
    s.inside = true;
    for (int k = 0; k < 3; ++k) {
        const ScreenVertex &i = v[(k + 1) % 3], &j = v[(k + 2) % 3];
        const int64_t dx = int64_t(j.sx) - i.sx, dy = int64_t(j.sy) - i.sy;
        s.step_x[k] = -dy * kSubPixel;
        s.step_y[k] = dx * kSubPixel;
        s.edge[k] = dx * (py - i.sy) - dy * (px - i.sx) + fill_rule_bias(i, j);
        // An affine function's extremes over a rectangle are at its corners.
        const int64_t span_x = s.step_x[k] * w, span_y = s.step_y[k] * h;
        if (s.edge[k] + std::max<int64_t>(span_x, 0) + std::max<int64_t>(span_y, 0) < 0) return false;
        s.inside = s.inside && s.edge[k] + std::min<int64_t>(span_x, 0) + std::min<int64_t>(span_y, 0) >= 0;
    }
    return true;
}

// Planes of b1/w, b2/w, 1/w and z/w over the pixels from the rows of M^-1
// (cofactors: row i = c_j x c_k / det).
}  // namespace

void setup_planes(const Binning& binning, TriangleSetup& s) {
    const uint32_t* index = binning.indices + size_t(s.triangle) * 3;
    const ClipPosition* p[3] = {&binning.positions[index[0]], &binning.positions[index[1]], &binning.positions[index[2]]};
    Vec3 c[3], r[3];
    for (int i = 0; i < 3; ++i) c[i] = {p[i]->x, p[i]->y, p[i]->w};
    for (int i = 0; i < 3; ++i) r[i] = cross(c[(i + 1) % 3], c[(i + 2) % 3]);
    const double inv_det = 1 / dot(c[0], r[0]);
    if (!std::isfinite(inv_det)) {
        // The triangle's plane holds the eye: it projects to a line, and only
        // snapping gave it pixels. Flat weights keep them finite.
        s.q = {1, 0, 0}, s.b1 = {1.0 / 3, 0, 0}, s.b2 = {1.0 / 3, 0, 0}, s.z = {0, 0, 0};
        return;
    }
    // NDC of pixel (x, y)'s centre: nx = (2 x + 1) / W - 1, ny = 1 - (2 y + 1) / H.
    const double sx = 2.0 / binning.width, sy = -2.0 / binning.height;
    const double nx0 = (s.x0 + 0.5) * sx - 1, ny0 = 1 + (s.y0 + 0.5) * sy;
    // f/w = l . (nx, ny, 1) with l = sum f_i r_i / det; spelled out per plane,
    // as the compiler may not drop the products by 0 and 1 (IEEE rules).
    auto plane = [&](Vec3 l) { return Plane{l.x * nx0 + l.y * ny0 + l.z, l.x * sx, l.y * sy}; };
    s.q = plane((r[0] + r[1] + r[2]) * inv_det);
    s.b1 = plane(r[1] * inv_det);
    s.b2 = plane(r[2] * inv_det);
    s.z = plane((r[0] * p[0]->z + r[1] * p[1]->z + r[2] * p[2]->z) * inv_det);
}

bool setup_triangle(const Binning& binning, uint32_t entry, size_t tile, TriangleSetup& s) {
    Source src = source_of(binning, entry);
    ScreenVertex(&v)[3] = src.v;
    const int64_t det = (int64_t(v[1].sx) - v[0].sx) * (int64_t(v[2].sy) - v[0].sy) -
                        (int64_t(v[1].sy) - v[0].sy) * (int64_t(v[2].sx) - v[0].sx);
    assert(det != 0);   // binning culls zero area
    s.front_facing = det < 0;   // counter-clockwise in NDC: y up flips the sign
    if (det < 0) std::swap(v[1], v[2]);   // so that E_01(p2) > 0
    s.triangle = src.triangle;
    return pixel_rect(binning, v, tile, s) && edge_functions(v, s);
}

}  // namespace meshtex::raster::detail
