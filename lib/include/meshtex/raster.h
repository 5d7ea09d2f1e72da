// meshtex raster: triangles onto a texel grid, the core the bakers share
// (the screen-space rules run in texel space with w = 1, as lightmap
// bakers do). Texel space has x to the right and y down, texel (i, j) covering
// [i, i+1) x [j, j+1) with its centre at (i + 0.5, j + 0.5), the docs/architecture.md
// convention (u = (i + 0.5) / W, v = 1 - (j + 0.5) / H).
#pragma once

#include <meshtex/core.h>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace meshtex::raster {

inline constexpr uint32_t kNoTriangle = UINT32_MAX;

struct TexelTriangle {
    Vec2 p[3];
};

// UV (origin bottom left, v up) to the texel space of a W x H image.
inline Vec2 uv_to_texel(Vec2 uv, int width, int height) { return {uv.x * width, (1 - uv.y) * height}; }

enum class Coverage : uint8_t {
    None,
    Centre,         // the texel centre lies in the triangle
    Conservative,   // the triangle overlaps the texel, but no triangle holds its centre
};

struct TexelSample {
    uint32_t triangle = kNoTriangle;
    float b1 = 0, b2 = 0;   // barycentric weights of corners 1 and 2 at the sample point
    Coverage coverage = Coverage::None;
};

struct TexelCoverage {
    int width = 0, height = 0;
    // Row-major, y down. The allocator leaves new elements unwritten, so
    // that rasterize's parallel bands are the first to touch the pages.
    std::vector<TexelSample, detail::UninitializedAllocator<TexelSample>> texels;
    // Texel centres inside more than one triangle (overlapping UV islands);
    // the smallest triangle id keeps them.
    size_t overlapping_centres = 0;
    size_t degenerate_triangles = 0;   // zero area once snapped: they cover no centre

    const TexelSample& at(int x, int y) const { return texels[size_t(y) * size_t(width) + size_t(x)]; }
};

// Assigns texels to triangles in two passes.
//   Centre pass: a texel whose centre lies inside a triangle belongs to it.
//   Vertices are snapped to 1/256 texel and edge functions evaluated exactly
//   in 64-bit integers with the top-left rule (scan_texel_centres with
//   EdgeRule::TopLeft, meshtex/texel_scan.h), so a centre on an edge two
//   triangles share goes to exactly one of them, whichever way they wind
//   (mirrored islands included): no gaps and no double writes.
//   Conservative pass (if asked): a texel some triangle overlaps but whose
//   centre none holds goes to the triangle overlapping its square most (the
//   smallest id on ties), sampled at the centroid of that overlap, so thin
//   triangles smaller than a texel still own texels and barycentrics never
//   extrapolate.
// Triangles outside the grid are clipped to it. Cost: O(texels in the
// triangles' bounding boxes); threads: all, over bands of rows, with results
// that do not depend on their number.
TexelCoverage rasterize(const std::vector<TexelTriangle>& triangles, int width, int height,
                        bool conservative = true);

// ===========================================================================
// Screen-space rasterizer: the core of the preview renderer (Pineda 1988,
// D3D11 fill rules). Triangles arrive in homogeneous clip space; the near
// plane (w >= near_w) is clipped before the divide, x and y go through a
// guard band of 2^20 px, vertices snap to 1/256 px, edge functions are exact
// 64-bit integers with the top-left rule, so triangles sharing an edge cover
// each pixel centre exactly once. Attributes are interpolated perspective-
// correctly with analytic screen-space derivatives. The screen is cut into
// 64 x 64 tiles, each drawn by one thread in submission order, so the result
// does not depend on the thread count.
//
// Conventions: normalised device coordinates x/w, y/w in [-1, 1] with y up
// (GL); the framebuffer has y down, pixel (x, y) covering [x, x+1) x [y, y+1)
// with its centre at (x + 0.5, y + 0.5); depth is z/w with no far or depth
// clipping (the caller's projection chooses the range). Front faces wind
// counter-clockwise in NDC as seen on screen (GL's default glFrontFace); in
// the y-down pixel coordinates their signed area is negative.

// A vertex position in homogeneous clip space.
struct ClipPosition {
    double x = 0, y = 0, z = 0, w = 1;
};

