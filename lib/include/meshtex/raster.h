// meshtex raster: triangles onto a texel grid, the core the bakers share
// (the screen-space rules run in texel space with w = 1, as lightmap
// bakers do). Texel space has x to the right and y down, texel (i, j) covering
// [i, i+1) x [j, j+1) with its centre at (i + 0.5, j + 0.5), the DESIGN.md
// convention (u = (i + 0.5) / W, v = 1 - (j + 0.5) / H).
#pragma once

#include <meshtex/core.h>
#include <meshtex/texture.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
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
    std::vector<TexelSample> texels;   // row-major, y down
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
// triangles' bounding boxes).
TexelCoverage rasterize(const std::vector<TexelTriangle>& triangles, int width, int height,
                        bool conservative = true);

// Fills up to `texels` rings of empty texels around the filled ones: each
// pass gives every empty texel with a filled 8-neighbour the mean of those
// neighbours (from the previous pass), so bilinear and mipmapped sampling
// near an island's edge read island values, not the background.
// `filled` (row-major, one per texel) is updated. Deterministic.
void dilate(Image& image, std::vector<uint8_t>& filled, int texels);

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
size_t draw_tile(const Binning& binning, size_t tile, Framebuffer& target, DepthTest test, Shader& shader);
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
// then average each factor x factor block of samples into one pixel, in a
// fixed order, so the result is deterministic. Preconditions: factor >= 1,
// image dimensions divisible by factor. Cost: O(samples), parallel over rows.
Image downsample_box(const Image& image, int factor);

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
size_t draw_triangle(const Binning& binning, TriangleSetup& s, Framebuffer& target, DepthTest test, Shader& shader) {
    const int width = target.width(), channels = target.colour.channels;
    size_t shaded = 0;
    bool planes = false;
    int64_t row[3] = {s.edge[0], s.edge[1], s.edge[2]};
    for (int y = s.y0; y <= s.y1; ++y) {
        const double ry = y - s.y0;
        int64_t e0 = row[0], e1 = row[1], e2 = row[2];
        const size_t row_start = size_t(y) * size_t(width);
        for (int x = s.x0; x <= s.x1; ++x, e0 += s.step_x[0], e1 += s.step_x[1], e2 += s.step_x[2]) {
            if (!s.inside && (e0 | e1 | e2) < 0) continue;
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
size_t draw_tile(const Binning& binning, size_t tile, Framebuffer& target, DepthTest test, Shader& shader) {
    size_t shaded = 0;
    TriangleSetup setup;
    for (uint32_t i = binning.bin_begin[tile]; i < binning.bin_begin[tile + 1]; ++i)
        if (setup_triangle(binning, binning.entries[i], tile, setup))
            shaded += draw_triangle(binning, setup, target, test, shader);
    return shaded;
}

}  // namespace detail

template <class Shader>
DrawStats draw(Framebuffer& target, std::span<const ClipPosition> positions, std::span<const uint32_t> indices,
               const DrawOptions& options, Shader&& shader) {
    detail::Binning binning = detail::bin_triangles(target.width(), target.height(), positions, indices, options);
    // Per-tile counts summed in tile order keep the statistics deterministic.
    std::vector<size_t> shaded(binning.tile_count(), 0);
    parallel_for(binning.tile_count(), 1, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t)
            shaded[t] = detail::draw_tile(binning, t, target, options.depth_test, shader);
    });
    DrawStats stats = binning.stats;
    for (size_t n : shaded) stats.fragments += n;
    return stats;
}

}  // namespace meshtex::raster

// ===========================================================================
// Preview renderer (lib/raster/camera.cpp, lib/raster/preview_render.cpp):
// a mesh drawn with the screen-space rasterizer above, Blinn-Phong shaded in
// linear light, for meshtex-render. Deterministic: the image does not depend
// on the thread count.

namespace meshtex::raster {

// A perspective camera in world coordinates (y up, as OBJ and glTF have it).
// The basis is right-handed and orthonormal: `right` and `up` span the image
// plane (x to the right, y up on screen), `back` points from the scene to the
// eye (the eye looks along -back), as GL's eye space has x, y and z.
struct Camera {
    Vec3 eye{0, 0, 1};
    Vec3 right{1, 0, 0}, up{0, 1, 0}, back{0, 0, 1};
    double fov_y = 40;          // vertical field of view, degrees, in (0, 180)
    double aspect = 1;          // width / height of the image
    double near = 0.01, far = 100;   // eye-space distances, 0 < near < far

