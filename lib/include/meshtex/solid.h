// meshtex solid textures, part of the texture module: noise
// (lib/texture/perlin_noise.cpp, fractal_noise.cpp), filtered profiles
// (solid_filters.cpp), the built-ins (solid_textures.cpp) and the expression
// language (solid_expression.cpp). The image samplers are in texture.h.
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
#pragma once

#include <meshtex/core.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::texture {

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
// RMS |grad n| 1.22454. They agree with docs/solid-textures.md (E|n|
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

namespace detail {
struct SolidProgram;   // the compiled form of a SolidExpression
}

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
    size_t size() const;

private:
    // The instructions are the texture module's own (solid_program.h); the
    // program is immutable once compiled, so copies share it.
    std::shared_ptr<const detail::SolidProgram> program_;
};

// A solid texture seen as a colour: what the preview renderer evaluates per
// pixel (render::RenderOptions::solid) and meshtex-bake bakes (SolidTexture,
// below). `p` is a surface point in the mesh's coordinates, `footprint` the
// width (in the same units) over which the caller averages, 0 for a point
// sample. Returns linear RGB. Implementations are thread-safe.
class SolidShader {
public:
    virtual ~SolidShader() = default;
    virtual Vec3 colour(Vec3 p, double footprint) const = 0;
};

// ===========================================================================
// Solid texture specification (lib/texture/solid_texture.cpp, colour_ramp.cpp)

// Which coordinates feed the texture. meshtex's readers apply every
// transform a file carries (glTF node matrices) and hand over one mesh, so
// for any mesh read from a file Object and World are the same positions,
// the raw ones; both names exist so that pipelines can say what they mean.
// Normalised maps the bounding box into the unit cube, p' = (p - min) / L
// with L the longest side of the box (aspect kept), so a texture's scale
// means the same on every mesh whatever its units.
enum class Space : uint8_t { Object, World, Normalised };
// "normalized" is an alias of "normalised".
inline constexpr NamedValue<Space> kSpaceNames[] = {
    {"object", Space::Object}, {"world", Space::World}, {"normalised", Space::Normalised},
    {"normalized", Space::Normalised}
};
constexpr std::string_view name(Space value) { return name_in(kSpaceNames, value); }
constexpr std::optional<Space> parse_space(std::string_view text) { return parse_in<Space>(kSpaceNames, text); }

// A colour ramp: stops at ascending positions, each a linear RGB colour;
// values between stops interpolate in linear light, values outside clamp to
// the end stops. Empty: no ramp (grey data output).
struct RampStop {
    double position = 0;
    Vec3 linear;
};
struct Ramp {
    std::vector<RampStop> stops;
    bool empty() const { return stops.empty(); }
    // The colour at t. Precondition: not empty. Cost: a search over the stops.
    Vec3 at(double t) const;
};

// Parses a ramp: a name (grey, marble, wood, granite) or stops
// "POS:RRGGBB,POS:RRGGBB,..." with POS ascending numbers and RRGGBB sRGB
// hex colours (decoded with imageops::srgb_to_linear). Throws
// Error(Usage) naming the malformed stop. Cost: linear in the text.
Ramp parse_ramp(std::string_view text);

// The expression a built-in texture name stands for, or `text` itself when
// it is not one: stripes = stripes(x), marble = marble(p), wood = wood(p),
// granite = granite(p), checker-3d (or checker) = checker(p). Parameters are
// given through the expression form, e.g. "marble(p, 2, 4, 2, 8)".
std::string texture_expression(std::string_view text);

// Checks that `texture` (a built-in name or an expression) compiles, so a
// program can report a bad --texture as a usage error before it reads any
// input. Throws the Error(Usage, "", "texture 'TEXT': column N: ...") that
// SolidTexture's constructor would. Cost: one compile, linear in the text.
void check_solid_texture(std::string_view texture);

// A solid texture as both the baker and the renderer (meshtex-render
// --solid) evaluate it: the expression, the map from object coordinates to
// texture coordinates, and the ramp. Thread-safe (const).
class SolidTexture final : public SolidShader {
public:
    // Compiles `texture` (a built-in name or an expression). `bounds` (the
    // mesh's bounding box) is used by Space::Normalised only. Throws
    // Error(Usage, "", "texture 'TEXT': column N: ...") for a bad
    // expression, Error(InvalidInput) for Normalised with an empty or
    // non-finite box.
    SolidTexture(std::string_view texture, Ramp ramp, Space space, const Box3& bounds);

    // The scalar texture at object-space point p, filtered over an object-space
    // footprint of width `footprint` (0: a point sample).
    double value(Vec3 p, double footprint = 0) const;
    // value() through the ramp, in linear RGB; (v, v, v) without a ramp.
    Vec3 colour(Vec3 p, double footprint = 0) const override;
    bool coloured() const { return !ramp_.empty(); }

    // Texture coordinates are (p - origin) * scale.
    Vec3 origin() const { return origin_; }
    double scale() const { return scale_; }

private:
    SolidExpression expression_;
    Ramp ramp_;
    Vec3 origin_;
    double scale_ = 1;
};

}  // namespace meshtex::texture
