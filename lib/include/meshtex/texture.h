// meshtex texture: sampling images at UV coordinates. Point samplers
// (nearest, bilinear, bicubic) with repeat / clamp / mirror wrap, in the
// texel convention of DESIGN.md: texel (i, j), row j counted from the top,
// has its centre at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H, so sampling at
// a texel centre returns that texel's value under every filter.
//
// Below the point samplers: the samplers of the preview renderer. A mip
// pyramid in linear light, level-of-detail sampling from analytic
// derivatives (nearest, bilinear, trilinear, anisotropic, per Vulkan's
// textures.adoc), and environment maps (cube maps, latitude-longitude maps,
// a procedural sky) behind one interface. All of it in float, with no
// allocation per sample.
#pragma once

#include <meshtex/core.h>

#include <array>
#include <span>
#include <string_view>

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
inline constexpr NamedValue<Filter> kFilterNames[] = {
    {"nearest", Filter::Nearest}, {"bilinear", Filter::Bilinear}, {"bicubic", Filter::Bicubic}
};
constexpr std::string_view name(Filter value) { return name_in(kFilterNames, value); }
constexpr std::optional<Filter> parse_filter(std::string_view text) { return parse_in<Filter>(kFilterNames, text); }

// What texel index outside [0, n) stands for. Applied to texel indices, as
// OpenGL's wrap modes are, so a filter's footprint wraps texel by texel.
enum class Wrap {
    Repeat,   // i mod n: the image tiles, u = 0 and u = 1 meet
    Clamp,    // the edge texel extends outward
    Mirror,   // the image reflects at each edge (period 2n, edge texels doubled)
};
inline constexpr NamedValue<Wrap> kWrapNames[] = {
    {"repeat", Wrap::Repeat}, {"clamp", Wrap::Clamp}, {"mirror", Wrap::Mirror}
};
constexpr std::string_view name(Wrap value) { return name_in(kWrapNames, value); }
constexpr std::optional<Wrap> parse_wrap(std::string_view text) { return parse_in<Wrap>(kWrapNames, text); }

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

// ===========================================================================
// Colour encoding (lib/texture/srgb.cpp)

// The exact sRGB transfer functions of IEC 61966-2-1: decoding is
// c / 12.92 up to 0.04045, else ((c + 0.055) / 1.055)^2.4; encoding is its
// inverse (threshold 0.0031308). Values outside [0, 1] are clamped first.
// Cost: one pow.
float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);

// ===========================================================================
// Mip pyramid (lib/texture/mipmap.cpp)

struct MipOptions {
    // Whether the colour channels of the source are sRGB-encoded. They are
    // decoded with srgb_to_linear before any filtering, so the pyramid holds
    // linear light; alpha and data channels are never converted.
    bool srgb = false;
    // How many leading channels are colour. -1: 1 for images of 1 or 2
    // channels (grey, grey + alpha), else 3 (RGB, RGB + alpha, ...).
    int colour_channels = -1;
};

// A full mip chain. Level 0 is the source (decoded to linear light if it was
// sRGB); level k + 1 is max(1, floor(n / 2)) in each axis of level k, as
// Vulkan and OpenGL size them, down to 1 x 1.
struct MipMap {
    std::vector<Image> levels;

    int level_count() const { return int(levels.size()); }
    int channels() const { return levels.empty() ? 0 : levels[0].channels; }
    bool empty() const { return levels.empty(); }
};

// The number of levels of a full chain over a width x height image:
// 1 + floor(log2(max(width, height))). Precondition: both > 0.
int mip_level_count(int width, int height);

