// The preview renderer: a mesh triangulated, projected and drawn with the
// screen-space rasterizer, shaded per pixel in linear light.
#include <meshtex/raster.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace meshtex::raster {

namespace {

Vec3 normalized(Vec3 v) {
    const double l = length(v);
    return l > 0 ? v * (1 / l) : v;
}

// The mesh as triangles, with every attribute the shader reads per corner
// (three per triangle), so a fragment reads its triangle's data contiguously.
struct Scene {
    std::vector<ClipPosition> clip;   // per vertex
    std::vector<uint32_t> indices;    // three per triangle
    std::vector<Vec3> position;       // per corner
    std::vector<Vec3> normal;         // per corner
    std::vector<Vec2> uv;             // per corner, or empty
    std::vector<Vec3> tangent;        // per corner, or empty (the mesh has none, or no map needs them)
    std::vector<double> tangent_sign; // per corner, the MikkTSpace w
    // Per triangle: bit k set when the edge opposite corner k is an edge of
    // the input polygon, not a diagonal of its fan.
    std::vector<uint8_t> polygon_edges;
};

Scene build_scene(const Mesh& input, const Camera& camera, bool need_uv, bool need_tangents) {
    // A face of n corners becomes n - 2 consecutive fan triangles (v0, vk+1, vk+2).
    std::vector<uint8_t> polygon_edges;
    for (size_t f = 0; f < input.face_count(); ++f) {
        const uint32_t n = input.face_size(f);
        for (uint32_t k = 0; k + 2 < n; ++k)
            polygon_edges.push_back(uint8_t(1 | (k + 3 == n ? 2 : 0) | (k == 0 ? 4 : 0)));
    }
    // Triangle meshes are used as they are: no copy of a large mesh.
    Mesh triangulated;
    if (!input.is_triangle_mesh()) {
        triangulated = input;
        triangulate(triangulated);
    }
    const Mesh& mesh = input.is_triangle_mesh() ? input : triangulated;
    Scene s;
    s.polygon_edges = std::move(polygon_edges);
    s.indices = mesh.face_vertices;
    s.clip.resize(mesh.positions.size());
    parallel_for(mesh.positions.size(), 4096, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) s.clip[v] = camera.clip(mesh.positions[v]);
    });
    const size_t corners = mesh.corner_count();
    s.position.resize(corners);
    s.normal.resize(corners);
    std::vector<Vec3> smooth;
    if (!mesh.normal.present()) smooth = smooth_vertex_normals(mesh, mesh.positions);
    if (need_uv) s.uv.resize(corners);
    const bool tangents = need_tangents && mesh.tangent.present();
    if (tangents) s.tangent.resize(corners), s.tangent_sign.resize(corners);
    parallel_for(corners, 4096, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            s.position[c] = mesh.positions[mesh.face_vertices[c]];
            if (mesh.normal.present()) {
                const double* n = mesh.normal.value(mesh.normal.indices[c]);
                s.normal[c] = {n[0], n[1], n[2]};
            } else {
                s.normal[c] = smooth[mesh.face_vertices[c]];
            }
            if (need_uv) {
                const double* t = mesh.uv.value(mesh.uv.indices[c]);
                s.uv[c] = {t[0], t[1]};
            }
            if (tangents) {
                const double* t = mesh.tangent.value(mesh.tangent.indices[c]);
                s.tangent[c] = {t[0], t[1], t[2]};
                s.tangent_sign[c] = t[3] < 0 ? -1 : 1;
            }
        }
    });
    return s;
}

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

struct Shading {
    const RenderOptions& options;
    const Scene& scene;
    Vec3 eye, light;          // world space, light unit length
    double sample_scale;      // pixels per sample (1 / supersampling factor)
    double specular_norm;     // (s + 8) / (8 pi)

