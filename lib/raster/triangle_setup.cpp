// Triangle setup for one tile (raster.md, "Edge functions and the top-left
// rule"; Pineda 1988; D3D11 functional spec, 3.4.2 "Rasterization Rules").
// Coverage comes from the snapped integer vertices alone, so it is exact and
// the same for every triangle sharing an edge; interpolation comes from the
// exact vertex positions, so attributes do not carry the 1/512 px snapping
// error, which grazing planes magnify into whole texels.
#include "viewport.h"

#include <algorithm>
#include <cassert>

namespace meshtex::raster::detail {

namespace {

struct Corners {
    const ScreenVertex* v[3];
    double b1[3], b2[3];
    uint32_t triangle;
};

Corners corners_of(const Binning& binning, uint32_t entry) {
    Corners c;
    if (entry & kClippedEntry) {
        const ClippedTriangle& t = binning.clipped[entry & ~kClippedEntry];
        for (int k = 0; k < 3; ++k) c.v[k] = &t.v[k], c.b1[k] = t.b1[k], c.b2[k] = t.b2[k];
        c.triangle = t.triangle;
    } else {
        const uint32_t* index = binning.indices + size_t(entry) * 3;
        for (int k = 0; k < 3; ++k) c.v[k] = &binning.vertices[index[k]], c.b1[k] = k == 1, c.b2[k] = k == 2;
        c.triangle = entry;
    }
    return c;
}

// y down, triangle wound so that E_01(p2) > 0: an edge is top-left when it
// goes up, or is horizontal and goes right (raster.md). Other edges need
// E > 0, i.e. E - 1 >= 0 in integers.
int64_t fill_rule_bias(const ScreenVertex& i, const ScreenVertex& j) {
    int64_t dy = int64_t(j.sy) - i.sy, dx = int64_t(j.sx) - i.sx;
    return dy < 0 || (dy == 0 && dx > 0) ? 0 : -1;
}

// Pixel geometry of the plane fit: origin, edge vectors and 1/det.
struct PlaneFrame {
    double x0, y0, d1x, d1y, d2x, d2y, inv_det, cx, cy;
};

Plane fit(const PlaneFrame& g, double f0, double f1, double f2) {
    Plane p;
    p.dx = ((f1 - f0) * g.d2y - (f2 - f0) * g.d1y) * g.inv_det;
    p.dy = ((f2 - f0) * g.d1x - (f1 - f0) * g.d2x) * g.inv_det;
    p.at = f0 + p.dx * g.cx + p.dy * g.cy;
    return p;
}

// Exact positions unless snapping changed the triangle a lot (slivers lose
// or flip their area): then the snapped one, whose weights at the centres it
// covers never extrapolate far.
PlaneFrame plane_frame(const ScreenVertex* const (&v)[3], int64_t snapped_det, int x0, int y0) {
    auto frame = [&](double ax, double ay, double bx, double by, double cx, double cy) {
        return PlaneFrame{ax, ay, bx - ax, by - ay, cx - ax, cy - ay, 0, x0 + 0.5 - ax, y0 + 0.5 - ay};
    };
    PlaneFrame g = frame(v[0]->x, v[0]->y, v[1]->x, v[1]->y, v[2]->x, v[2]->y);
    double det = g.d1x * g.d2y - g.d1y * g.d2x;
    double snapped = double(snapped_det) / double(kSubPixel * kSubPixel);
    if (!(det / snapped >= 0.5)) {
        constexpr double s = 1.0 / kSubPixel;
        g = frame(v[0]->sx * s, v[0]->sy * s, v[1]->sx * s, v[1]->sy * s, v[2]->sx * s, v[2]->sy * s);
        det = snapped;
    }
    g.inv_det = 1 / det;
    return g;
}

}  // namespace

bool setup_triangle(const Binning& binning, uint32_t entry, size_t tile, TriangleSetup& s) {
    Corners c = corners_of(binning, entry);
    const ScreenVertex *a = c.v[0], *b = c.v[1], *d = c.v[2];
    int64_t det = (int64_t(b->sx) - a->sx) * (int64_t(d->sy) - a->sy) - (int64_t(b->sy) - a->sy) * (int64_t(d->sx) - a->sx);
    assert(det != 0);   // binning culls zero area
    s.front_facing = det > 0;
    if (det < 0) std::swap(b, d);   // so that E_01(p2) > 0

    // The triangle's pixel centres within the tile.
    int tx = int(tile % size_t(binning.tiles_x)), ty = int(tile / size_t(binning.tiles_x));
    int64_t lo_x = std::min({a->sx, b->sx, d->sx}), hi_x = std::max({a->sx, b->sx, d->sx});
    int64_t lo_y = std::min({a->sy, b->sy, d->sy}), hi_y = std::max({a->sy, b->sy, d->sy});
    s.x0 = int(std::max<int64_t>((lo_x + kSubPixel / 2 - 1) >> kSubPixelBits, tx * kTileSize));
    s.y0 = int(std::max<int64_t>((lo_y + kSubPixel / 2 - 1) >> kSubPixelBits, ty * kTileSize));
    s.x1 = int(std::min<int64_t>((hi_x - kSubPixel / 2) >> kSubPixelBits, std::min(binning.width, (tx + 1) * kTileSize) - 1));
    s.y1 = int(std::min<int64_t>((hi_y - kSubPixel / 2) >> kSubPixelBits, std::min(binning.height, (ty + 1) * kTileSize) - 1));
    if (s.x0 > s.x1 || s.y0 > s.y1) return false;

    // Edge k is opposite vertex k: E_ij(p) = (xj - xi)(py - yi) - (yj - yi)(px - xi).
    const ScreenVertex* ordered[3] = {a, b, d};
    const int64_t px = int64_t(s.x0) * kSubPixel + kSubPixel / 2, py = int64_t(s.y0) * kSubPixel + kSubPixel / 2;
    const int64_t w = s.x1 - s.x0, h = s.y1 - s.y0;
    s.inside = true;
    for (int k = 0; k < 3; ++k) {
        const ScreenVertex &i = *ordered[(k + 1) % 3], &j = *ordered[(k + 2) % 3];
        int64_t dx = int64_t(j.sx) - i.sx, dy = int64_t(j.sy) - i.sy;
        s.step_x[k] = -dy * kSubPixel;
        s.step_y[k] = dx * kSubPixel;
        s.edge[k] = dx * (py - i.sy) - dy * (px - i.sx) + fill_rule_bias(i, j);
        // The affine edge function's extremes over the rectangle are at corners.
        int64_t span_x = s.step_x[k] * w, span_y = s.step_y[k] * h;
        int64_t most = s.edge[k] + std::max<int64_t>(span_x, 0) + std::max<int64_t>(span_y, 0);
        int64_t least = s.edge[k] + std::min<int64_t>(span_x, 0) + std::min<int64_t>(span_y, 0);
        if (most < 0) return false;
        s.inside = s.inside && least >= 0;
    }

    PlaneFrame g = plane_frame(c.v, det, s.x0, s.y0);
    const ScreenVertex* const* v = c.v;
    s.q = fit(g, v[0]->q, v[1]->q, v[2]->q);
    s.b1 = fit(g, c.b1[0] * v[0]->q, c.b1[1] * v[1]->q, c.b1[2] * v[2]->q);
    s.b2 = fit(g, c.b2[0] * v[0]->q, c.b2[1] * v[1]->q, c.b2[2] * v[2]->q);
    s.z = fit(g, v[0]->z, v[1]->z, v[2]->z);
    s.triangle = c.triangle;
    return true;
}

}  // namespace meshtex::raster::detail
