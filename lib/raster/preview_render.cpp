// The preview renderer: a mesh triangulated, projected and drawn with the
// screen-space rasterizer, shaded per pixel in linear light (the shader is
// in preview_shading.cpp, the shadow map in shadow_map.cpp).
#include "environment_shading.h"
#include "preview_scene.h"
#include "preview_shading.h"
#include "shadow_map.h"

#include <meshtex/raster.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace meshtex::raster {

namespace {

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
    if (!(o.ior >= 0.1 && o.ior <= 10))
        fail(fmt::format("refract {}: the index of refraction must lie in [0.1, 10]", o.ior));
    if (o.shadow_size < 16 || o.shadow_size > 8192)
        fail(fmt::format("shadow size {}: must be 16 to 8192 texels", o.shadow_size));
    if (o.normal_map && o.bump) fail("a normal map and a bump map cannot be combined: give one");
}

namespace {

// Why the mesh needs UVs, or null when it does not.
const char* uv_need(const RenderOptions& o) {
    if (o.view == PreviewView::UvChecker) return "the mesh has no UVs for the checker";
    if (o.normal_map || o.bump) return "the mesh has no UVs for the normal or bump map";
    if (o.show_seams) return "the mesh has no UVs whose seams could be shown";
    if (o.view == PreviewView::Normals) return nullptr;
    if (o.albedo) return "the mesh has no UVs for the albedo texture";
    if (o.specular_map || o.shininess_map) return "the mesh has no UVs for the specular or shininess map";
    return nullptr;
}

// Parallel over rows: on a large frame this first touch of the memory
// (page faults) is a good part of a frame's fixed cost.
void fill(Framebuffer& frame, Vec3 colour) {
    const size_t row = size_t(frame.width()) * 3;
    parallel_for(size_t(frame.height()), 16, [&](size_t begin, size_t end) {
        for (size_t i = begin * row; i < end * row; i += 3) {
            frame.colour.pixels[i] = float(colour.x);
            frame.colour.pixels[i + 1] = float(colour.y);
            frame.colour.pixels[i + 2] = float(colour.z);
        }
    });
}

}  // namespace

RenderResult render(const Mesh& mesh, const RenderOptions& options, const std::string& mesh_name) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, mesh_name, "the mesh has no faces to render");
    const char* uv_reason = uv_need(options);
    if (uv_reason && !mesh.uv.present()) throw Error(ExitStatus::InvalidInput, mesh_name, uv_reason);
    RenderResult result;
    result.camera = options.camera ? *options.camera
                                   : frame_camera(bounding_box(mesh.positions), options.framing, options.width,
                                                  options.height);
    const detail::Scene scene = detail::build_scene(
        mesh, result.camera,
        {.uv = uv_reason != nullptr, .tangents = options.normal_map != nullptr, .seams = options.show_seams});
    result.triangles = scene.indices.size() / 3;

    const int factor = supersampling_factor(options.samples);
    Framebuffer frame(options.width * factor, options.height * factor, 3, Image::Unfilled{});   // filled next
    if (options.environment_background && options.environment)
        detail::fill_environment_background(frame, result.camera, *options.environment);
    else
        fill(frame, options.background);
    const Camera& cam = result.camera;
    const Vec3 to_light = cam.right * options.light.x + cam.up * options.light.y + cam.back * options.light.z;
    const Vec3 light = normalized(to_light, to_light);
    std::optional<detail::ShadowMap> shadow;
    if (options.shadows && options.view != PreviewView::Normals)
        shadow.emplace(mesh.positions, scene.indices, light, options.shadow_size);
    const detail::Shading shading{options, scene, cam.eye, light, 1.0 / factor, shadow ? &*shadow : nullptr};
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