    void operator()(const Fragment& f, float* out) const {
        const size_t c = size_t(f.triangle) * 3;
        const Vec3 p = interpolate(f, scene.position[c], scene.position[c + 1], scene.position[c + 2]);
        Vec3 n = interpolate(f, scene.normal[c], scene.normal[c + 1], scene.normal[c + 2]);
        if (!(length(n) > 1e-12))
            n = cross(scene.position[c + 1] - scene.position[c], scene.position[c + 2] - scene.position[c]);
        n = normalized(n);
        if (options.normal_map) n = normal_mapped(f, c, n);
        if (options.bump) n = bumped(f, c, n);
        if (!f.front_facing) n = n * -1;
        Vec3 colour;
        if (options.view == PreviewView::Normals) {
            colour = {texture::srgb_to_linear(float(n.x * 0.5 + 0.5)), texture::srgb_to_linear(float(n.y * 0.5 + 0.5)),
                      texture::srgb_to_linear(float(n.z * 0.5 + 0.5))};
        } else {
            colour = lit(f, c, p, n, albedo(f, c));
            if (options.environment) colour = reflected(p, n, colour);
        }
        if (options.wireframe) colour = wire(f, colour);
        out[0] = float(colour.x), out[1] = float(colour.y), out[2] = float(colour.z);
    }

