// The preview renderer's fragment shader: normals (interpolated, normal or
// bump mapped), the albedo, Blinn-Phong with shadows, the environment term,
// and the wireframe and seam overlays.
#include "preview_shading.h"

#include "environment_shading.h"

#include <meshtex/imageops.h>

#include <cmath>
#include <numbers>

namespace meshtex::render::detail {

namespace {

// The mean of the square wave +1 on [2k, 2k + 1), -1 on [2k + 1, 2k + 2) over
// [x - w/2, x + w/2], from its integral, the triangle wave.
double filtered_square(double x, double w) {
    if (!(w > 1e-6)) return std::fmod(std::floor(x), 2.0) == 0 ? 1 : -1;
    auto integral = [](double t) {
        t -= 2 * std::floor(t / 2);
        return t < 1 ? t : 2 - t;
    };
    return (integral(x + w / 2) - integral(x - w / 2)) / w;
}

Vec3 rgb(const float* texel, int channels) {
    if (channels < 3) return {texel[0], texel[0], texel[0]};
    return {texel[0], texel[1], texel[2]};
}

// x^e for x in [0, 1]: by repeated squaring when e is a whole number up to
// 1024 (shininess is, unless a map sets it), a few multiplications instead of
// std::pow, otherwise the costliest call of the shader; equal to within a few
// ulps.
double highlight_power(double x, double e) {
    if (!(e >= 0 && e <= 1024 && e == std::floor(e))) return std::pow(x, e);
    double result = 1;
    for (auto n = unsigned(e); n; n >>= 1, x *= x)
        if (n & 1) result *= x;
    return result;
}

const Vec3 kWireInk{0.005, 0.005, 0.005};
const Vec3 kSeamInk{1, 0, 1};   // magenta: no shading of a grey or textured preview produces it

}  // namespace

void Shading::operator()(const Fragment& f, float* out) const {
    Tri t{f.triangle, scene.triangle_positions(f.triangle), scene.corners(scene.normal, f.triangle), {}};
    if (!scene.uv.values.empty()) t.uv = scene.corners(scene.uv, f.triangle);
    const Vec3 p = interpolate(f, t.p[0], t.p[1], t.p[2]);
    Vec3 m = interpolate(f, t.n[0], t.n[1], t.n[2]);
    const bool degenerate_normal = !(length(m) > 1e-12);
    if (degenerate_normal) m = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    const Vec3 geometric = normalized(m, m);
    Vec3 n = geometric;
    if (options.normal_map) n = normal_mapped(f, t, n);
    if (options.bump) n = bumped(f, t, n);
    const double facing = f.front_facing ? 1 : -1;
    n = n * facing;
    Vec3 colour;
    if (options.view == PreviewView::Normals) {
        colour = {imageops::srgb_to_linear(float(n.x * 0.5 + 0.5)), imageops::srgb_to_linear(float(n.y * 0.5 + 0.5)),
                  imageops::srgb_to_linear(float(n.z * 0.5 + 0.5))};
    } else {
        colour = lit(f, t, p, n, geometric, albedo(f, t));
        if (options.environment && options.environment_surface != EnvironmentSurface::None) {
            // The unit normal's derivative: that of m without its part along m
            // (none where m fell back to the flat normal).
            const Vec3 dm_dx = degenerate_normal ? Vec3{} : interpolate_dx(f, t.n[0], t.n[1], t.n[2]);
            const Vec3 dm_dy = degenerate_normal ? Vec3{} : interpolate_dy(f, t.n[0], t.n[1], t.n[2]);
            const double inv = facing / length(m);
            auto unit_derivative = [&](Vec3 dm) { return (dm - geometric * dot(geometric, dm)) * inv; };
            const SurfacePoint s{p,
                                 interpolate_dx(f, t.p[0], t.p[1], t.p[2]),
                                 interpolate_dy(f, t.p[0], t.p[1], t.p[2]),
                                 n,
                                 unit_derivative(dm_dx),
                                 unit_derivative(dm_dy)};
            colour = environment_term(options, s, eye, colour);
        }
    }
    if (options.wireframe) colour = edge_lines(f, scene.polygon_edges[f.triangle], colour, kWireInk);
    if (options.show_seams) colour = edge_lines(f, scene.seam_edges[f.triangle], colour, kSeamInk);
    out[0] = float(colour.x), out[1] = float(colour.y), out[2] = float(colour.z);
}

// All channels of `map` at the fragment's UV, filtered over its footprint.
void Shading::sample_map(const texture::MipMap& map, const Fragment& f, const Tri& t, float* texel) const {
    const Vec2 uv = interpolate(f, t.uv[0], t.uv[1], t.uv[2]);
    const Vec2 dx = interpolate_dx(f, t.uv[0], t.uv[1], t.uv[2]);
    const Vec2 dy = interpolate_dy(f, t.uv[0], t.uv[1], t.uv[2]);
    texture::sample(map, uv, dx, dy, options.sampler, texel);
}

Vec3 Shading::albedo(const Fragment& f, const Tri& t) const {
    if (options.solid && options.view == PreviewView::Shaded) return solid_albedo(f, t);
    if (options.view == PreviewView::UvChecker) {
        const Vec2 uv = interpolate(f, t.uv[0], t.uv[1], t.uv[2]);
        const Vec2 dx = interpolate_dx(f, t.uv[0], t.uv[1], t.uv[2]);
        const Vec2 dy = interpolate_dy(f, t.uv[0], t.uv[1], t.uv[2]);
        const double k = options.checker_squares;
        const double su = filtered_square(uv.x * k, (std::abs(dx.x) + std::abs(dy.x)) * k);
        const double sv = filtered_square(uv.y * k, (std::abs(dx.y) + std::abs(dy.y)) * k);
        const double t = 0.5 + 0.5 * su * sv;
        const double v = 0.08 + (0.8 - 0.08) * t;
        return {v, v, v};
    }
    if (options.albedo) {
        float texel[16];
        sample_map(*options.albedo, f, t, texel);
        return rgb(texel, options.albedo->channels());
    }
    return options.base_colour;
}

// The solid texture at the fragment's surface point, filtered over the
// larger of the point's steps across a pixel.
Vec3 Shading::solid_albedo(const Fragment& f, const Tri& t) const {
    const double footprint = std::max(length(interpolate_dx(f, t.p[0], t.p[1], t.p[2])),
                                      length(interpolate_dy(f, t.p[0], t.p[1], t.p[2])));
    return options.solid->colour(interpolate(f, t.p[0], t.p[1], t.p[2]), footprint);
}

// dP/du and dP/dv of triangle t (constant over it), or false when its UVs
// have no area.
bool Shading::surface_derivatives(const Tri& t, Vec3& pu, Vec3& pv) const {
    const Vec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
    const Vec2 t1 = t.uv[1] - t.uv[0], t2 = t.uv[2] - t.uv[0];
    const double det = cross2(t1, t2);
    if (!(std::abs(det) > 1e-300)) return false;
    pu = (e1 * t2.y - e2 * t1.y) * (1 / det);
    pv = (e2 * t1.x - e1 * t2.x) * (1 / det);
    return true;
}

Vec3 Shading::normal_mapped(const Fragment& f, const Tri& t, Vec3 n) const {
    Vec3 tangent, bitangent, frame_n = n;
    if (!scene.tangent.values.empty()) {
        // MikkTSpace's pixel shader: unnormalised interpolated vectors.
        const Corners<Vec3> tc = scene.corners(scene.tangent, t.index);
        const double sign = scene.tangent_sign[scene.corner_indices(t.index, scene.tangent.indices)[0]];
        frame_n = interpolate(f, t.n[0], t.n[1], t.n[2]);
        tangent = interpolate(f, tc[0], tc[1], tc[2]);
        bitangent = cross(frame_n, tangent) * sign;
    } else {
        Vec3 pu, pv;
        if (!surface_derivatives(t, pu, pv)) return n;
        const Vec3 across = pu - n * dot(n, pu);
        tangent = normalized(across, across);
        bitangent = cross(n, tangent) * (dot(cross(pu, pv), n) < 0 ? -1 : 1);
    }
    float texel[16];
    sample_map(*options.normal_map, f, t, texel);
    const double tx = texel[0] * 2.0 - 1, ty = (texel[1] * 2.0 - 1) * (options.normal_map_y_down ? -1 : 1),
                 tz = texel[2] * 2.0 - 1;
    const Vec3 mapped = normalized(tangent * tx + bitangent * ty + frame_n * tz, n);
    return length(mapped) > 0 ? mapped : n;
}

Vec3 Shading::bumped(const Fragment& f, const Tri& t, Vec3 n) const {
    Vec3 pu, pv;
    if (!surface_derivatives(t, pu, pv)) return n;
    const texture::MipMap& map = *options.bump;
    const Vec2 uv = interpolate(f, t.uv[0], t.uv[1], t.uv[2]);
    const texture::LodSelection lod =
        texture::select_lod(map, interpolate_dx(f, t.uv[0], t.uv[1], t.uv[2]),
                            interpolate_dy(f, t.uv[0], t.uv[1], t.uv[2]), options.sampler);
    const int level = options.sampler.filter == texture::MipFilter::Trilinear ||
                              options.sampler.filter == texture::MipFilter::Anisotropic
                          ? lod.level0
                          : 0;
    const Image& image = map.levels[size_t(level)];
    const double du = 1.0 / image.width, dv = 1.0 / image.height;
    float h0[16], h1[16];
    auto height = [&](Vec2 at, float* out) {
        texture::sample_level(map, level, at, options.sampler.wrap_u, options.sampler.wrap_v, out);
        return double(out[0]);
    };
    const double hu = options.bump_scale * (height(uv + Vec2{du, 0}, h0) - height(uv - Vec2{du, 0}, h1)) / (2 * du);
    const double hv = options.bump_scale * (height(uv + Vec2{0, dv}, h0) - height(uv - Vec2{0, dv}, h1)) / (2 * dv);
    // Blinn 1978 with N = P_u x P_v; sigma keeps N' on the side of n for mirrored UVs.
    const double sigma = dot(cross(pu, pv), n) < 0 ? -1 : 1;
    const Vec3 perturbed = n * length(cross(pu, pv)) + (cross(n, pv) * hu - cross(n, pu) * hv) * sigma;
    return normalized(perturbed, n);
}

Vec3 Shading::lit(const Fragment& f, const Tri& t, Vec3 p, Vec3 n, Vec3 geometric_n, Vec3 albedo) const {
    const Vec3 v = normalized(eye - p, eye - p);
    const double nl = dot(n, light);
    double k = options.ambient;
    Vec3 highlight{};
    if (nl > 0) {
        const double visible = shadow ? shadow->lit(p, geometric_n) : 1;
        k += options.diffuse * nl * visible;
        if (options.specular > 0 && visible > 0) {
            float texel[16];
            double exponent = options.shininess;
            if (options.shininess_map) {
                sample_map(*options.shininess_map, f, t, texel);
                exponent = map_shininess(texel[0]);
            }
            Vec3 colour{1, 1, 1};
            if (options.specular_map) {
                sample_map(*options.specular_map, f, t, texel);
                colour = rgb(texel, options.specular_map->channels());
            }
            const double nh = std::max(0.0, dot(n, normalized(light + v, light + v)));
            const double norm = (exponent + 8) / (8 * std::numbers::pi);   // Giesen 2009
            highlight = colour * (options.specular * norm * highlight_power(nh, exponent) * visible);
        }
    }
    return albedo * k + highlight;
}

// A tent of unit area across each edge in `edges`: full weight on the edge,
// none a pixel away. b_k / |grad b_k| is the distance to the edge where
// b_k = 0, in samples (exact for screen-linear weights, first-order under
// perspective, which is what matters near the edge).
Vec3 Shading::edge_lines(const Fragment& f, EdgeBits edges, Vec3 colour, Vec3 ink) const {
    const double b[3] = {1 - f.b1 - f.b2, f.b1, f.b2};
    const double gx[3] = {-f.db1_dx - f.db2_dx, f.db1_dx, f.db2_dx};
    const double gy[3] = {-f.db1_dy - f.db2_dy, f.db1_dy, f.db2_dy};
    double alpha = 0;
    for (int k = 0; k < 3; ++k) {
        if (!(edges & (1 << k))) continue;
        const double g = std::hypot(gx[k], gy[k]);
        if (!(g > 0)) continue;
        const double d = std::max(0.0, b[k]) / g * sample_scale;
        alpha = std::max(alpha, 1 - d);
    }
    return colour * (1 - alpha) + ink * alpha;
}

}  // namespace meshtex::render::detail
