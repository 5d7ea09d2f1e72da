// meshtex texture: sampling images at UV coordinates. Point samplers
// (nearest, bilinear, bicubic) with repeat / clamp / mirror wrap, in the
// texel convention of docs/architecture.md: texel (i, j), row j counted from the top,
// has its centre at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H, so sampling at
// a texel centre returns that texel's value under every filter.
//
// Below the point samplers: the samplers of the preview renderer. A mip
// pyramid in linear light, level-of-detail sampling from analytic
// derivatives (nearest, bilinear, trilinear, anisotropic, per Vulkan's
// textures.adoc), and environment maps (cube maps, latitude-longitude maps,
// a procedural sky) behind one interface. All of it in float, with no
// allocation per sample. Solid (3D procedural) textures are in solid.h.
#pragma once

#include <meshtex/core.h>

#include <array>
#include <memory>
#include <span>
#include <string>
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
// Mip pyramid (lib/texture/mipmap.cpp)

struct MipOptions {
    // Whether the colour channels of the source are sRGB-encoded. They are
    // decoded with imageops::srgb_to_linear before any filtering, so the
    // pyramid holds linear light; alpha and data channels are never converted.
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

// A photographer's studio, y up, in linear radiance: what meshtex-render
// reflects, refracts and shows behind a mesh when no environment image is
// given. Sky: `horizon` at elevation 0 to `zenith` straight up (weight
// 1 - (1 - sin e)^2), with two soft-edged round light boxes, the key of
// radiance `key` and angular radius key_radius about key_direction (upper
// front left, where the preview's light comes from) and a dimmer `fill`
// opposite it, low behind on the right. Ground: the infinite floor y = -1 seen
// from the origin, a checker of `ground` and `ground` * (1 - checker_contrast)
// in squares of checker_size, box-filtered over the footprint on the floor
// (per floor axis: its contrast fades out as a square shrinks below the
// footprint, so it neither aliases nor moires towards the horizon), darkening from the
// horizon haze (`horizon` * horizon_haze) at the horizon band, so the
// horizon reads as a line and the floor as a floor: reflected and refracted
// floor reads as floor, not as holes in the background. Every term is a
// smooth function of the direction and the footprint. Cost: a few products,
// two smoothsteps per box; no tables.
struct StudioOptions {
    Vec3 key_direction{-0.45, 0.75, 0.5};
    double key_radius = 0.45;                // radians
    Vec3 key{3.0, 2.9, 2.7};
    Vec3 fill_direction{0.6, 0.25, -0.75};
    double fill_radius = 0.6;
    Vec3 fill{0.9, 0.95, 1.1};
    Vec3 zenith{0.30, 0.34, 0.42};
    Vec3 horizon{0.80, 0.80, 0.78};
    Vec3 ground{0.30, 0.28, 0.26};
    double checker_size = 0.5;               // floor units (the floor is 1 below the eye)
    double checker_contrast = 0.25;
    double horizon_haze = 0.5;
    double horizon_blend = 0.03;             // in sin(elevation): the band joining floor and sky
};

class StudioEnvironment final : public Environment {
public:
    explicit StudioEnvironment(StudioOptions options = {});
    Vec3 radiance(Vec3 direction) const override;
    Vec3 radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const override;

private:
    Vec3 floor(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const;
    StudioOptions options_;
    Vec3 key_unit_, fill_unit_;
};

// The environment an image holds, told by its aspect: 2:1 is a
// latitude-longitude map (EquirectEnvironment), 4:3 or 3:4 a cube cross
// (split_cube_cross, CubeEnvironment); each mipmapped with `mip` (for colour
// images, mip.srgb). `name` is the file the image came from, for errors.
// Throws Error(InvalidInput, name, "WxH: an environment is a 2:1
// latitude-longitude map or a 4:3 or 3:4 cube cross") for any other aspect,
// and what build_mipmap, build_cube_map and the environments throw. Cost:
// the mip pyramid(s) of the image. (lib/texture/environment_from_image.cpp)
std::unique_ptr<Environment> environment_from_image(const Image& image, const MipOptions& mip,
                                                    const std::string& name);

}  // namespace meshtex::texture