// Builds the full chain of `image`. Each level is the exact area average
// (a polyphase box) of the level above: output texel k of an axis of n -> m
// texels covers input texels [k n / m, (k + 1) n / m), each input texel
// weighted by its overlap. For even n that is the 2 x 2 box; for odd
// n = 2m + 1 it is the 3-tap filter (m - k, m, k + 1) / n. Either way the
// mean of every level equals the mean of level 0, and no level drifts by
// half a texel as a plain 2-tap box over odd sizes does: the 3-tap weights'
// centroid lies within (m - 1) / (2m (2m + 1)) <= 1/20 of an input texel of
// the output centre (on it for even sizes and the middle texel), so a
// linear ramp comes through shifted by at most that. We prefer this sharp
// box, as GPUs generate mips, to a wider filter. The box never reaches outside
// the image, so the pyramid is the same under every wrap mode: wrapping is
// the sampler's (SampleOptions), applied at every level. Arithmetic in
// double, stored as float. Deterministic and independent of the thread
// count (rows are cut into fixed chunks). Preconditions (asserted): the
// image is not empty, colour_channels <= channels. Cost: 4/3 of the source
// in memory, O(texels) time.
MipMap build_mipmap(const Image& image, const MipOptions& options = {});

// ===========================================================================
// Level-of-detail sampling (lib/texture/lod_sampler.cpp)

enum class MipFilter {
    Nearest,       // level 0, the texel containing the point (aliases: for comparisons)
    Bilinear,      // level 0, the 2 x 2 texels around the point
    Trilinear,     // bilinear in the two levels around lambda, blended linearly
    Anisotropic,   // ceil(eta) trilinear probes along the footprint's major axis
};
inline constexpr NamedValue<MipFilter> kMipFilterNames[] = {
    {"nearest", MipFilter::Nearest}, {"bilinear", MipFilter::Bilinear}, {"trilinear", MipFilter::Trilinear},
    {"anisotropic", MipFilter::Anisotropic}
};
constexpr std::string_view name(MipFilter value) { return name_in(kMipFilterNames, value); }
constexpr std::optional<MipFilter> parse_mip_filter(std::string_view text) {
    return parse_in<MipFilter>(kMipFilterNames, text);
}

struct SampleOptions {
    MipFilter filter = MipFilter::Trilinear;
    Wrap wrap_u = Wrap::Repeat;   // applied to texel indices at every level
    Wrap wrap_v = Wrap::Repeat;
    float max_anisotropy = 16;    // Vulkan maxAnisotropy, in [1, 16]
    float lod_bias = 0;           // added to lambda before clamping
    float min_lod = 0, max_lod = 1000;   // Vulkan minLod / maxLod
};

// The level of detail that sample() uses for one footprint, per Vulkan's
// textures.adoc ("Scale Factor Operation, Level-of-Detail Operation",
// "Anisotropic filtering"):
//   m_ux = |du/dx| W, m_vx = |dv/dx| H (level-0 texels), likewise for y;
//   rho_x = sqrt(m_ux^2 + m_vx^2), rho_y = sqrt(m_uy^2 + m_vy^2);
//   isotropic:   lambda = log2(max(rho_x, rho_y));
//   anisotropic: eta = min(rho_max / rho_min, max_anisotropy) (max_anisotropy
//                when rho_min = 0), N = ceil(eta), lambda = log2(rho_max / eta).
// N is computed as ceil(eta - 2^-10), so that float rounding of an exactly
// integer ratio (a rotated footprint) never adds a probe.
struct LodSelection {
    float rho_x = 0, rho_y = 0;   // footprint lengths in level-0 texels
    float eta = 1;                // anisotropy used (1 unless Anisotropic)
    float lambda = 0;             // before clamping, bias included; -inf for a point footprint
    float level = 0;              // clamped to [min_lod, max_lod] and [0, levels - 1]
    int level0 = 0, level1 = 0;   // the levels blended: floor(level), and the next (or the same)
    float blend = 0;              // weight of level1, frac(level); 0 unless Trilinear/Anisotropic
    int probes = 1;               // N; 1 unless Anisotropic
    // The footprint's major axis in UV units: duv_dx or duv_dy, whichever is
    // longer in texels (duv_dx on a tie). Probe k of N lies at
    // uv + major_axis * ((k + 0.5) / N - 0.5): evenly spaced over the
    // pixel's extent, about 1 texel of the chosen level apart, equal weights.
    Vec2 major_axis;
};

