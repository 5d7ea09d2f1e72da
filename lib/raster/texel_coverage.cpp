// Texel coverage: Pineda's half-space test in integer fixed point with the
// top-left rule for the centre pass (raster.md, section 1), and an exact
// clip of each texel square against the triangle for the conservative pass.
#include <meshtex/raster.h>

#include "polygon_clip.h"

#include <algorithm>
#include <cmath>

namespace meshtex::raster {

namespace {

constexpr int kSubTexelBits = 8;
constexpr double kSubTexel = 1 << kSubTexelBits;

struct Fixed {
    int64_t x, y;
};

Fixed snap(Vec2 p) { return {std::llround(p.x * kSubTexel), std::llround(p.y * kSubTexel)}; }

// E_ij(p) = (xj - xi)(py - yi) - (yj - yi)(px - xi): exact in 64 bits, as
// coordinates stay below 4e6 texels (2^30 in fixed point), so products of
// differences stay below 2^62.
int64_t edge(Fixed i, Fixed j, Fixed p) { return (j.x - i.x) * (p.y - i.y) - (j.y - i.y) * (p.x - i.x); }

// With y down and the triangle wound so that E_01(p2) > 0, a centre on a
// top or left edge is inside, one on any other edge is not.
bool top_left(Fixed i, Fixed j) { return j.y - i.y < 0 || (j.y == i.y && j.x - i.x > 0); }

// Texel coordinates safe to snap and to turn into indices.
bool finite_and_sane(const TexelTriangle& t) {
    for (Vec2 p : t.p)
        if (!(std::abs(p.x) < 4e6 && std::abs(p.y) < 4e6)) return false;
    return true;
}

void centre_pass(const std::vector<TexelTriangle>& triangles, TexelCoverage& out) {
    for (uint32_t id = 0; id < triangles.size(); ++id) {
        const TexelTriangle& t = triangles[id];
        if (!finite_and_sane(t)) {
            ++out.degenerate_triangles;
            continue;
        }
        Fixed v[3] = {snap(t.p[0]), snap(t.p[1]), snap(t.p[2])};
        int64_t area = edge(v[0], v[1], v[2]);
        if (area < 0) std::swap(v[1], v[2]), area = -area;
        if (area == 0) {
            ++out.degenerate_triangles;
            continue;
        }
        // Non-top-left edges need E > 0, i.e. E - 1 >= 0 in integers.
        int64_t bias[3] = {top_left(v[1], v[2]) ? 0 : -1, top_left(v[2], v[0]) ? 0 : -1, top_left(v[0], v[1]) ? 0 : -1};
        double lo_x = std::min({t.p[0].x, t.p[1].x, t.p[2].x}), hi_x = std::max({t.p[0].x, t.p[1].x, t.p[2].x});
        double lo_y = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), hi_y = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
        int x0 = std::max(0, int(std::floor(lo_x - 0.5))), x1 = std::min(out.width - 1, int(std::ceil(hi_x - 0.5)));
        int y0 = std::max(0, int(std::floor(lo_y - 0.5))), y1 = std::min(out.height - 1, int(std::ceil(hi_y - 0.5)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                Fixed p{int64_t(x) * (1 << kSubTexelBits) + (1 << (kSubTexelBits - 1)),
                        int64_t(y) * (1 << kSubTexelBits) + (1 << (kSubTexelBits - 1))};
                int64_t e0 = edge(v[1], v[2], p) + bias[0], e1 = edge(v[2], v[0], p) + bias[1],
                        e2 = edge(v[0], v[1], p) + bias[2];
                if ((e0 | e1 | e2) < 0) continue;
                TexelSample& s = out.texels[size_t(y) * size_t(out.width) + size_t(x)];
                if (s.coverage == Coverage::Centre) {
                    ++out.overlapping_centres;   // an earlier (smaller) id keeps it
                    continue;
                }
                // Ownership comes from the snapped vertices, the weights from
                // the exact ones, so they reproduce the centre exactly.
                Barycentric b = barycentric(t, {x + 0.5, y + 0.5});
                s = {id, float(b.b1), float(b.b2), Coverage::Centre};
            }
    }
}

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