    Vec3 albedo(const Fragment& f, size_t c) const {
        if (options.solid && options.view == PreviewView::Shaded) return solid_albedo(f, c);
        if (options.view != PreviewView::UvChecker && !options.albedo) return options.base_colour;
        const Vec2 uv = interpolate(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]);
        const Vec2 dx = interpolate_dx(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]);
        const Vec2 dy = interpolate_dy(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]);
        if (options.view == PreviewView::UvChecker) {
            const double k = options.checker_squares;
            const double su = filtered_square(uv.x * k, (std::abs(dx.x) + std::abs(dy.x)) * k);
            const double sv = filtered_square(uv.y * k, (std::abs(dx.y) + std::abs(dy.y)) * k);
            const double t = 0.5 + 0.5 * su * sv;
            const double v = 0.08 + (0.8 - 0.08) * t;
            return {v, v, v};
        }
        float texel[16];
        const texture::MipMap& map = *options.albedo;
        texture::sample(map, uv, dx, dy, options.sampler, texel);
        if (map.channels() < 3) return {texel[0], texel[0], texel[0]};
        return {texel[0], texel[1], texel[2]};
    }

    Vec3 solid_albedo(const Fragment& f, size_t c) const {
        const Vec3* p = &scene.position[c];
        const double footprint = std::max(length(interpolate_dx(f, p[0], p[1], p[2])),
                                          length(interpolate_dy(f, p[0], p[1], p[2])));
        return options.solid->colour(interpolate(f, p[0], p[1], p[2]), footprint);
    }

    // dP/du and dP/dv of triangle c (constant over it), or false when its UVs
    // have no area.
    bool surface_derivatives(size_t c, Vec3& pu, Vec3& pv) const {
        const Vec3 e1 = scene.position[c + 1] - scene.position[c], e2 = scene.position[c + 2] - scene.position[c];
        const Vec2 t1 = scene.uv[c + 1] - scene.uv[c], t2 = scene.uv[c + 2] - scene.uv[c];
        const double det = cross2(t1, t2);
        if (!(std::abs(det) > 1e-300)) return false;
        pu = (e1 * t2.y - e2 * t1.y) * (1 / det);
        pv = (e2 * t1.x - e1 * t2.x) * (1 / det);
        return true;
    }

    Vec3 normal_mapped(const Fragment& f, size_t c, Vec3 n) const {
        Vec3 t, b, frame_n = n;
        if (!scene.tangent.empty()) {
            // MikkTSpace's pixel shader: unnormalised interpolated vectors.
            frame_n = interpolate(f, scene.normal[c], scene.normal[c + 1], scene.normal[c + 2]);
            t = interpolate(f, scene.tangent[c], scene.tangent[c + 1], scene.tangent[c + 2]);
            b = cross(frame_n, t) * scene.tangent_sign[c];
        } else {
            Vec3 pu, pv;
            if (!surface_derivatives(c, pu, pv)) return n;
            t = normalized(pu - n * dot(n, pu));
            b = cross(n, t) * (dot(cross(pu, pv), n) < 0 ? -1 : 1);
        }
        const Vec2 uv = interpolate(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]);
        float texel[16];
        texture::sample(*options.normal_map, uv, interpolate_dx(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]),
                        interpolate_dy(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]), options.sampler, texel);
        const double tx = texel[0] * 2.0 - 1, ty = (texel[1] * 2.0 - 1) * (options.normal_map_y_down ? -1 : 1),
                     tz = texel[2] * 2.0 - 1;
        const Vec3 mapped = normalized(t * tx + b * ty + frame_n * tz);
        return length(mapped) > 0 ? mapped : n;
    }

    Vec3 bumped(const Fragment& f, size_t c, Vec3 n) const {
        Vec3 pu, pv;
        if (!surface_derivatives(c, pu, pv)) return n;
        const texture::MipMap& map = *options.bump;
        const Vec2 uv = interpolate(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]);
        const texture::LodSelection lod =
            texture::select_lod(map, interpolate_dx(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]),
                                interpolate_dy(f, scene.uv[c], scene.uv[c + 1], scene.uv[c + 2]), options.sampler);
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
        return length(perturbed) > 0 ? normalized(perturbed) : n;
    }

    Vec3 reflected(Vec3 p, Vec3 n, Vec3 colour) const {
        const Vec3 v = normalized(eye - p);
        const double nv = std::max(0.0, dot(n, v));
        const Vec3 r = n * (2 * dot(n, v)) - v;
        const double f0 = options.reflectance, fresnel = f0 + (1 - f0) * std::pow(1 - nv, 5);
        const Vec3 e = length(r) > 0 ? options.environment->radiance(r) : Vec3{};
        return colour * (1 - fresnel) + e * fresnel;
    }

    Vec3 lit(const Fragment&, size_t, Vec3 p, Vec3 n, Vec3 albedo) const {
        const Vec3 v = normalized(eye - p);
        const double nl = dot(n, light);
        double k = options.ambient;
        double highlight = 0;
        if (nl > 0) {
            k += options.diffuse * nl;
            const double nh = std::max(0.0, dot(n, normalized(light + v)));
            if (options.specular > 0) highlight = options.specular * specular_norm * std::pow(nh, options.shininess);
        }
        return {albedo.x * k + highlight, albedo.y * k + highlight, albedo.z * k + highlight};
    }

    // A tent of unit area across each polygon edge: full weight on the edge,
    // none a pixel away. b_k / |grad b_k| is the distance to the edge where
    // b_k = 0, in samples (exact for screen-linear weights, first-order
    // under perspective, which is what matters near the edge).
    Vec3 wire(const Fragment& f, Vec3 colour) const {
        const uint8_t edges = scene.polygon_edges[f.triangle];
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
        constexpr double ink = 0.005;
        return colour * (1 - alpha) + Vec3{ink, ink, ink} * alpha;
    }
};

int supersampling_factor(int samples) { return samples == 16 ? 4 : samples == 4 ? 2 : 1; }

}  // namespace