// The level of detail for a pixel whose UV changes by duv_dx and duv_dy per
// pixel step. Nearest and Bilinear report lambda but sample level 0.
// Preconditions (asserted): the map is not empty, derivatives finite,
// 1 <= max_anisotropy <= 16. Cost: two square roots and a log2.
LodSelection select_lod(const MipMap& map, Vec2 duv_dx, Vec2 duv_dy, const SampleOptions& options);

// Where probe k (0 <= k < lod.probes) of a footprint centred at uv lies.
Vec2 probe_uv(const LodSelection& lod, Vec2 uv, int k);

// Filters all channels of `map` at `uv` (OBJ convention) over the footprint
// given by the derivatives, writing map.channels() floats to `out`.
// Preconditions (asserted): as select_lod, uv finite. Cost: 1 texel
// (Nearest), 4 (Bilinear), 8 (Trilinear), 8 N (Anisotropic) reads per
// channel; no allocation.
void sample(const MipMap& map, Vec2 uv, Vec2 duv_dx, Vec2 duv_dy, const SampleOptions& options, float* out);

// As above with a level of detail already selected (several lookups with one
// footprint, or a forced level in tests).
void sample(const MipMap& map, Vec2 uv, const LodSelection& lod, const SampleOptions& options, float* out);

// Bilinear filtering of all channels of one level at uv, with the given wrap
// modes. Preconditions: 0 <= level < map.level_count(), uv finite. Cost: 4
// texel reads per channel.
void sample_level(const MipMap& map, int level, Vec2 uv, Wrap wrap_u, Wrap wrap_v, float* out);

// ===========================================================================
// Cube maps (lib/texture/cube_map.cpp)

