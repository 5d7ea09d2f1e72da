// Texel coverage: the centre pass is the shared texel scanner's top-left
// rule (meshtex/texel_scan.h), the conservative pass an exact clip of each
// texel square against the triangle.
//
// Both passes run per band of kBandRows rows, in parallel: each texel's
// result depends only on the triangles over it, taken in id order, so a band
// that takes its triangles in id order computes exactly what one pass over
// the whole grid does, whatever the thread count. A band also writes every
// texel of its rows first, so the pages of a large grid are first touched
// (and zeroed by the kernel) by several threads, not one.
#include <meshtex/raster.h>
#include <meshtex/texel_scan.h>

#include "polygon_clip.h"

#include <algorithm>
#include <cmath>

namespace meshtex::raster {

namespace {

constexpr int kBandRows = 16;

// Texel coordinates safe to clip and to turn into indices: the scanner's own limit.
bool finite_and_sane(const TexelTriangle& t) {
    for (Vec2 p : t.p)
        if (!(std::abs(p.x) < kTopLeftLimit && std::abs(p.y) < kTopLeftLimit)) return false;
    return true;
}

struct RowRange {
    int first = 0, last = -1;   // empty when last < first
};

// The rows a sane triangle may reach in either pass: those of its bounding
// box, one more each side for the centre pass's snapping to 1/256 texel.
RowRange rows_of(const TexelTriangle& t, int height) {
    const double lo = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), hi = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
    return {std::max(0, int(std::floor(lo)) - 1), std::min(height - 1, int(std::floor(hi)) + 1)};
}

// The triangles that may reach each band, in id order (compressed rows:
// band b's are ids[begin[b]] to ids[begin[b + 1] - 1]).
struct BandBins {
    std::vector<size_t> begin;
    std::vector<uint32_t> ids;
};

BandBins bin_by_band(const std::vector<TexelTriangle>& triangles, int height) {
    const size_t bands = size_t((height + kBandRows - 1) / kBandRows);
    BandBins bins;
    bins.begin.assign(bands + 1, 0);
    auto for_each_band = [&](auto visit) {
        for (uint32_t id = 0; id < triangles.size(); ++id) {
            if (!finite_and_sane(triangles[id])) continue;   // both passes skip it
            const RowRange rows = rows_of(triangles[id], height);
            for (int b = rows.first / kBandRows; rows.first <= rows.last && b <= rows.last / kBandRows; ++b)
                visit(id, size_t(b));
        }
    };
    for_each_band([&](uint32_t, size_t b) { ++bins.begin[b + 1]; });
    for (size_t b = 0; b < bands; ++b) bins.begin[b + 1] += bins.begin[b];
    bins.ids.resize(bins.begin[bands]);
    std::vector<size_t> next(bins.begin.begin(), bins.begin.end() - 1);
    for_each_band([&](uint32_t id, size_t b) { bins.ids[next[b]++] = id; });
    return bins;
}

// One band's rows [row_begin, row_end) of the output.
struct Band {
    TexelCoverage& out;
    int row_begin, row_end;
    const uint32_t* ids;   // the band's triangles, in id order
    size_t count;
};

// The scanner's sink: a centre of the band goes to the first triangle that holds it.
struct CentreOwner {
    const TexelTriangle& t;
    uint32_t id;
    const Band& band;
    size_t& overlapping;

    bool row_done(int row) const { return row < band.row_begin || row >= band.row_end; }

