// The preview renderer: a mesh triangulated, projected and drawn with the
// screen-space rasterizer, shaded per pixel in linear light (the shader is
// in preview_shading.cpp, the shadow map in shadow_map.cpp).
#include "environment_shading.h"
#include "ground_plane.h"
#include "preview_scene.h"
#include "preview_shading.h"
#include "shadow_map.h"

#include <meshtex/imageops.h>
#include <meshtex/render.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace meshtex::render {

namespace {

int supersampling_factor(int samples) { return samples == 16 ? 4 : samples == 4 ? 2 : 1; }

}  // namespace

// A message that begins with the fields it is about (core.h, above Error)
// names them; the plain descriptions name none.
void check_render_options(const RenderOptions& o) {
    auto fail = [](const std::string& message) { throw Error(ExitStatus::Usage, "", message); };
    auto fail_on = [](const std::string& fields, const std::string& what) {
        const std::string parameter = "render::RenderOptions::" + fields;
        throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
        fail_on("{width,height}", fmt::format("{}x{}: width and height must be 1 to 16384", o.width, o.height));
    const Framing& f = o.framing;
    if (!std::isfinite(f.azimuth) || !(f.elevation >= -90 && f.elevation <= 90))
        fail_on("framing.{azimuth,elevation}",
                fmt::format("{},{}: the azimuth must be finite and the elevation in [-90, 90]", f.azimuth,
                            f.elevation));
    if (!(f.fov_y > 0 && f.fov_y < 180))
        fail_on("framing.fov_y", fmt::format("{}: must lie in (0, 180) degrees", f.fov_y));
    if (!(f.distance > 0) || !std::isfinite(f.distance))
        fail_on("framing.distance", fmt::format("{}: must be a positive multiple of the fitting distance", f.distance));
    if (o.samples != 1 && o.samples != 4 && o.samples != 16)
        fail_on("samples", fmt::format("{}: samples per pixel must be 1, 4 or 16", o.samples));
    const int factor = supersampling_factor(o.samples);
    if (std::max(o.width, o.height) * factor > 32768)
        fail_on("{width,height}", fmt::format("{}x{} with {} samples: the supersampled frame exceeds 32768 pixels",
                                              o.width, o.height, o.samples));
    if (o.checker_squares < 1)
        fail_on("checker_squares", fmt::format("{}: needs at least 1 square per unit", o.checker_squares));
    if (!std::isfinite(length(o.light)) || !(length(o.light) > 0)) fail("the light direction must be finite, not zero");
    for (double term : {o.ambient, o.diffuse, o.specular, o.shininess})
        if (!(term >= 0) || !std::isfinite(term)) fail("shading terms must be finite and not negative");
    if (!std::isfinite(o.bump_scale)) fail("the bump scale must be finite");
    if (!(o.reflectance >= 0 && o.reflectance <= 1))
        fail_on("reflectance", fmt::format("{}: must lie in [0, 1]", o.reflectance));
    if (!(o.ior >= 0.1 && o.ior <= 10))
        fail_on("ior", fmt::format("{}: the index of refraction must lie in [0.1, 10]", o.ior));
    if (o.shadow_size < 16 || o.shadow_size > 8192)
        fail_on("shadow_size", fmt::format("{}: must be 16 to 8192 texels", o.shadow_size));
    if (o.normal_map && o.bump) fail("a normal map and a bump map cannot be combined: give one");
    if (o.region_width > 0 && (o.region_x < 0 || o.region_y < 0 || o.region_height < 1 ||
                               o.region_x + o.region_width > o.width || o.region_y + o.region_height > o.height))
        fail_on("region_{x,y,width,height}",
                fmt::format("{},{},{},{}: the region must be a rectangle of at least 1 pixel inside the {}x{} frame",
                            o.region_x, o.region_y, o.region_width, o.region_height, o.width, o.height));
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
void fill(raster::Framebuffer& frame, Vec3 colour) {
    const size_t row = size_t(frame.width()) * 3;
    parallel_for(size_t(frame.height()), 16, [&](size_t begin, size_t end) {
        for (size_t i = begin * row; i < end * row; i += 3) {
            frame.colour.pixels[i] = float(colour.x);
            frame.colour.pixels[i + 1] = float(colour.y);
            frame.colour.pixels[i + 2] = float(colour.z);
        }
    });
}

Camera default_camera(const Mesh& mesh, const RenderOptions& options) {
    const Framing framing = resolve_front(mesh, options.framing);
    if (framing.fit == Framing::Fit::BoundingSphere)
        return frame_camera(bounding_box(mesh.positions), framing, options.width, options.height);
    return frame_points(mesh.positions, framing, options.width, options.height);
}

}  // namespace

RenderResult render(const Mesh& mesh, const RenderOptions& options, const std::string& mesh_name) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, mesh_name, "the mesh has no faces to render");
    const char* uv_reason = uv_need(options);
    if (uv_reason && !mesh.uv.present()) throw Error(ExitStatus::InvalidInput, mesh_name, uv_reason);
    RenderResult result;
    result.camera = options.camera ? *options.camera : default_camera(mesh, options);
    const detail::Scene scene = detail::build_scene(
        mesh, result.camera,
        {.uv = uv_reason != nullptr, .tangents = options.normal_map != nullptr, .seams = options.show_seams});
    result.triangles = scene.indices.size() / 3;

    const int factor = supersampling_factor(options.samples);
    raster::Framebuffer frame(options.width * factor, options.height * factor, 3, Image::Unfilled{});   // filled next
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
    raster::DrawOptions draw_options;
    draw_options.near_w = cam.near;
    draw_options.cull_back_faces = options.cull_back_faces;
    draw_options.progress = options.progress;
    const bool region = options.region_width > 0;
    if (region) {
        // Samples of the region's pixels only: the box resolve of a pixel reads
        // its own factor x factor block, so the crop commutes with it.
        draw_options.scissor_x0 = options.region_x * factor;
        draw_options.scissor_y0 = options.region_y * factor;
        draw_options.scissor_x1 = (options.region_x + options.region_width) * factor;
        draw_options.scissor_y1 = (options.region_y + options.region_height) * factor;
    }
    result.stats = raster::draw(frame, scene.clip, scene.indices, draw_options, shading);
    if (shadow && options.ground) {
        const detail::GroundPlane plane(bounding_box(mesh.positions), cam);
        raster::DrawOptions ground_options = draw_options;
        ground_options.cull_back_faces = true;   // no ground seen from below
        ground_options.progress = {};
        raster::draw(frame, plane.clip, detail::GroundPlane::kIndices, ground_options,
                     detail::GroundShading{plane, *shadow});
    }
    Image samples = region ? imageops::crop(frame.colour, draw_options.scissor_x0, draw_options.scissor_y0,
                                            options.region_width * factor, options.region_height * factor)
                           : std::move(frame.colour);
    result.image = factor == 1 ? std::move(samples) : imageops::downsample_box(samples, factor);
    return result;
}

}  // namespace meshtex::render