// Face order and names of OpenGL (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i) and
// Vulkan (array layer i).
enum class CubeFace : int { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

// Where a direction meets the cube: the face and (s, t) in [0, 1] on it.
// Face images are stored as every Image is, row 0 at the top, and t counts
// rows from the top: face texel (i, j) has its centre at s = (i + 0.5) / W,
// t = (j + 0.5) / H, i.e. at UV (s, 1 - t). That is the layout OpenGL
// programs upload (first image row = t = 0), so faces of standard cube maps
// and crosses load without flips.
struct CubeCoordinates {
    CubeFace face = CubeFace::PositiveX;
    double s = 0.5, t = 0.5;
};

// The face and coordinates of `direction` per the table of
// ARB_texture_cube_map / OpenGL 4.6 section 8.13 / Vulkan "Cube Map Face
// Selection" (major axis ma; s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2):
//   +x: sc = -z, tc = -y    -x: sc = +z, tc = -y
//   +y: sc = +x, tc = +z    -y: sc = +x, tc = -z
//   +z: sc = +x, tc = -y    -z: sc = -x, tc = -y
// Ties between equal magnitudes (edges, corners) follow the rule Vulkan
// recommends: "the first rule that rz wins over ry and rx, and the second
// rule that ry wins over rx", so they depend on the direction only.
// Precondition (asserted): direction finite and not zero. Cost: a few
// compares and a division.
CubeCoordinates cube_face_coordinates(Vec3 direction);

// Six faces, each a mip pyramid, indexed by CubeFace.
struct CubeMap {
    std::array<MipMap, 6> faces;
    int size() const { return faces[0].empty() ? 0 : faces[0].levels[0].width; }
    int channels() const { return faces[0].channels(); }
};

// Builds a cube map from six face images in CubeFace order, each oriented
// as CubeCoordinates says. Throws Error (InvalidInput) unless the faces are
// square, of one size and one channel count. Cost: six build_mipmap calls.
CubeMap build_cube_map(std::span<const Image, 6> faces, const MipOptions& options = {});

// Cuts the six faces (CubeFace order) out of a cross-layout image of faces
// of side n. Horizontal cross, 4n x 3n; vertical cross, 3n x 4n:
//
//        [+Y]                       [+Y]
//   [-X] [+Z] [+X] [-Z]        [-X] [+Z] [+X]
//        [-Y]                       [-Y]
//                                   [-Z]  (rotated by 180 degrees)
//
// i.e. the cube unfolded around +Z as seen from inside, with +Y up, the
// common layout of OpenGL sky boxes and of HDRShop / CubeMapGen crosses;
// every face but the vertical cross's -Z is used as it stands, and that one
// is turned by 180 degrees (it hangs below -Y, so its bottom edge meets
// -Y's). Throws Error (InvalidInput) for any other aspect ratio. Cost: one
// copy of the faces.
std::array<Image, 6> split_cube_cross(const Image& cross);

// Bilinear filtering of all channels in direction `direction`, over the
// footprint of a pixel across which the direction changes by ddir_dx and
// ddir_dy (zero: level 0). The derivatives are carried onto the face with
// the face's projection, ds = (dsc |ma| - sc d|ma|) / (2 ma^2), and then
// filtered as `options` says. Filtering clamps at the face's edges
// (non-seamless, as OpenGL without TEXTURE_CUBE_MAP_SEAMLESS): the wrap
// modes of `options` are ignored, and texels near an edge do not blend
// with the neighbouring face. Preconditions: direction finite, non-zero.
// Cost: as sample() plus a face selection.
void sample_cube(const CubeMap& map, Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy, const SampleOptions& options,
                 float* out);

// ===========================================================================
// Latitude-longitude maps (lib/texture/equirect.cpp)

// The UV (OBJ convention, v up) of `direction` in an equirectangular map
// with +y up, the convention of OpenImageIO's environment() with
// oiio:updirection = "y": u = 0.5 + atan2(-x, z) / (2 pi),
// v = 0.5 + atan2(y, sqrt(x^2 + z^2)) / pi. So +z is the image centre,
// +x is u = 0.25, -x is u = 0.75, -z is the seam u = 0 = 1, +y is the top
// row and -y the bottom row. Precondition: direction finite, non-zero.
Vec2 equirect_uv(Vec3 direction);

// Filters an equirectangular map in `direction`, over a pixel footprint as
// in sample_cube (the derivatives of u and v follow from equirect_uv's
// formula; near the poles u's footprint grows as 1 / cos(latitude), which an
// anisotropic filter follows). Wraps u (repeat), clamps v; the wrap modes
// of `options` are ignored. Preconditions: direction finite and non-zero.
void sample_equirect(const MipMap& map, Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy, const SampleOptions& options,
                     float* out);

// ===========================================================================
// Environments (lib/texture/environment.cpp, lib/texture/sky.cpp)

// Radiance arriving from a direction, whatever the source. Directions need
// not be unit length but must be finite and non-zero. The footprint variant
// filters over a pixel across which the direction changes by ddir_dx and
// ddir_dy. Single-channel maps give grey; channels past the third are
// ignored. Thread-safe (const).
class Environment {
public:
    virtual ~Environment() = default;
    virtual Vec3 radiance(Vec3 direction) const = 0;
    virtual Vec3 radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const = 0;
};

// A cube map. Point lookups are bilinear at level 0.
class CubeEnvironment final : public Environment {
public:
    explicit CubeEnvironment(CubeMap map, SampleOptions options = {});
    Vec3 radiance(Vec3 direction) const override;
    Vec3 radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const override;
    const CubeMap& map() const { return map_; }

private:
    CubeMap map_;
    SampleOptions options_;
};

// An equirectangular (latitude-longitude) map, y up (equirect_uv).
class EquirectEnvironment final : public Environment {
public:
    explicit EquirectEnvironment(MipMap map, SampleOptions options = {});
    Vec3 radiance(Vec3 direction) const override;
    Vec3 radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const override;
    const MipMap& map() const { return map_; }

private:
    MipMap map_;
    SampleOptions options_;
};

// A procedural sky, y up, in linear radiance: a gradient from `horizon` at
// elevation 0 to `zenith` straight up, with weight 1 - (1 - sin e)^2 (a
// polynomial in the direction, flat at the zenith); `ground` from
// sin e = -horizon_blend down, joined to the sky by a smoothstep; plus a sun
// disc of angular radius sun_radius (radians) and radiance `sun`, whose edge
// is a smoothstep over 10 % of the radius or over the footprint's angle if
// that is larger, so the disc neither aliases nor pops. Cost: an atan2 and
// a few products; no tables.
struct SkyOptions {
    Vec3 sun_direction{0.35, 0.6, 0.7};
    double sun_radius = 0.02;
    Vec3 sun{40, 36, 30};
    Vec3 zenith{0.10, 0.22, 0.55};
    Vec3 horizon{0.65, 0.75, 0.90};
    Vec3 ground{0.20, 0.18, 0.16};
    double horizon_blend = 0.02;   // in sin(elevation)
};

class SkyEnvironment final : public Environment {
public:
    explicit SkyEnvironment(SkyOptions options = {});
    Vec3 radiance(Vec3 direction) const override;
    Vec3 radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const override;

private:
    SkyOptions options_;
    Vec3 sun_unit_;
};

// ===========================================================================
// Solid textures (lib/texture/perlin_noise.cpp, fractal_noise.cpp,
// solid_filters.cpp, solid_textures.cpp, solid_expression.cpp)
//
// Scalar functions of a point in 3D, for baking into atlases
// (meshtex-bake) and for the preview renderer. Every function that can
// alias takes an optional `footprint`: the width of the filter over which
// the caller averages, in the function's own domain (for a bake, the
// world-space size of a texel's footprint times the object-to-texture
// scale). Footprint 0, the default, means a point sample: the plain,
// unfiltered function, bit for bit. A larger footprint removes detail the
// sample rate cannot hold:
//   - fractal noises fade out octaves above the footprint's Nyquist limit
//     and replace them by their mean (frequency clamping, Peachey in Ebert
//     et al., "Texturing & Modeling", ch. 2);
//   - periodic profiles (stripes, sin, ring sawtooth, checker) are box
//     filtered analytically over the width of their argument.
// The width of an argument such as x + K turbulence(p) follows from the
// footprint by the rules of "widths" below (fbm_width), so built-ins and
// expressions filter alike. All of it is deterministic and thread-safe,
// without allocation per evaluation.

// Ken Perlin's improved noise (SIGGRAPH 2002), bit for bit the value of his
// Java reference in double: perlin_noise(3.14, 42, 7) = 0.13691995878400012.
// Period 256 in each axis, exactly 0 at every integer lattice point, mean 0,
// range about [-1.03, 1.03] (not [-1, 1]), band limited to about one cycle
// per lattice unit. Gradients come from a 16-entry table equal to the
// reference's grad(). Coordinates must be finite and below 2^31 in
// magnitude; beyond (and for NaN) the result is NaN. Cost: 8 gradient dot
// products, some 15-20 ns; no tables built at run time.
double perlin_noise(double x, double y, double z);
inline double perlin_noise(Vec3 p) { return perlin_noise(p.x, p.y, p.z); }

// Statistics of perlin_noise, measured once with a throwaway program over
// 2^25 uniformly random points of its 256^3 period (std::mt19937_64 seed
// 12345; standard error below 1e-4 for each figure): mean 0.000045,
// standard deviation 0.270468, E|n| 0.220475, min -0.99869, max 1.00372,
// RMS |grad n| 1.22454. They agree with solid.md's published figures (E|n|
// 0.2204, std 0.2705 over 16.7 M samples); the tests re-measure them over
// 200 000 other points.
// E|n|, the mean that frequency clamping puts in place of a |noise| octave.
inline constexpr double kPerlinMeanAbs = 0.2205;
// The standard deviations of n and of |n| (sqrt(E n^2 - E|n|^2)).
inline constexpr double kPerlinStd = 0.2705;
inline constexpr double kPerlinStdAbs = 0.1567;
// The root mean square of |grad n| over the same points (central differences,
// h = 1e-6, every 8th point): the typical slope, used to turn a footprint into
// the width of a noise value.
inline constexpr double kPerlinRmsGradient = 1.2245;

// Parameters of a fractal sum: octave i has frequency lacunarity^i and
// amplitude gain^i.
struct FractalOptions {
    int octaves = 6;          // 0 .. 30
    double lacunarity = 2;    // >= 1
    double gain = 0.5;
};

// The shift added to octave i's point: 0 for octave 0, i * (0.381966...,
// 0.292893..., 0.133975...) beyond, so that octaves do not share the
// lattice's zeros (without it fbm and turbulence vanish at every integer
// point). fbm and turbulence evaluate noise at p * lacunarity^i + octave_offset(i).
Vec3 octave_offset(int octave);

// How much of an octave of noise of `frequency` (cycles per unit, 1 for the
// plain noise) survives a filter of width `footprint`: Peachey's clamp with
// cutoff c = 0.5 / footprint (Nyquist), 1 up to c / 2, fading linearly to 0
// at c, i.e. over one octave: clamp(2 (c - f) / c, 0, 1). 1 when footprint
// is 0 (or not positive). Cost: a few flops.
double octave_weight(double frequency, double footprint);

// Fractional Brownian motion: sum over octaves of
//   gain^i (w_i n(p l^i + o_i) + (1 - w_i) 0),   w_i = octave_weight(l^i, footprint),
// with n = perlin_noise, l the lacunarity and o_i = octave_offset(i), so
// footprint 0 gives the plain sum. Not normalised: the range grows with
// the octaves (about +-1.03 / (1 - gain)). Preconditions (asserted):
// 0 <= octaves <= 30, lacunarity >= 1 and finite, gain finite; footprint
// >= 0 (NaN counts as 0). Cost: one noise per octave
// whose weight is not 0, so a large footprint makes it cheaper.
double fbm(Vec3 p, const FractalOptions& options = {}, double footprint = 0);

// Turbulence (Perlin 1985): as fbm with |n| in place of n, and a faded
// octave's missing part replaced by its mean kPerlinMeanAbs, so that
// clamping keeps the brightness:
//   sum gain^i (w_i |n(p l^i + o_i)| + (1 - w_i) kPerlinMeanAbs).
// Same preconditions and cost as fbm.
double turbulence(Vec3 p, const FractalOptions& options = {}, double footprint = 0);

// Widths. A value v computed from the point carries a width: the typical
// amount v changes across the footprint. The point p has width `footprint`;
// an fbm of a point of width w (octave weights w_i, amplitudes a_i = gain^i,
// frequencies f_i = l^i) has the width
//   sqrt((kPerlinRmsGradient w)^2 sum_i (a_i f_i w_i)^2
//        + 12 kPerlinStd^2 sum_i (a_i (1 - w_i))^2),
// the RMS slope of the octaves that are kept plus the spread of those that
// were replaced by their mean (a spread of standard deviation s is as wide
// as a box of width sqrt(12) s), taken as uncorrelated. So a stripe
// profile of an argument distorted by clamped noise still blurs by what the
// clamping removed. turbulence_width is the same with kPerlinStdAbs; a
// single noise is fbm_width({1}, w). Both are 0 for footprint 0. The
// expression language adds |a| w_b + |b| w_a for products, w_a + w_b for
// sums and so on (see SolidExpression). Cost: one loop over the octaves,
// no noise.
double fbm_width(const FractalOptions& options, double footprint);
double turbulence_width(const FractalOptions& options, double footprint);

// sin(a) averaged over a box of width `width` in a: sin(a) sinc(width / 2),
// where sinc(t) = sin(t) / t, taken as 0 beyond its first zero (width >= 2 pi,
// a full period) so that the contrast fades rather than inverts. width 0
// (or not positive): exactly std::sin(a). Cost: one or two sin.
double filtered_sin(double a, double width);
double filtered_cos(double a, double width);

// a - floor(a) (a sawtooth of period 1) averaged over a box of width
// `width`, exactly: (F(a + width/2) - F(a - width/2)) / width with
// F(t) = floor(t) / 2 + frac(t)^2 / 2. width 0: exactly a - floor(a).
double filtered_frac(double a, double width);

// The stripe profile of Perlin's 1985 marble: 0.5 + 0.5 sin(pi s), period 2
// in s, 1 at s = 1/2 mod 2 and 0 at s = -1/2; box filtered over a width of
// `width` in s (filtered_sin of pi s over pi width). Cost: one sin.
double stripes(double s, double width = 0);

// Marble: stripes(frequency x + distortion turbulence(p scale, octaves)),
// with the turbulence clamped at footprint * scale and the stripes filtered
// over the width frequency footprint + distortion turbulence_width(...). Cost:
// one turbulence and a sin. The expression
//   stripes(x + 4*turbulence(p*2, 6))
// is the default marble, bit for bit.
struct MarbleOptions {
    double frequency = 1;    // stripes per 2 units of x
    double distortion = 4;   // K
    double scale = 2;        // of the turbulence's domain
    int octaves = 6;
};
double marble(Vec3 p, const MarbleOptions& options = {}, double footprint = 0);

// Wood: rings around the z axis, filtered_frac(frequency sqrt(x^2 + y^2) +
// distortion fbm(p scale, octaves)) in [0, 1): with no distortion the ring
// edges (the jumps from 1 to 0) lie at radius k / frequency. The argument's
// width is frequency footprint + distortion fbm_width(...). Cost: one
// fbm and a sqrt.
struct WoodOptions {
    double frequency = 8;      // rings per unit of radius
    double distortion = 0.5;
    double scale = 2;
    int octaves = 1;
};
double wood(Vec3 p, const WoodOptions& options = {}, double footprint = 0);

// Granite after the RenderMan Companion: sum_{i < octaves} |0.5 - u(4 f p)| / f
// with unsigned noise u = 0.5 + 0.5 n and f = 2^i, i.e.
// 0.5 turbulence(p * 4 scale, octaves), clamped at footprint * 4 scale.
// The expression 0.5*turbulence(p*4, 6) is the default granite, bit for bit.
struct GraniteOptions {
    double scale = 1;
    int octaves = 6;
};
double granite(Vec3 p, const GraniteOptions& options = {}, double footprint = 0);

// A 3D checkerboard of cubes of side `size`: 1 where
// floor(x / size) + floor(y / size) + floor(z / size) is even, else 0.
// Box filtered over a cube of side footprint exactly (the parity is a
// product of three square waves, each filtered on its own), so it fades to
// 0.5 as the footprint grows. Cost: three floors, no transcendental.
struct CheckerOptions {
    double size = 1;   // > 0
};
double checker(Vec3 p, const CheckerOptions& options = {}, double footprint = 0);

// A custom solid texture written as an expression, compiled once into a
// compact stack program and evaluated per point. Grammar (EBNF):
//
//   expression = term { ( "+" | "-" ) term } ;
//   term       = unary { ( "*" | "/" ) unary } ;
//   unary      = ( "-" | "+" ) unary | primary ;
//   primary    = number | name | call | "(" expression ")" ;
//   call       = name "(" [ expression { "," expression } ] ")" ;
//   number     = digits [ "." [ digits ] ] [ exponent ] | "." digits [ exponent ] ;
//   exponent   = ( "e" | "E" ) [ "+" | "-" ] digits ;
//   name       = letter { letter | digit | "_" } ;   (letter includes "_")
//
// Spaces and tabs may separate tokens. All operators are left associative;
// * and / bind tighter than + and -, unary signs tighter than both.
// Values are scalars or 3-vectors. Names: x, y, z (scalars), p (the point,
// a vector), pi. + - * / work on two scalars, two vectors (componentwise)
// or a vector and a scalar (the scalar applied to every component); unary
// minus on both. Functions ("s" scalar, "v" vector, "k" a constant scalar:
// any expression without x, y, z or p, folded at compile time):
//   noise(v) | noise(s, s, s)          perlin_noise
//   fbm(v, k octaves [, k lacunarity [, k gain]])      fbm
//   turbulence(v, k octaves [, k lacunarity [, k gain]])
//   stripes(s)  sin(s)  cos(s)  abs(s)  floor(s)  frac(s)  sqrt(s)
//   min(s, s)  max(s, s)  clamp(s, s lo, s hi)  mix(s a, s b, s t) = a + t (b - a)
//   length(v)  vec(s, s, s)
//   marble(v [, k frequency, k distortion, k scale, k octaves])
//   wood(v [, k frequency, k distortion, k scale, k octaves])
//   granite(v [, k scale, k octaves])
//   checker(v [, k size])
// Built-in parameters default as their Options structs do. The whole
// expression must be a scalar.
//
// Footprints: evaluate(p, footprint) gives p the width `footprint` and
// propagates widths as first-order bounds: w(a + b) = w(a - b) = w_a + w_b,
// w(a b) = |a| w_b + |b| w_a, w(a / b) = (|a| w_b + |b| w_a) / b^2,
// w(-a) = w(abs a) = w(frac a) = w_a, w(sin a) = w(cos a) = w_a,
// w(floor a) = 0, w(sqrt a) = min(sqrt w_a, w_a / (2 sqrt a)),
// w(min), w(max) = the larger, w(clamp a ..) = w_a, w(mix a b t) =
// |1 - t| w_a + |t| w_b + |b - a| w_t, w(vec(a, b, c)) = max(w_a, w_b, w_c),
// w(length v) = w_v, w(stripes s) = pi/2 w_s, with |v| the Euclidean length
// of a vector and b^2 the smallest squared component of a vector divisor;
// constants have width 0. noise(v) is fbm(v, 1): one octave, faded to 0
// as its argument's width passes 1/4. noise, fbm and turbulence clamp
// their octaves at their argument's width and give fbm_width() or
// turbulence_width();
// stripes, sin, cos and frac are box filtered over their argument's width;
// the built-ins get their argument's width as their footprint, and their
// results have width 0 (they are filtered already). With footprint 0 no
// width is computed and the result is the unfiltered expression, bit for
// bit the same operations in double as the C++ functions above.
class SolidExpression {
public:
    // Compiles `text`. Throws Error(ExitStatus::Usage, "", message) on any
    // error, the message beginning "column N: " (N counts bytes from 1) and
    // naming what was expected or wrong: an unexpected character, a
    // malformed number, a missing ")" or ",", an unknown name or function,
    // a wrong argument count or type, a parameter that is not a constant or
    // out of range, a vector result, nesting beyond 64 stack levels. Cost:
    // linear in the text.
    explicit SolidExpression(std::string_view text);

    // The expression's value at p, filtered over `footprint` (>= 0, see
    // above). Thread-safe; no allocation. Cost: the sum of its operations,
    // a few ns each, plus the noise calls.
    double evaluate(Vec3 p, double footprint = 0) const;

    // Number of instructions of the compiled program (after folding).
    size_t size() const { return code_.size(); }

    struct Instruction {
        uint8_t op = 0;
        uint8_t argc = 0;
        double k[4] = {0, 0, 0, 0};   // a constant, or a built-in's parameters
    };

private:
    std::vector<Instruction> code_;
    int max_depth_ = 0;
};

// A solid texture seen as a colour: what the preview renderer evaluates per
// pixel (raster::RenderOptions::solid) and meshtex-bake bakes
// (bake::SolidTexture). `p` is a surface point in the mesh's coordinates,
// `footprint` the width (in the same units) over which the caller averages,
// 0 for a point sample. Returns linear RGB. Implementations are thread-safe.
class SolidShader {
public:
    virtual ~SolidShader() = default;
    virtual Vec3 colour(Vec3 p, double footprint) const = 0;
};

}  // namespace meshtex::texture
