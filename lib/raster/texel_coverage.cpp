// Texel coverage: the centre pass is the shared texel scanner's top-left
// rule (meshtex/texel_scan.h), the conservative pass an
// exact clip of each texel square against the triangle.
#include <meshtex/raster.h>
#include <meshtex/texel_scan.h>

#include "polygon_clip.h"

#include <algorithm>
#include <cmath>

namespace meshtex::raster {

namespace {

// Texel coordinates safe to clip and to turn into indices: the scanner's own limit.
bool finite_and_sane(const TexelTriangle& t) {
    for (Vec2 p : t.p)
        if (!(std::abs(p.x) < kTopLeftLimit && std::abs(p.y) < kTopLeftLimit)) return false;
    return true;
}

// The scanner's sink: a centre goes to the first triangle that holds it.
struct CentreOwner {
    const TexelTriangle& t;
    uint32_t id;
    TexelCoverage& out;

    void cover_span(int row, int column, int64_t length) {
        TexelSample* s = &out.texels[size_t(row) * size_t(out.width) + size_t(column)];
        for (int x = column; x < column + length; ++x, ++s) {
            if (s->coverage == Coverage::Centre) {
                ++out.overlapping_centres;   // an earlier (smaller) id keeps it
                continue;
            }
            // Ownership comes from the snapped vertices, the weights from
            // the exact ones, so they reproduce the centre exactly.
            Barycentric b = barycentric(t, {x + 0.5, row + 0.5});
            *s = {id, float(b.b1), float(b.b2), Coverage::Centre};
        }
    }
};

void centre_pass(const std::vector<TexelTriangle>& triangles, TexelCoverage& out) {
    const TexelScan scan{out.width, out.height, EdgeRule::TopLeft, TexelWrap::Clip};
    for (uint32_t id = 0; id < triangles.size(); ++id) {
        CentreOwner owner{triangles[id], id, out};
        if (scan_texel_centres(triangles[id].p, scan, owner) != TexelScanResult::Scanned) ++out.degenerate_triangles;
    }
}

// Not shared with uv's chart_footprint: that marks squares merely touched, this weighs overlap areas.
void conservative_pass(const std::vector<TexelTriangle>& triangles, TexelCoverage& out) {
    std::vector<double> best_area(out.texels.size(), 0.0);
    for (uint32_t id = 0; id < triangles.size(); ++id) {
        const TexelTriangle& t = triangles[id];
        if (!finite_and_sane(t)) continue;
        double lo_x = std::min({t.p[0].x, t.p[1].x, t.p[2].x}), hi_x = std::max({t.p[0].x, t.p[1].x, t.p[2].x});
        double lo_y = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), hi_y = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
        int x0 = std::max(0, int(std::floor(lo_x))), x1 = std::min(out.width - 1, int(std::floor(hi_x)));
        int y0 = std::max(0, int(std::floor(lo_y))), y1 = std::min(out.height - 1, int(std::floor(hi_y)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                size_t index = size_t(y) * size_t(out.width) + size_t(x);
                TexelSample& s = out.texels[index];
                if (s.coverage == Coverage::Centre) continue;
                Overlap overlap = clip_square(t, x, y);
                // Strictly larger, so the smaller id keeps a tie.
                if (!(overlap.area > best_area[index])) continue;
                Barycentric b = barycentric(t, overlap.centroid);
                if (!b.valid) continue;
                best_area[index] = overlap.area;
                s = {id, float(b.b1), float(b.b2), Coverage::Conservative};
            }
    }
}

}  // namespace

TexelCoverage rasterize(const std::vector<TexelTriangle>& triangles, int width, int height, bool conservative) {
    TexelCoverage out;
    out.width = std::max(width, 0);
    out.height = std::max(height, 0);
    out.texels.assign(size_t(out.width) * size_t(out.height), TexelSample{});
    if (out.texels.empty()) return out;
    centre_pass(triangles, out);
    if (conservative) conservative_pass(triangles, out);
    return out;
}

}  // namespace meshtex::raster