    void cover_span(int row, int column, int64_t length) {
        TexelSample* s = &band.out.texels[size_t(row) * size_t(band.out.width) + size_t(column)];
        for (int x = column; x < column + length; ++x, ++s) {
            if (s->coverage == Coverage::Centre) {
                ++overlapping;   // an earlier (smaller) id keeps it
                continue;
            }
            // Ownership comes from the snapped vertices, the weights from
            // the exact ones, so they reproduce the centre exactly.
            Barycentric b = barycentric(t, {x + 0.5, row + 0.5});
            *s = {id, float(b.b1), float(b.b2), Coverage::Centre};
        }
    }
};

// Returns the band's centres held by more than one triangle.
size_t centre_pass(const std::vector<TexelTriangle>& triangles, const Band& band) {
    const TexelScan scan{band.out.width, band.out.height, EdgeRule::TopLeft, TexelWrap::Clip};
    size_t overlapping = 0;
    for (size_t k = 0; k < band.count; ++k) {
        CentreOwner owner{triangles[band.ids[k]], band.ids[k], band, overlapping};
        scan_texel_centres(triangles[band.ids[k]].p, scan, owner);
    }
    return overlapping;
}

// Not shared with uv's chart_footprint: that marks squares merely touched, this weighs overlap areas.
void conservative_pass(const std::vector<TexelTriangle>& triangles, const Band& band) {
    TexelCoverage& out = band.out;
    std::vector<double> best_area(size_t(band.row_end - band.row_begin) * size_t(out.width), 0.0);
    for (size_t k = 0; k < band.count; ++k) {
        const uint32_t id = band.ids[k];
        const TexelTriangle& t = triangles[id];
        double lo_x = std::min({t.p[0].x, t.p[1].x, t.p[2].x}), hi_x = std::max({t.p[0].x, t.p[1].x, t.p[2].x});
        double lo_y = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), hi_y = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
        int x0 = std::max(0, int(std::floor(lo_x))), x1 = std::min(out.width - 1, int(std::floor(hi_x)));
        int y0 = std::max(band.row_begin, int(std::floor(lo_y)));
        int y1 = std::min(band.row_end - 1, int(std::floor(hi_y)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                TexelSample& s = out.texels[size_t(y) * size_t(out.width) + size_t(x)];
                if (s.coverage == Coverage::Centre) continue;
                Overlap overlap = clip_square(t, x, y);
                // Strictly larger, so the smaller id keeps a tie.
                double& best = best_area[size_t(y - band.row_begin) * size_t(out.width) + size_t(x)];
                if (!(overlap.area > best)) continue;
                Barycentric b = barycentric(t, overlap.centroid);
                if (!b.valid) continue;
                best = overlap.area;
                s = {id, float(b.b1), float(b.b2), Coverage::Conservative};
            }
    }
}

// The scanner's verdict on a triangle (degenerate once snapped, or beyond
// its limits) without covering anything: every row is skipped.
struct NoRows {
    bool row_done(int) const { return true; }
    void cover_span(int, int, int64_t) {}
};

size_t count_degenerate(const std::vector<TexelTriangle>& triangles, int width, int height) {
    const TexelScan scan{width, height, EdgeRule::TopLeft, TexelWrap::Clip};
    return parallel_reduce(
        triangles.size(), 4096, size_t(0),
        [&](size_t begin, size_t end) {
            size_t n = 0;
            NoRows none;
            for (size_t id = begin; id < end; ++id)
                n += scan_texel_centres(triangles[id].p, scan, none) != TexelScanResult::Scanned;
            return n;
        },
        [](size_t a, size_t b) { return a + b; });
}

}  // namespace

TexelCoverage rasterize(const std::vector<TexelTriangle>& triangles, int width, int height, bool conservative) {
    TexelCoverage out;
    out.width = std::max(width, 0);
    out.height = std::max(height, 0);
    out.texels.resize(size_t(out.width) * size_t(out.height));   // not written yet: each band writes its rows
    if (out.texels.empty()) return out;
    const BandBins bins = bin_by_band(triangles, out.height);
    const size_t bands = bins.begin.size() - 1;
    out.overlapping_centres = parallel_reduce(
        bands, 1, size_t(0),
        [&](size_t b, size_t) {
            const Band band{out, int(b) * kBandRows, std::min(out.height, int(b + 1) * kBandRows),
                            bins.ids.data() + bins.begin[b], bins.begin[b + 1] - bins.begin[b]};
            std::fill(out.texels.begin() + ptrdiff_t(size_t(band.row_begin) * size_t(out.width)),
                      out.texels.begin() + ptrdiff_t(size_t(band.row_end) * size_t(out.width)), TexelSample{});
            const size_t overlapping = centre_pass(triangles, band);
            if (conservative) conservative_pass(triangles, band);
            return overlapping;
        },
        [](size_t a, size_t b) { return a + b; });
    out.degenerate_triangles = count_degenerate(triangles, out.width, out.height);
    return out;
}

}  // namespace meshtex::raster