    // GL's perspective projection (gluPerspective) of a world point: w is the
    // distance in front of the eye along -back, x/w and y/w are in [-1, 1]
    // inside the field of view, z/w is -1 at `near` and 1 at `far`.
    ClipPosition clip(Vec3 world) const;
    // The direction (not unit length) from the eye through the point (x, y)
    // of a width x height image in pixel units (y down, pixel centres at
    // + 0.5): -back + right (2x / width - 1) tan(fov_y / 2) aspect
    // + up (1 - 2y / height) tan(fov_y / 2). Linear in x and y, so its
    // change across a pixel is ray(x + 1, y) - ray(x, y). Cost: O(1).
    Vec3 ray(double x, double y, int width, int height) const;
};

// Where the camera looks from, relative to the scene.
struct Framing {
    // The eye's direction from the box centre: azimuth about +y, 0 on +z and
    // 90 on +x; elevation above the xz plane, in [-90, 90] (degrees).
    double azimuth = 30, elevation = 20;
    double fov_y = 40;          // degrees, in (0, 180)
    // A multiple of the fitting distance (> 0): 1 frames the bounding sphere
    // tightly, larger moves the eye away.
    double distance = 1;
};

// The camera that looks at the centre of `box` from the direction `framing`
// names, at the distance where the box's bounding sphere (centre and half
// diagonal) just fits the narrower of the vertical and horizontal fields of
// view of a width x height image: d = r / sin(half angle), times
// framing.distance. `right` stays horizontal (at elevation +-90 too, where
// it follows the azimuth). near is 0.9 times the distance to the sphere, or
// d / 1000 once the eye is inside it; far is twice the distance past it.
// A box of zero size is framed as a sphere of radius 1e-3 (of 1 if its
// coordinates are 0). Preconditions (asserted): box not empty, finite;
// width, height > 0; framing in range (check_render_options says so for
// users). Cost: O(1).
Camera frame_camera(const Box3& box, const Framing& framing, int width, int height);

enum class PreviewView : uint8_t {
    Shaded,      // Blinn-Phong with the albedo (texture or constant)
    UvChecker,   // Blinn-Phong with a checkerboard through the UVs as the albedo
    Normals,     // unlit false colour: the PNG holds n * 0.5 + 0.5 (world space)
};

// Shading models of the preview (lib/raster/shading_models.cpp).

// The exponent a shininess map's value t stands for: 2 (kMaxShininess / 2)^t,
// t clamped to [0, 1]. Cost: one pow.
inline constexpr double kMaxShininess = 1024;
double map_shininess(double t);

// The unpolarised Fresnel reflectance of a dielectric interface from outside
// (index 1) into index `ior` > 0, for a ray at cos_incidence = N.V in
// [0, 1] (clamped): F = (r_s^2 + r_p^2) / 2 with
// r_s = (cos_i - n cos_t) / (cos_i + n cos_t), r_p = (n cos_i - cos_t) /
// (n cos_i + cos_t) and Snell's sin_t = sin_i / n (Born and Wolf, 1.5.2).
// At normal incidence ((n - 1) / (n + 1))^2; 0 for n = 1; 1 under total
// internal reflection (n < 1 and sin_i > n). Cost: a square root.
double dielectric_fresnel(double cos_incidence, double ior);

// The refracted direction of the unit incident direction `incident` (pointing
// at the surface) at a surface of unit normal `normal` facing against it
// (dot(incident, normal) <= 0), from index 1 into `ior` > 0 (Snell's law,
// T = eta I + (eta cos_i - cos_t) N, eta = 1 / ior), unit length; nullopt
// under total internal reflection. Cost: a square root.
std::optional<Vec3> refract_direction(Vec3 incident, Vec3 normal, double ior);

// What the environment does on the surface (RenderOptions::environment_surface).
enum class EnvironmentSurface : uint8_t {
    None,      // the environment only as the background (if asked)
    // c becomes (1 - F) c + F E(R) with R the view direction reflected
    // about N and Schlick's F = F0 + (1 - F0) (1 - N.V)^5, F0 = reflectance.
    Reflect,
    // A clear dielectric of index `ior` (outside 1), refracted once: the
    // view ray I = -V bends into T by Snell's law at the surface and E(T)
    // is looked up as though the far side were at infinity (no second
    // interface). c = F E(R) + (1 - F) E(T), replacing the lit colour,
    // with F the exact unpolarised dielectric Fresnel (dielectric_fresnel);
    // under total internal reflection (ior < 1 beyond the critical angle)
    // F = 1 and c = E(R). ior = 1 looks straight through: T = I, F = 0.
    Refract,
};

struct RenderOptions {
    int width = 512, height = 512;   // output pixels, 1 .. 16384 each
    // The camera; absent: frame_camera(bounds of the mesh, framing, width, height).
    std::optional<Camera> camera;
    Framing framing;
    Vec3 background{0.21586, 0.21586, 0.21586};   // linear RGB (sRGB 128 / 255 grey)

