// Binning into 64 x 64 tiles (as Mesa's llvmpipe does, lp_limits.h
// TILE_ORDER 6). Vertices are projected once, triangles are culled, clipped
// where they must be and appended to the bins of the tiles their bounding
// box touches, in parallel over fixed chunks of triangles; the chunks are
// then concatenated per tile in chunk order, so every bin lists its
// triangles in submission order whatever the thread count.
#include "homogeneous_clip.h"

#include <algorithm>
#include <cassert>

namespace meshtex::raster::detail {

namespace {

constexpr size_t kVertexGrain = 8192;
constexpr size_t kTriangleGrain = 4096;

struct PixelRect {
    int x0, y0, x1, y1;
};

struct BinEntry {
    uint32_t tile, entry;
};

// What one chunk of triangles adds to the bins.
struct ChunkBins {
    std::vector<BinEntry> entries;
    std::vector<uint32_t> per_tile;   // entry counts, then write offsets
    std::vector<ClippedTriangle> clipped;
    DrawStats stats;
};

struct Context {
    const Binning& binning;
    const Viewport& viewport;
    std::span<const ClipPosition> positions;
    const uint16_t* codes;
    const DrawOptions& options;
};

// Culls on the snapped integer area (the one coverage uses, not a float one) and
// finds the pixel centres the bounding box holds; false if nothing to draw.
bool cull_and_bound(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, const Context& ctx,
                    DrawStats& stats, PixelRect& rect) {
    int64_t det = (int64_t(b.sx) - a.sx) * (int64_t(c.sy) - a.sy) - (int64_t(b.sy) - a.sy) * (int64_t(c.sx) - a.sx);
    if (det == 0) {
        ++stats.culled_degenerate;
        return false;
    }
    if (det > 0 && ctx.options.cull_back_faces) {   // clockwise in NDC (y up)
        ++stats.culled_back;
        return false;
    }
    // Pixel x has its centre at 256 x + 128 in fixed point.
    int64_t lo_x = std::min({a.sx, b.sx, c.sx}), hi_x = std::max({a.sx, b.sx, c.sx});
    int64_t lo_y = std::min({a.sy, b.sy, c.sy}), hi_y = std::max({a.sy, b.sy, c.sy});
    rect.x0 = int(std::max<int64_t>((lo_x + kSubPixel / 2 - 1) >> kSubPixelBits, 0));
    rect.y0 = int(std::max<int64_t>((lo_y + kSubPixel / 2 - 1) >> kSubPixelBits, 0));
    rect.x1 = int(std::min<int64_t>((hi_x - kSubPixel / 2) >> kSubPixelBits, ctx.binning.width - 1));
    rect.y1 = int(std::min<int64_t>((hi_y - kSubPixel / 2) >> kSubPixelBits, ctx.binning.height - 1));
    return rect.x0 <= rect.x1 && rect.y0 <= rect.y1;
}

void add_to_tiles(const PixelRect& r, uint32_t entry, const Binning& binning, ChunkBins& out) {
    for (int ty = r.y0 >> kTileBits; ty <= r.y1 >> kTileBits; ++ty)
        for (int tx = r.x0 >> kTileBits; tx <= r.x1 >> kTileBits; ++tx) {
            uint32_t tile = uint32_t(ty * binning.tiles_x + tx);
            out.entries.push_back({tile, entry});
            ++out.per_tile[tile];
        }
}

// Near plane or guard band crossed: clip in homogeneous space, then draw the
// polygon as a fan of pieces that keep the triangle's index (and so its
// interpolation planes, triangle_setup.cpp).
void clip_and_bin(uint32_t t, const Context& ctx, ChunkBins& out) {
    ++out.stats.clipped;
    const uint32_t* index = ctx.binning.indices + size_t(t) * 3;
    const ClipPosition triangle[3] = {ctx.positions[index[0]], ctx.positions[index[1]], ctx.positions[index[2]]};
    ClipPosition polygon[kMaxClipVertices];
    int n = clip_triangle(triangle, ctx.viewport, polygon);
    ScreenVertex projected[kMaxClipVertices];
    for (int i = 0; i < n; ++i) projected[i] = project(polygon[i], ctx.viewport);
    for (int i = 1; i + 1 < n; ++i) {
        PixelRect rect;
        if (!cull_and_bound(projected[0], projected[i], projected[i + 1], ctx, out.stats, rect)) continue;
        const ClippedTriangle piece{{projected[0], projected[i], projected[i + 1]}, t};
        add_to_tiles(rect, kClippedEntry | uint32_t(out.clipped.size()), ctx.binning, out);
        out.clipped.push_back(piece);
    }
}

void bin_triangle(uint32_t t, const Context& ctx, ChunkBins& out) {
    const uint32_t* index = ctx.binning.indices + size_t(t) * 3;
    uint16_t c0 = ctx.codes[index[0]], c1 = ctx.codes[index[1]], c2 = ctx.codes[index[2]];
    if ((c0 & c1 & c2 & kRejectPlanes) || ((c0 | c1 | c2) & kNotFinite)) {
        ++out.stats.rejected;
        return;
    }
    if ((c0 | c1 | c2) & kClipPlanes) return clip_and_bin(t, ctx, out);
    const std::vector<ScreenVertex>& v = ctx.binning.vertices;
    PixelRect rect;
    if (cull_and_bound(v[index[0]], v[index[1]], v[index[2]], ctx, out.stats, rect))
        add_to_tiles(rect, t, ctx.binning, out);
}

void add_stats(DrawStats& total, const DrawStats& s) {
    total.rejected += s.rejected;
    total.clipped += s.clipped;
    total.culled_degenerate += s.culled_degenerate;
    total.culled_back += s.culled_back;
}

// Concatenates the chunks' bins tile by tile, each tile's entries in chunk
// order; turns per_tile counts into write offsets.
void merge_bins(std::vector<ChunkBins>& chunks, Binning& binning) {
    const size_t tiles = binning.tile_count();
    binning.bin_begin.assign(tiles + 1, 0);
    size_t total = 0;
    for (size_t tile = 0; tile < tiles; ++tile) {
        binning.bin_begin[tile] = uint32_t(total);
        for (ChunkBins& chunk : chunks) {
            uint32_t count = chunk.per_tile[tile];
            chunk.per_tile[tile] = uint32_t(total);
            total += count;
        }
    }
    assert(total < (size_t(1) << 32));
    binning.bin_begin[tiles] = uint32_t(total);
    binning.entries.resize(total);
    std::vector<uint32_t> clipped_base(chunks.size());
    size_t clipped = 0;
    for (size_t c = 0; c < chunks.size(); ++c) clipped_base[c] = uint32_t(clipped), clipped += chunks[c].clipped.size();
    assert(clipped < kClippedEntry);
    binning.clipped.reserve(clipped);
    for (ChunkBins& chunk : chunks) binning.clipped.insert(binning.clipped.end(), chunk.clipped.begin(), chunk.clipped.end());
    parallel_for(chunks.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c)
            for (const BinEntry& e : chunks[c].entries)
                binning.entries[chunks[c].per_tile[e.tile]++] =
                    e.entry & kClippedEntry ? kClippedEntry | (clipped_base[c] + (e.entry & ~kClippedEntry)) : e.entry;
    });
}

}  // namespace