void check_render_options(const RenderOptions& o) {
    auto fail = [](const std::string& message) { throw Error(ExitStatus::Usage, "", message); };
    if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
        fail(fmt::format("size {}x{}: width and height must be 1 to 16384", o.width, o.height));
    const Framing& f = o.framing;
    if (!std::isfinite(f.azimuth) || !(f.elevation >= -90 && f.elevation <= 90))
        fail(fmt::format("view {},{}: the azimuth must be finite and the elevation in [-90, 90]", f.azimuth,
                         f.elevation));
    if (!(f.fov_y > 0 && f.fov_y < 180)) fail(fmt::format("fov {}: must lie in (0, 180) degrees", f.fov_y));
    if (!(f.distance > 0) || !std::isfinite(f.distance))
        fail(fmt::format("distance {}: must be a positive multiple of the fitting distance", f.distance));
    if (o.samples != 1 && o.samples != 4 && o.samples != 16)
        fail(fmt::format("aa {}: samples per pixel must be 1, 4 or 16", o.samples));
    const int factor = supersampling_factor(o.samples);
    if (std::max(o.width, o.height) * factor > 32768)
        fail(fmt::format("size {}x{} with {} samples: the supersampled frame exceeds 32768 pixels", o.width, o.height,
                         o.samples));
    if (o.checker_squares < 1) fail(fmt::format("uv-checker {}: needs at least 1 square per unit", o.checker_squares));
    if (!std::isfinite(length(o.light)) || !(length(o.light) > 0)) fail("the light direction must be finite, not zero");
    for (double term : {o.ambient, o.diffuse, o.specular, o.shininess})
        if (!(term >= 0) || !std::isfinite(term)) fail("shading terms must be finite and not negative");
    if (!std::isfinite(o.bump_scale)) fail("the bump scale must be finite");
    if (!(o.reflectance >= 0 && o.reflectance <= 1))
        fail(fmt::format("reflectance {}: must lie in [0, 1]", o.reflectance));
    if (o.normal_map && o.bump) fail("a normal map and a bump map cannot be combined: give one");
}

RenderResult render(const Mesh& mesh, const RenderOptions& options, const std::string& mesh_name) {
    const bool maps = options.normal_map || options.bump;
    const bool need_uv =
        options.view == PreviewView::UvChecker || maps || (options.view == PreviewView::Shaded && options.albedo);
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, mesh_name, "the mesh has no faces to render");
    if (need_uv && !mesh.uv.present())
        throw Error(ExitStatus::InvalidInput, mesh_name,
                    options.view == PreviewView::UvChecker ? "the mesh has no UVs for the checker"
                    : maps                                 ? "the mesh has no UVs for the normal or bump map"
                                                           : "the mesh has no UVs for the albedo texture");
    RenderResult result;
    result.camera = options.camera ? *options.camera
                                   : frame_camera(bounding_box(mesh.positions), options.framing, options.width,
                                                  options.height);
    const Scene scene = build_scene(mesh, result.camera, need_uv, options.normal_map != nullptr);
    result.triangles = scene.indices.size() / 3;

    const int factor = supersampling_factor(options.samples);
    Framebuffer frame(options.width * factor, options.height * factor, 3);
    for (size_t i = 0; i < frame.colour.pixels.size(); i += 3) {
        frame.colour.pixels[i] = float(options.background.x);
        frame.colour.pixels[i + 1] = float(options.background.y);
        frame.colour.pixels[i + 2] = float(options.background.z);
    }
    const Camera& cam = result.camera;
    const Vec3 light = normalized(cam.right * options.light.x + cam.up * options.light.y + cam.back * options.light.z);
    Shading shading{options, scene, cam.eye, light, 1.0 / factor,
                    (options.shininess + 8) / (8 * std::numbers::pi)};
    DrawOptions draw_options;
    draw_options.near_w = cam.near;
    draw_options.cull_back_faces = options.cull_back_faces;
    result.stats = draw(frame, scene.clip, scene.indices, draw_options, shading);
    result.image = factor == 1 ? std::move(frame.colour) : downsample_box(frame.colour, factor);
    return result;
}

Image encode_srgb(const Image& linear) {
    Image out(linear.width, linear.height, linear.channels, Image::Unfilled{});
    const size_t row = size_t(linear.width) * size_t(linear.channels);
    parallel_for(size_t(linear.height), 16, [&](size_t begin, size_t end) {
        for (size_t i = begin * row; i < end * row; ++i) out.pixels[i] = texture::linear_to_srgb(linear.pixels[i]);
    });
    return out;
}

}  // namespace meshtex::raster