    PreviewView view = PreviewView::Shaded;
    // Albedo in linear light: a mip pyramid (built with srgb = true from an
    // sRGB colour image; channels past the third ignored, one or two channels
    // grey) sampled through the mesh's UVs with `sampler`, or, when null,
    // the constant base_colour.
    const texture::MipMap* albedo = nullptr;
    texture::SampleOptions sampler;
    Vec3 base_colour{0.8, 0.8, 0.8};
    // A solid texture evaluated per pixel at the surface point (mesh
    // coordinates), filtered over the pixel's footprint max(|dP/dx|, |dP/dy|):
    // the reference a baked texture is compared with. Takes the place of
    // `albedo` and base_colour in the Shaded view; needs no UVs.
    const texture::SolidShader* solid = nullptr;
    int checker_squares = 8;         // UvChecker: squares per unit of u and of v (> 0)

    // One directional light, given in the camera's basis (x right, y up,
    // z towards the viewer): by default from the upper left, behind the eye.
    Vec3 light{-1, 1, 1};
    double ambient = 0.15, diffuse = 0.85;   // multiples of the albedo
    double specular = 0.2, shininess = 32;   // white highlight, normalised Blinn-Phong

    // Tangent-space normal map (data, not colour: build_mipmap with
    // srgb = false), sampled like the albedo; texel t * 2 - 1 in the frame
    // (T, B, N): the mesh's tangents when it has them (MikkTSpace: B = w
    // cross(N, T) on the interpolated, unnormalised vectors, n =
    // normalize(t_x T + t_y B + t_z N)), else per-pixel frames from the UV
    // derivatives (T = dP/du made orthogonal to N, B = cross(N, T) signed
    // by the UV winding). Green up (OpenGL) unless normal_map_y_down.
    const texture::MipMap* normal_map = nullptr;
    bool normal_map_y_down = false;
    // Bump map (Blinn 1978): channel 0 is a height h in [0, 1], the surface
    // displaced by bump_scale * h (world units) along N, whose normal is
    // N' = N + h_u (N x P_v) - h_v (N x P_u) for unit N and dP/du, dP/dv of
    // the triangle (signed so N' stays on N's side). h_u, h_v are central
    // differences of one texel at the mip level the footprint selects.
    const texture::MipMap* bump = nullptr;
    double bump_scale = 0.02;
    // Specular colour map (sRGB colour: build_mipmap with srgb = true; one
    // or two channels are grey), sampled like the albedo: the highlight's
    // colour becomes specular times the texel instead of white specular.
    const texture::MipMap* specular_map = nullptr;
    // Shininess map (data: srgb = false): channel 0, t clamped to [0, 1],
    // replaces `shininess` by map_shininess(t) = 2 (kMaxShininess / 2)^t,
    // from 2 at t = 0 to kMaxShininess at t = 1. Geometric, because the
    // highlight's width goes as 1 / sqrt(s): equal steps of t give equal
    // ratios of width. The Giesen normalisation follows the exponent.
    const texture::MipMap* shininess_map = nullptr;

    // Shadows of the directional light (shadow_map.cpp): a depth map of
    // shadow_size^2 texels drawn with draw() and DepthTest::Less, every face
    // (back faces too), orthographic along the light over the mesh's bounding
    // sphere (box centre, half diagonal). A fragment at light depth z is lit
    // by a texel of depth z_t when z - bias <= z_t, with the slope-scaled
    // bias (1 + 3 tan(theta)) texels, theta the angle between the
    // interpolated normal and the light (tan clamped to 10). The fraction
    // lit is a 3 x 3 texel box percentage-closer filter, bilinear over the
    // 4 x 4 texels around the point (weights (1 - a, 1, 1, a) / 3 per axis):
    // smooth, deterministic. It scales the diffuse and specular terms; the
    // ambient and the environment terms stay. Cost: one depth-only draw of
    // the mesh, 8 bytes per texel (32 MiB at 2048), 16 reads per fragment.
    bool shadows = false;
    int shadow_size = 2048;          // texels per side, 16 .. 8192

    // The environment (world space, y up): radiance E(direction) from a
    // cube, latitude-longitude or sky environment. Every lookup is filtered
    // over the pixel's footprint: the change of the looked-up direction
    // across one sample, by central differences over half a sample either
    // side of the interpolated position and normal (the normal's own
    // analytic screen derivatives; a normal or bump map's detail does not
    // widen it). Null: no environment term and no environment background.
    const texture::Environment* environment = nullptr;
    EnvironmentSurface environment_surface = EnvironmentSurface::Reflect;
    double reflectance = 0.04;       // Reflect: F0, in [0, 1]
    double ior = 1.5;                // Refract: index of refraction, in [0.1, 10]
    // Empty pixels show E(camera.ray through the sample's centre), filtered
    // over the sample, instead of `background`.
    bool environment_background = false;