enum class DepthTest : uint8_t {
    Less,   // shade only where z/w < the stored depth, then store it (GL_LESS)
    Off,    // shade every covered pixel; the depth buffer is neither read nor written
};

struct DrawOptions {
    DepthTest depth_test = DepthTest::Less;
    bool cull_back_faces = false;   // drop triangles clockwise in NDC (on their snapped area)
    double near_w = 1e-5;           // the near plane (> 0): only points with w >= near_w are drawn
    // Progress of draw(), in binned triangle entries (plus one per tile)
    // drawn. Does not change the result.
    ProgressSink progress{};
    // Only pixels x in [scissor_x0, scissor_x1), y in [scissor_y0,
    // scissor_y1) are drawn: one tile of an image computed in parts
    // (tiles.h). Every pixel inside gets exactly the value of a draw
    // without it, since each pixel's coverage, depth and attributes come
    // from its triangle's setup alone; tiles of the binning outside are
    // skipped. Binning and setup still see the whole frame.
    int scissor_x0 = 0, scissor_y0 = 0, scissor_x1 = INT32_MAX, scissor_y1 = INT32_MAX;
};

// Colour and depth of one frame. Colour is an Image (any channel count, rows
// from the top) that the shader writes; depth holds z/w per pixel.
struct Framebuffer {
    Image colour;
    std::vector<float> depth;

    Framebuffer() = default;
    // Colour cleared to 0, depth to `clear_depth`.
    Framebuffer(int width, int height, int channels, float clear_depth = std::numeric_limits<float>::infinity())
        : colour(width, height, channels), depth(size_t(width) * size_t(height), clear_depth) {}
    // Colour left unfilled, for a caller that writes every pixel before
    // drawing (one pass over a large frame instead of two); depth cleared.
    Framebuffer(int width, int height, int channels, Image::Unfilled,
                float clear_depth = std::numeric_limits<float>::infinity())
        : colour(width, height, channels, Image::Unfilled{}), depth(size_t(width) * size_t(height), clear_depth) {}
    int width() const { return colour.width; }
    int height() const { return colour.height; }
};

// What a shader receives for one covered pixel that passed the depth test.
// b1, b2 are the perspective-correct weights of the submitted triangle's
// corners 1 and 2 at the pixel centre (corner 0 has 1 - b1 - b2), also for
// pieces of a clipped triangle; their derivatives are per pixel, exact for the
// plane, computed as du/dx = (dU/dx - u dQ/dx) / Q with U = u/w and Q = 1/w
// affine in screen space (the quotient rule applied to u = U / Q).
struct Fragment {
    int x = 0, y = 0;
    uint32_t triangle = 0;       // index of the submitted triangle
    bool front_facing = true;    // counter-clockwise in NDC
    float depth = 0;             // z/w
    double b1 = 0, b2 = 0;
    double db1_dx = 0, db1_dy = 0, db2_dx = 0, db2_dy = 0;
};

// A per-corner attribute at the fragment, and its derivatives along the
// screen's x and y (per pixel, y down), for the level-of-detail of texture
// lookups. T is any type with +, - and * double (double, Vec2, Vec3).
template <class T>
T interpolate(const Fragment& f, const T& a0, const T& a1, const T& a2) {
    return a0 + (a1 - a0) * f.b1 + (a2 - a0) * f.b2;
}
template <class T>
T interpolate_dx(const Fragment& f, const T& a0, const T& a1, const T& a2) {
    return (a1 - a0) * f.db1_dx + (a2 - a0) * f.db2_dx;
}
template <class T>
T interpolate_dy(const Fragment& f, const T& a0, const T& a1, const T& a2) {
    return (a1 - a0) * f.db1_dy + (a2 - a0) * f.db2_dy;
}

struct DrawStats {
    size_t triangles = 0;            // submitted
    size_t rejected = 0;             // wholly outside one frustum plane, or not finite
    size_t clipped = 0;              // crossed the near plane or the guard band
    size_t culled_degenerate = 0;    // triangles, or clipped pieces, of zero area once snapped
    size_t culled_back = 0;          // back faces dropped (triangles or clipped pieces)
    size_t fragments = 0;            // pixels shaded
};

