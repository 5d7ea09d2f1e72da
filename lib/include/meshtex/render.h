// meshtex render: the preview renderer of meshtex-render
// (lib/render/preview_render.cpp and the files beside it): a mesh drawn with
// the screen-space rasterizer of raster.h, Blinn-Phong shaded in linear
// light, textured through the samplers and environments of texture.h or by a
// solid texture (solid.h). Deterministic: the image does not depend on the
// thread count.
#pragma once

#include <meshtex/core.h>
#include <meshtex/raster.h>
#include <meshtex/solid.h>
#include <meshtex/texture.h>

#include <cstdint>
#include <optional>
#include <string>

namespace meshtex::render {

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
    raster::ClipPosition clip(Vec3 world) const;
    // The direction (not unit length) from the eye through the point (x, y)
    // of a width x height image in pixel units (y down, pixel centres at
    // + 0.5): -back + right (2x / width - 1) tan(fov_y / 2) aspect
    // + up (1 - 2y / height) tan(fov_y / 2). Linear in x and y, so its
    // change across a pixel is ray(x + 1, y) - ray(x, y). Cost: O(1).
    Vec3 ray(double x, double y, int width, int height) const;
};

// Which way azimuth 0 looks from.
enum class FrontAxis : uint8_t {
    PlusZ,      // azimuth 0 is on +z (glTF's front), 90 on +x
    Detected,   // azimuth 0 is on the mesh's front as detect_front_azimuth() finds it
};

// Where the camera looks from, relative to the scene.
struct Framing {
    // The eye's direction from the centre: azimuth about +y, from `front`
    // (0 on +z and 90 on +x with FrontAxis::PlusZ); elevation above the xz
    // plane, in [-90, 90] (degrees).
    double azimuth = 30, elevation = 20;
    FrontAxis front = FrontAxis::PlusZ;
    // What render() fits into the image: the projected vertices
    // (frame_points), or the bounding box's sphere (frame_camera), which
    // depends on the box alone, so meshes of one box (a low and a high
    // version) are seen by the same camera.
    enum class Fit : uint8_t { ProjectedBounds, BoundingSphere } fit = Fit::ProjectedBounds;
    double fov_y = 40;          // degrees, in (0, 180)
    // A multiple of the fitting distance (> 0): 1 fits the mesh tightly
    // (its projected vertices with a margin of kFramingMargin, or the
    // bounding sphere for frame_camera), larger moves the eye away.
    double distance = 1;
};

// The fraction of the image's half width (or height) frame_points leaves
// empty on each side of the limiting axis.
inline constexpr double kFramingMargin = 0.05;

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

// The camera that looks from the direction `framing` names (azimuth from
// +z: `front` is the caller's to resolve) at the points' projected bounds:
// the eye, moved across the view as well as back, is at the smallest
// distance where every point projects inside the image less the margin
// (kFramingMargin of each half side), centred in the limiting direction,
// then framing.distance times as far. This is what a preview should frame:
// the sphere of frame_camera leaves ~40% of the image empty for elongated
// meshes. The result is exact (a linear program in the eye's offset and
// distance, solved in closed form per axis). near and far enclose the
// points as frame_camera's do. Points of zero extent are framed as
// frame_camera frames their box. Preconditions as frame_camera's, points
// not empty. Cost: O(points), one pass.
Camera frame_points(const std::vector<Vec3>& points, const Framing& framing, int width, int height);

// The azimuth (0, 90, 180 or 270 degrees: +z, +x, -z, -x) a mesh faces: the
// horizontal axis direction towards which its surface detail lies. Detail is
// each face's turning of the smooth vertex normals against its own normal
// times its perimeter (the discrete total absolute curvature of its edges),
// weighted by how far the face lies from the bounding box's centre towards
// that direction, as a fraction of the half extent. A direction wins when it
// holds at least 1.2 times the detail of its opposite; of two winning axes
// the one with the larger ratio; with none, +z (glTF's front). A head, a
// spout, a face: the end of a figure an artist would show first. Invariant
// under translation and uniform scale; rotating the mesh by 90 degrees about
// +y rotates the answer with it. Deterministic. Cost: O(corners).
double detect_front_azimuth(const Mesh& mesh);

// `framing` with its azimuth counted from +z: for FrontAxis::Detected,
// detect_front_azimuth(mesh) is added and `front` becomes PlusZ.
Framing resolve_front(const Mesh& mesh, Framing framing);

enum class PreviewView : uint8_t {
    Shaded,      // Blinn-Phong with the albedo (texture or constant)
    UvChecker,   // Blinn-Phong with a checkerboard through the UVs as the albedo
    Normals,     // unlit false colour: the PNG holds n * 0.5 + 0.5 (world space)
};

// Shading models of the preview (lib/render/shading_models.cpp).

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
    // The camera; absent: frame_points(the mesh's positions, resolve_front(mesh, framing), width, height)
    // (frame_camera of their bounding box with Framing::Fit::BoundingSphere).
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
    // With shadows: a shadow-catching ground under the mesh (the plane
    // y = min y of its bounds): the background behind it is darkened by 0.6
    // times the shadowed fraction and left as it is elsewhere, so the mesh
    // has something to cast onto and the ground no edge (ground_plane.h).
    // Not seen from below. Without shadows it has no effect.
    bool ground = false;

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
    // Progress of render(), in triangle-tile pairs drawn (a contact sheet: in
    // views, each split the same way). Does not change the result.
    ProgressSink progress{};
    // region_width > 0: render() draws only the output pixels [region_x,
    // region_x + region_width) x [region_y, region_y + region_height) of the
    // width x height frame, and returns just them, each exactly as the whole
    // frame has it (one tile of an image computed in parts, tiles.h). The
    // camera is still framed for the whole frame.
    int region_x = 0, region_y = 0, region_width = 0, region_height = 0;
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
    Image image;               // width x height x 3, linear RGB (may exceed 1 at highlights)
    Camera camera;             // the camera used
    size_t triangles = 0;      // after triangulating polygons
    raster::DrawStats stats;   // of the rasterizer; fragments counts samples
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
// filtered (imageops::downsample_box) in linear light. Preconditions:
// options valid (check_render_options). Throws Error(InvalidInput, mesh_name) when the mesh
// has no faces, or has no UVs and a texture (albedo, normal, bump,
// specular or shininess map) is given, the view is UvChecker or seams are
// shown. Cost: O(corners + samples); the
// triangles are drawn in parallel over tiles. The mesh is not copied: the
// set-up keeps 4 bytes of fan indices per triangle corner (and per channel
// indexed apart from the positions), a copy of each channel's values and a
// clip position per vertex; the frame is 16 bytes per sample.
RenderResult render(const Mesh& mesh, const RenderOptions& options, const std::string& mesh_name = "");

// A contact sheet: `views` renders of one mesh side by side, view k from
// azimuth options.framing.azimuth + k * 360 / views (from the front
// resolve_front finds, once for all views) at the framing's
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

}  // namespace meshtex::render