    bool wireframe = false;          // overlay the polygons' edges (1 px lines)
    // Overlay the UV seams in magenta, as the wireframe draws its lines:
    // polygon edges of one face (UV boundaries), of more than two faces, or
    // whose two faces give either end different UV indices (edges matched
    // by position indices). Drawn over the wireframe. Needs UVs.
    bool show_seams = false;
    int samples = 1;                 // per pixel: 1, 4 (2 x 2) or 16 (4 x 4), box filtered
    bool cull_back_faces = false;    // else back faces are shaded with the normal flipped
};

// Throws Error(Usage) naming the first option out of range: size, framing
// (elevation in [-90, 90], fov in (0, 180), distance > 0, all finite),
// samples not 1, 4 or 16, a supersampled frame over 32768 pixels wide or
// high (draw's limit), checker squares < 1, a non-finite or zero light,
// negative or non-finite shading terms or bump scale, a reflectance
// outside [0, 1], an ior outside [0.1, 10], a shadow size outside
// [16, 8192], a normal map together with a bump map. Programs call it
// before reading any input.
void check_render_options(const RenderOptions& options);

struct RenderResult {
    Image image;            // width x height x 3, linear RGB (may exceed 1 at highlights)
    Camera camera;          // the camera used
    size_t triangles = 0;   // after triangulating polygons
    DrawStats stats;        // of the rasterizer; fragments counts samples
};

// Renders `mesh` (polygons are triangulated as fans). Normals: the mesh's
// own normal channel, else smooth area-weighted vertex normals
// (smooth_vertex_normals), interpolated perspective-correctly and normalised
// per pixel. Shading in linear light (Giesen 2009 normalisation of
// Blinn-Phong):
//   c = albedo (ambient + S diffuse max(0, N.L)) + S k_s (s + 8) / (8 pi) (N.H)^s [N.L > 0]
// with N facing the viewer (flipped on back faces, after any normal or
// bump map), L the light, H = normalize(L + V), k_s the specular term
// (times the specular map's colour), s the shininess (or the shininess
// map's), S the fraction lit (1 without shadows), then the environment
// term if asked (EnvironmentSurface). The albedo texture is filtered with the analytic UV
// derivatives of each fragment, so trilinear and anisotropic filtering pick
// the right levels. The wireframe darkens pixels within a pixel of an edge
// of an input polygon (not of the triangulation's diagonals), from the
// distance b_i / |grad b_i| to each edge, a tent of unit area across the
// edge; the seams are drawn the same way in magenta over it.
// With samples 4 or 16 the frame is drawn at 2 or 4 times the size and box
// filtered (downsample_box) in linear light. Preconditions: options valid
// (check_render_options). Throws Error(InvalidInput, mesh_name) when the mesh
// has no faces, or has no UVs and a texture (albedo, normal, bump,
// specular or shininess map) is given, the view is UvChecker or seams are
// shown. Cost: O(corners + samples); the
// triangles are drawn in parallel over tiles. The mesh is not copied: the
// set-up keeps 4 bytes of fan indices per triangle corner (and per channel
// indexed apart from the positions), a copy of each channel's values and a
// clip position per vertex; the frame is 16 bytes per sample.
RenderResult render(const Mesh& mesh, const RenderOptions& options, const std::string& mesh_name = "");

// A contact sheet: `views` renders of one mesh side by side, view k from
// azimuth options.framing.azimuth + k * 360 / views at the framing's
// elevation, each cell options.width x options.height and rendered exactly
// as render() renders that single view (so cell k equals it pixel for
// pixel), in a grid of columns = ceil(sqrt(views)) and rows =
// ceil(views / columns), row-major from the top left, cells `gutter` pixels
// apart. Gutters and unused cells hold options.background.
struct ContactSheetOptions {
    int views = 4;     // 1 .. 64
    int gutter = 4;    // pixels between cells, 0 .. 256
};

// Throws Error(Usage) when views or gutter are out of range or the sheet
// would exceed 32768 pixels in either direction; then as check_render_options.
void check_contact_sheet(const RenderOptions& options, const ContactSheetOptions& sheet);

// Renders the sheet. The result's image is the whole sheet; camera is view
// 0's; triangles as render(); stats summed over the views. Preconditions:
// check_contact_sheet passes, options.camera absent (every view is framed).
// Errors as render(). Cost: views times render() of one cell, plus a copy.
RenderResult render_contact_sheet(const Mesh& mesh, const RenderOptions& options, const ContactSheetOptions& sheet,
                                  const std::string& mesh_name = "");

// Encodes linear RGB to sRGB (IEC 61966-2-1, texture::linear_to_srgb) for an
// 8-bit file: every channel clamped to [0, 1] and encoded. Deterministic,
// parallel over rows.
Image encode_srgb(const Image& linear);

}  // namespace meshtex::raster