Binning bin_triangles(int width, int height, std::span<const ClipPosition> positions,
                      std::span<const uint32_t> indices, const DrawOptions& options) {
    assert(width >= 0 && height >= 0 && width <= 32768 && height <= 32768);
    assert(indices.size() % 3 == 0 && indices.size() / 3 < kClippedEntry);
    assert(options.near_w > 0);
    Binning binning;
    binning.width = width;
    binning.height = height;
    binning.tiles_x = (width + kTileSize - 1) >> kTileBits;
    binning.tiles_y = (height + kTileSize - 1) >> kTileBits;
    binning.positions = positions.data();
    binning.indices = indices.data();
    binning.stats.triangles = indices.size() / 3;
    if (binning.tile_count() == 0) {
        binning.bin_begin.assign(1, 0);
        return binning;
    }

    const Viewport viewport(width, height, options.near_w);
    std::vector<uint16_t> codes(positions.size());
    binning.vertices.resize(positions.size());
    parallel_for(positions.size(), kVertexGrain, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            codes[i] = outcode(positions[i], viewport);
            if (!(codes[i] & (kClipPlanes | kNotFinite))) binning.vertices[i] = project(positions[i], viewport);
        }
    });

    const size_t triangles = indices.size() / 3;
    std::vector<ChunkBins> chunks((triangles + kTriangleGrain - 1) / kTriangleGrain);
    const Context ctx{binning, viewport, positions, codes.data(), options};
    parallel_for(triangles, kTriangleGrain, [&](size_t begin, size_t end) {
        ChunkBins& chunk = chunks[begin / kTriangleGrain];
        chunk.per_tile.assign(binning.tile_count(), 0);
        chunk.entries.reserve(end - begin);
        for (size_t t = begin; t < end; ++t) bin_triangle(uint32_t(t), ctx, chunk);
    });
    for (const ChunkBins& chunk : chunks) add_stats(binning.stats, chunk.stats);
    merge_bins(chunks, binning);
    return binning;
}

}  // namespace meshtex::raster::detail