namespace detail {
struct Binning;
template <class Shader>
size_t draw_tile(const Binning& binning, size_t tile, Framebuffer& target, const DrawOptions& options,
                 Shader& shader);
Binning bin_triangles(int width, int height, std::span<const ClipPosition> positions,
                      std::span<const uint32_t> indices, const DrawOptions& options);
}  // namespace detail

// Draws indexed triangles (three indices each, into `positions`) into
// `target`, whose size is the viewport. For every pixel centre a triangle
// covers (top-left rule) and that passes the depth test, calls
// shader(const Fragment&, float* colour), colour pointing at the pixel's
// channels in target.colour (read-write, so it can blend or count). Pixels are
// visited tile by tile, in submission order within a pixel; calls run on
// several threads at once (meshtex::parallel_for), so a shader may write only
// to data of its own pixel. Output is identical for any thread count.
// Preconditions: indices.size() % 3 == 0, every index < positions.size(),
// target sizes consistent, width and height at most 32768. Non-finite
// positions reject their triangle. Cost: O(vertices + triangles + pixels
// touched by triangle bounding boxes); memory 10 bytes per vertex, about 12 per
// triangle and tile it touches. Can be called again to draw more into the
// same framebuffer.
template <class Shader>
DrawStats draw(Framebuffer& target, std::span<const ClipPosition> positions, std::span<const uint32_t> indices,
               const DrawOptions& options, Shader&& shader);

// Supersampling: draw into a framebuffer `factor` times wider and taller
// (same clip-space positions; --aa 4 is factor 2, 2 x 2 samples per pixel),
// then average each factor x factor block of samples into one pixel with
// imageops::downsample_box.

// ---------------------------------------------------------------------------
// Implementation details the draw template needs; not part of the API.
namespace detail {

inline constexpr int kTileBits = 6;   // 64 x 64 tiles (llvmpipe TILE_ORDER 6)
inline constexpr int kTileSize = 1 << kTileBits;

// A vertex after the viewport transform, snapped to 1/256 px: coverage
// comes from these alone.
struct ScreenVertex {
    int32_t sx = 0, sy = 0;
};

// A piece of a triangle that crossed the near plane or the guard band. It
// interpolates with the planes of the submitted triangle.
struct ClippedTriangle {
    ScreenVertex v[3];
    uint32_t triangle;
};

inline constexpr uint32_t kClippedEntry = 0x80000000u;   // bin entry names a ClippedTriangle

struct Binning {
    int width = 0, height = 0, tiles_x = 0, tiles_y = 0;
    std::vector<ScreenVertex> vertices;          // one per position (inside the guard band)
    const ClipPosition* positions = nullptr;
    const uint32_t* indices = nullptr;
    std::vector<ClippedTriangle> clipped;
    std::vector<uint32_t> bin_begin;             // tiles + 1 offsets into entries
    std::vector<uint32_t> entries;               // triangle index, or kClippedEntry | clipped index
    DrawStats stats;
    size_t tile_count() const { return size_t(tiles_x) * size_t(tiles_y); }
};

// An affine function of the pixel: value at the first pixel's centre, steps.
struct Plane {
    double at = 0, dx = 0, dy = 0;
};

// One triangle set up for one rectangle of pixels [x0, x1] x [y0, y1].
struct TriangleSetup {
    int x0, y0, x1, y1;
    int64_t edge[3], step_x[3], step_y[3];   // biased edge functions at (x0, y0) and their steps
    Plane q, b1, b2, z;                      // 1/w, b1/w, b2/w, z/w
    uint32_t triangle;
    bool front_facing;
    bool inside;                             // every pixel of the rectangle is covered
};

// Sets up the coverage of bin entry `entry` over the pixels of `tile`; false
// when it surely covers no pixel centre there.
bool setup_triangle(const Binning& binning, uint32_t entry, size_t tile, TriangleSetup& setup);

// Adds the interpolation planes, once the triangle covers a pixel: many small
// triangles cover none, and the planes are most of the setup cost.
void setup_planes(const Binning& binning, TriangleSetup& setup);

template <class Shader>
size_t draw_triangle(const Binning& binning, TriangleSetup& s, Framebuffer& target, const DrawOptions& options,
                     Shader& shader) {
    const DepthTest test = options.depth_test;
    const int width = target.width(), channels = target.colour.channels;
    size_t shaded = 0;
    bool planes = false;
    int64_t row[3] = {s.edge[0], s.edge[1], s.edge[2]};
    // Pixels outside the scissor are stepped over, not set up from another
    // origin, so the ones inside see the same arithmetic as without it.
    for (int y = s.y0; y <= s.y1; ++y) {
        const double ry = y - s.y0;
        int64_t e0 = row[0], e1 = row[1], e2 = row[2];
        const size_t row_start = size_t(y) * size_t(width);
        const bool row_in = y >= options.scissor_y0 && y < options.scissor_y1;
        for (int x = s.x0; x <= s.x1 && row_in; ++x, e0 += s.step_x[0], e1 += s.step_x[1], e2 += s.step_x[2]) {
            if (!s.inside && (e0 | e1 | e2) < 0) continue;
            if (x < options.scissor_x0 || x >= options.scissor_x1) continue;
            if (!planes) setup_planes(binning, s), planes = true;
            const double rx = x - s.x0;
            const float depth = float(s.z.at + s.z.dy * ry + s.z.dx * rx);
            const size_t index = row_start + size_t(x);
            if (test == DepthTest::Less) {
                if (!(depth < target.depth[index])) continue;
                target.depth[index] = depth;
            }
            // Perspective-correct weights once per pixel, for every attribute.
            const double q = s.q.at + s.q.dy * ry + s.q.dx * rx, inv_q = 1 / q;
            Fragment f;
            f.x = x;
            f.y = y;
            f.triangle = s.triangle;
            f.front_facing = s.front_facing;
            f.depth = depth;
            f.b1 = (s.b1.at + s.b1.dy * ry + s.b1.dx * rx) * inv_q;
            f.b2 = (s.b2.at + s.b2.dy * ry + s.b2.dx * rx) * inv_q;
            f.db1_dx = (s.b1.dx - f.b1 * s.q.dx) * inv_q;
            f.db1_dy = (s.b1.dy - f.b1 * s.q.dy) * inv_q;
            f.db2_dx = (s.b2.dx - f.b2 * s.q.dx) * inv_q;
            f.db2_dy = (s.b2.dy - f.b2 * s.q.dy) * inv_q;
            shader(static_cast<const Fragment&>(f), &target.colour.pixels[index * size_t(channels)]);
            ++shaded;
        }
        for (int k = 0; k < 3; ++k) row[k] += s.step_y[k];
    }
    return shaded;
}

template <class Shader>
size_t draw_tile(const Binning& binning, size_t tile, Framebuffer& target, const DrawOptions& options,
                 Shader& shader) {
    const int tx = int(tile % size_t(binning.tiles_x)) * kTileSize, ty = int(tile / size_t(binning.tiles_x)) * kTileSize;
    if (tx >= options.scissor_x1 || ty >= options.scissor_y1 || tx + kTileSize <= options.scissor_x0 ||
        ty + kTileSize <= options.scissor_y0)
        return 0;
    size_t shaded = 0;
    TriangleSetup setup;
    for (uint32_t i = binning.bin_begin[tile]; i < binning.bin_begin[tile + 1]; ++i)
        if (setup_triangle(binning, binning.entries[i], tile, setup))
            shaded += draw_triangle(binning, setup, target, options, shader);
    return shaded;
}

}  // namespace detail

template <class Shader>
DrawStats draw(Framebuffer& target, std::span<const ClipPosition> positions, std::span<const uint32_t> indices,
               const DrawOptions& options, Shader&& shader) {
    detail::Binning binning = detail::bin_triangles(target.width(), target.height(), positions, indices, options);
    // Per-tile counts summed in tile order keep the statistics deterministic.
    std::vector<size_t> shaded(binning.tile_count(), 0);
    ProgressCounter progress(options.progress, binning.entries.size() + binning.tile_count());
    parallel_for(binning.tile_count(), 1, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            shaded[t] = detail::draw_tile(binning, t, target, options, shader);
            progress.add(binning.bin_begin[t + 1] - binning.bin_begin[t] + 1);
        }
    });
    DrawStats stats = binning.stats;
    for (size_t n : shaded) stats.fragments += n;
    return stats;
}

}  // namespace meshtex::raster
