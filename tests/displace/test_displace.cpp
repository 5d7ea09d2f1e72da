// Displacement: analytic height fields on a plane within the bilinear
// interpolation bound (also through 16-bit PNG and float EXR files), seams
// that stay welded, midlevel and scale, mesh normals, subdivision first, and
// the errors a user's input can cause.
#include <meshtex/displace.h>
#include <meshtex/statistics.h>
#include <meshtex/uv.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace meshtex;
using displace::DisplaceOptions;
using displace::DisplaceResult;

namespace {

constexpr double kPi = std::numbers::pi;

// The plane z = 0 over [0, 1]^2 with UV = (x, y).
Mesh unit_plane(int n) {
    return meshtex::testing::uv_grid(n, [n](int i, int j) { return Vec3{double(i) / n, double(j) / n, 0}; });
}

// h = A sin(2 pi k u) sin(2 pi k v): periodic, so repeat wrap is exact at the edges.
struct SineField {
    double amplitude = 0.3;
    int k = 2;
    double operator()(double u, double v) const {
        return amplitude * std::sin(2 * kPi * k * u) * std::sin(2 * kPi * k * v);
    }
    // max |f_uu| (= max |f_vv|) = A (2 pi k)^2
    double max_second_derivative() const { return amplitude * std::pow(2 * kPi * k, 2); }
};

// A W x H single-channel image holding `f` at each texel centre.
template <class F>
Image field_image(int w, int h, F f) {
    Image image(w, h, 1);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) image.at(i, j, 0) = float(f((i + 0.5) / w, 1 - (j + 0.5) / h));
    return image;
}

Image constant_image(float value) {
    Image image(2, 2, 1);
    std::fill(image.pixels.begin(), image.pixels.end(), value);
    return image;
}

DisplaceResult run(const Mesh& mesh, const Image& image, const DisplaceOptions& options = {}) {
    Diagnostics diag;
    return displace::displace(mesh, image, options, "mesh.obj", "height.png", diag);
}

// Largest |z - scale * f(x, y)| over the vertices of a displaced unit plane.
template <class F>
double max_plane_error(const Mesh& mesh, double scale, F f) {
    double worst = 0;
    for (Vec3 p : mesh.positions) worst = std::max(worst, std::abs(p.z - scale * f(p.x, p.y)));
    return worst;
}

// Expects Error with this status naming this file.
template <class Body>
void expect_error(Body body, ExitStatus status, const std::string& file, const std::string& where = {}) {
    try {
        body();
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), status) << e.what();
        EXPECT_EQ(e.file(), file) << e.what();
        EXPECT_EQ(e.where(), where) << e.what();
    }
}

}  // namespace

TEST(Displace, PlaneMatchesAnalyticSurfaceWithinBilinearBound) {
    SineField f;
    const int texels = 64;
    Image image = field_image(texels, texels, f);
    Mesh plane = unit_plane(37);   // vertices fall between texel centres
    DisplaceOptions options;
    options.scale = 1.5;
    DisplaceResult result = run(plane, image, options);
    // Bilinear interpolation error: (h^2 / 8) max|f_uu| + (h^2 / 8) max|f_vv|
    // with h the texel spacing 1/W; plus the float rounding of the texels.
    double h = 1.0 / texels;
    double bound = options.scale * (2 * h * h / 8 * f.max_second_derivative() + 1e-7 * f.amplitude);
    double error = max_plane_error(result.mesh, options.scale, f);
    EXPECT_LE(error, bound);
    EXPECT_GT(error, bound / 100);   // the bound is not vacuous: the filter does err
    // Nearest is a worse filter and breaks the bilinear bound.
    options.sampler.filter = texture::Filter::Nearest;
    EXPECT_GT(max_plane_error(run(plane, image, options).mesh, options.scale, f), bound);
    // Bicubic is third-order: well inside the bilinear bound.
    options.sampler.filter = texture::Filter::Bicubic;
    EXPECT_LE(max_plane_error(run(plane, image, options).mesh, options.scale, f), bound / 4);

    EXPECT_EQ(result.mesh.face_count(), plane.face_count());
    EXPECT_EQ(result.seam_vertices, 0u);
    EXPECT_LE(result.max_displacement, result.displacement_bound);
    float peak = 0;   // the texel centres miss the sine's peaks
    for (float v : image.pixels) peak = std::max(peak, std::abs(v));
    EXPECT_DOUBLE_EQ(result.displacement_bound, options.scale * peak);
    EXPECT_LT(peak, f.amplitude);
}

TEST(Displace, SixteenBitPngAndFloatExrGiveTheInMemoryResult) {
    SineField f;
    Image image = field_image(48, 48, f);
    Mesh plane = unit_plane(20);
    DisplaceOptions options;
    options.scale = 2;
    DisplaceResult expected = run(plane, image, options);

    ImageWriteOptions exr_options;
    exr_options.type = PixelType::Float;
    Image exr = read_image(write_image(image, "h.exr", exr_options), "h.exr");
    EXPECT_EQ(meshtex::testing::flat(run(plane, exr, options).mesh.positions), meshtex::testing::flat(expected.mesh.positions));

    // 16 bits hold [0, 1]: store 0.5 + h / (2A) and undo it with midlevel
    // and scale; each texel is then off by at most half a step, 0.5 / 65535.
    Image unit = image;
    for (float& v : unit.pixels) v = float(0.5 + v / (2 * f.amplitude));
    ImageWriteOptions png_options;
    png_options.type = PixelType::UInt16;
    Image png = read_image(write_image(unit, "h.png", png_options), "h.png");
    DisplaceOptions png_displace = options;
    png_displace.midlevel = 0.5;
    png_displace.scale = options.scale * 2 * f.amplitude;
    Mesh from_png = run(plane, png, png_displace).mesh;
    double worst = 0;
    for (size_t v = 0; v < plane.vertex_count(); ++v)
        worst = std::max(worst, length(from_png.positions[v] - expected.mesh.positions[v]));
    EXPECT_LE(worst, png_displace.scale * (0.5 / 65535 + 1e-6));
    EXPECT_GT(worst, 0);   // 16 bits do quantize
}

TEST(Displace, MidlevelAndScale) {
    Mesh plane = unit_plane(3);
    DisplaceOptions options;
    options.midlevel = 0.25;
    options.scale = 2;
    DisplaceResult up = run(plane, constant_image(0.75f), options);
    for (Vec3 p : up.mesh.positions) EXPECT_DOUBLE_EQ(p.z, 1);
    EXPECT_DOUBLE_EQ(up.max_displacement, 1);
    EXPECT_DOUBLE_EQ(up.displacement_bound, 1);
    options.scale = -2;
    for (Vec3 p : run(plane, constant_image(0.75f), options).mesh.positions) EXPECT_DOUBLE_EQ(p.z, -1);
    options.scale = 2;
    options.midlevel = 0.75;   // the midlevel does not move
    for (Vec3 p : run(plane, constant_image(0.75f), options).mesh.positions) EXPECT_EQ(p.z, 0);
    // x and y never move on a plane displaced along its normal
    for (size_t v = 0; v < plane.vertex_count(); ++v) {
        EXPECT_EQ(up.mesh.positions[v].x, plane.positions[v].x);
        EXPECT_EQ(up.mesh.positions[v].y, plane.positions[v].y);
    }
}

TEST(Displace, SelectsTheHeightChannel) {
    Image image(1, 1, 3);
    image.at(0, 0, 0) = 0.1f;
    image.at(0, 0, 2) = 0.5f;
    DisplaceOptions options;
    options.channel = 2;
    for (Vec3 p : run(unit_plane(2), image, options).mesh.positions) EXPECT_DOUBLE_EQ(p.z, 0.5);
}

// Two unit squares side by side sharing the edge x = 1, with the shared
// vertices given different UVs in each square: a UV seam.
static Mesh seamed_strip() {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
    mesh.add_face({0, 1, 4, 3});
    mesh.add_face({1, 2, 5, 4});
    // left square: u 0..0.25; right square: u 0.75..1 (seam at vertices 1 and 4)
    mesh.uv.values = {0, 0, 0.25, 0, 0.25, 1, 0, 1, 0.75, 0, 1, 0, 1, 1, 0.75, 1};
    mesh.uv.indices = {0, 1, 2, 3, 4, 5, 6, 7};
    return mesh;
}

TEST(Displace, SeamVertexMovesByTheMeanOfItsHeights) {
    // h = u, nearest over 4 texels: 0.125, 0.375, 0.625, 0.875.
    Image ramp = field_image(4, 1, [](double u, double) { return u; });
    DisplaceOptions options;
    options.sampler = {texture::Filter::Nearest, texture::Wrap::Clamp};
    DisplaceResult result = run(seamed_strip(), ramp, options);
    EXPECT_EQ(result.seam_vertices, 2u);
    // Vertex 1: u = 0.25 (texel 1, 0.375) and u = 0.75 (texel 3, 0.875).
    EXPECT_DOUBLE_EQ(result.mesh.positions[1].z, (0.375 + 0.875) / 2);
    EXPECT_DOUBLE_EQ(result.mesh.positions[4].z, (0.375 + 0.875) / 2);
    EXPECT_DOUBLE_EQ(result.mesh.positions[0].z, 0.125);
    EXPECT_DOUBLE_EQ(result.mesh.positions[2].z, 0.875);
    EXPECT_EQ(result.mesh.uv.values, seamed_strip().uv.values);
    EXPECT_EQ(result.mesh.uv.indices, seamed_strip().uv.indices);
}

TEST(Displace, RevolvedSphereSeamOpensNoCrack) {
    std::vector<Vec2> profile;
    for (int j = 0; j <= 12; ++j) profile.push_back({std::sin(kPi * j / 12), -std::cos(kPi * j / 12)});
    Diagnostics diag;
    Mesh sphere = uv::revolve(profile, {}, "sphere.profile", diag).mesh;
    // h = u is discontinuous across the seam u = 0 | 1 (clamp: 0 on one
    // side, 1 on the other), the worst case for a crack.
    Image ramp = field_image(64, 32, [](double u, double v) { return u + 0.1 * v; });
    DisplaceOptions options;
    options.sampler.wrap = texture::Wrap::Clamp;
    options.scale = 0.2;
    for (int levels : {0, 1}) {
        options.levels = levels;
        DisplaceResult result = run(sphere, ramp, options);
        Mesh before = levels ? subdiv::subdivide(sphere, {.levels = 1}, "sphere", diag).mesh : sphere;
        MeshStatistics a = compute_statistics(before), b = compute_statistics(result.mesh);
        EXPECT_GT(result.seam_vertices, 10u) << levels;
        EXPECT_EQ(b.boundary_edges, a.boundary_edges) << levels;
        EXPECT_EQ(b.components, a.components) << levels;
        EXPECT_EQ(b.edges, a.edges) << levels;
        EXPECT_EQ(b.vertices, a.vertices) << levels;
        EXPECT_EQ(b.non_manifold_edges, a.non_manifold_edges) << levels;
        EXPECT_EQ(b.components, 1u);
        EXPECT_GT(result.max_displacement, 0.1);
    }
}

// A unit sphere revolved from its meridian has u = theta / 2 pi and v the
// polar angle over pi, and radial analytic normals: along them each vertex
// must land at radius 1 + scale * f(u, v), within the bilinear bound.
TEST(Displace, SphereMatchesAnalyticRadialDisplacement) {
    std::vector<Vec2> profile;
    const int rings = 24;
    for (int j = 0; j <= rings; ++j) profile.push_back({std::sin(kPi * j / rings), -std::cos(kPi * j / rings)});
    Diagnostics diag;
    uv::RevolveOptions revolve;
    revolve.segments = 48;
    Mesh sphere = uv::revolve(profile, revolve, "sphere.profile", diag).mesh;
    SineField f;
    f.amplitude = 0.2;
    const int texels = 128;
    Image image = field_image(texels, texels, f);
    DisplaceOptions options;
    options.scale = 0.5;
    options.normals = displace::NormalSource::Mesh;
    DisplaceResult result = run(sphere, image, options);
    double h = 1.0 / texels;
    double bound = options.scale * (2 * h * h / 8 * f.max_second_derivative() + 1e-7 * f.amplitude) + 1e-12;
    double worst = 0;
    for (size_t c = 0; c < result.mesh.corner_count(); ++c) {
        const double* uv = sphere.uv.value(sphere.uv.indices[c]);
        if (uv[1] <= 0 || uv[1] >= 1) continue;   // poles: their corners' u differ, the vertex moves by the mean
        Vec3 p = result.mesh.positions[result.mesh.face_vertices[c]];
        worst = std::max(worst, std::abs(length(p) - (1 + options.scale * f(uv[0], uv[1]))));
    }
    EXPECT_LE(worst, bound);
    EXPECT_GT(worst, bound / 100);
}

TEST(Displace, MeshNormalsUseTheNormalisedMeanOfTheirValues) {
    Mesh strip = seamed_strip();
    // Left square's corners say +x, the right square's +y (unnormalised).
    strip.normal.values = {1, 0, 0, 0, 3, 0};
    strip.normal.indices = {0, 0, 0, 0, 1, 1, 1, 1};
    DisplaceOptions options;
    options.normals = displace::NormalSource::Mesh;
    DisplaceResult result = run(strip, constant_image(1), options);
    const double s = std::sqrt(0.5);
    EXPECT_EQ(result.mesh.positions[0].x, 1);                // (0,0,0) + x
    EXPECT_NEAR(result.mesh.positions[1].x, 1 + s, 1e-15);   // shared: mean of x and y
    EXPECT_NEAR(result.mesh.positions[1].y, s, 1e-15);
    EXPECT_EQ(result.mesh.positions[2].y, 1);                // (2,0,0) + y
    EXPECT_EQ(result.mesh.positions[1].z, 0);
}

TEST(Displace, RecomputesNormalsAndDropsTangents) {
    Mesh plane = unit_plane(4);
    plane.normal.values = {0, 1, 0};
    plane.normal.indices.assign(plane.corner_count(), 0);
    plane.tangent.values = {1, 0, 0, 1};
    plane.tangent.indices.assign(plane.corner_count(), 0);
    Diagnostics diag;
    // Tilt the plane: h = x, so z = x after displacement, normal (-1, 0, 1)/sqrt 2.
    Image ramp = field_image(256, 1, [](double u, double) { return u; });
    DisplaceOptions options;
    options.sampler.wrap = texture::Wrap::Clamp;
    Mesh out = displace::displace(plane, ramp, options, "mesh.obj", "height.png", diag).mesh;
    EXPECT_FALSE(out.tangent.present());
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_EQ(out.normal.indices, out.face_vertices);
    ASSERT_EQ(out.normal.value_count(), out.vertex_count());
    // An interior vertex, away from the clamped edge texels.
    size_t v = 2 * 5 + 2;
    const double* n = out.normal.value(v);
    EXPECT_NEAR(n[0], -std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(n[1], 0, 1e-6);
    EXPECT_NEAR(n[2], std::sqrt(0.5), 1e-6);
    EXPECT_EQ(find_mesh_defect(out), "");
}

TEST(Displace, SubdividesFirst) {
    Mesh plane = unit_plane(2);
    DisplaceOptions options;
    options.levels = 2;
    options.subdivision.scheme = subdiv::Scheme::Loop;
    Diagnostics diag;
    Mesh refined = subdiv::subdivide(plane, {.scheme = subdiv::Scheme::Loop, .levels = 2}, "p", diag).mesh;
    DisplaceResult result = run(plane, constant_image(0.5f), options);
    EXPECT_EQ(result.mesh.face_count(), plane.face_count() * 16);
    ASSERT_EQ(result.mesh.vertex_count(), refined.vertex_count());
    for (size_t v = 0; v < refined.vertex_count(); ++v) {
        EXPECT_DOUBLE_EQ(result.mesh.positions[v].x, refined.positions[v].x);
        EXPECT_DOUBLE_EQ(result.mesh.positions[v].z, 0.5);
    }
}

TEST(Displace, Errors) {
    Mesh plane = unit_plane(2);
    Image image = constant_image(0.5f);
    Mesh no_uv = plane;
    no_uv.uv = {2, {}, {}};
    expect_error([&] { run(no_uv, image); }, ExitStatus::InvalidInput, "mesh.obj");
    expect_error([&] { run(plane, Image()); }, ExitStatus::InvalidInput, "height.png");
    Image nan = field_image(3, 2, [](double, double) { return 0.0; });
    nan.at(2, 1, 0) = std::nanf("");
    expect_error([&] { run(plane, nan); }, ExitStatus::InvalidInput, "height.png", "texel (2, 1)");
    DisplaceOptions options;
    options.channel = 1;
    expect_error([&] { run(plane, image, options); }, ExitStatus::Usage, "height.png");
    options = {};
    options.normals = displace::NormalSource::Mesh;
    expect_error([&] { run(plane, image, options); }, ExitStatus::InvalidInput, "mesh.obj");
    options = {};
    options.levels = 11;
    expect_error([&] { run(plane, image, options); }, ExitStatus::Usage, "");
    options = {};
    options.scale = 1e308;
    expect_error([&] { run(plane, constant_image(1e30f), options); }, ExitStatus::Usage, "");
    options.scale = std::nan("");
    expect_error([&] { run(plane, image, options); }, ExitStatus::Usage, "");
}

TEST(Displace, TinyAndHugeScales) {
    Mesh plane = unit_plane(2);
    DisplaceOptions options;
    for (double scale : {1e-300, 1e300}) {
        options.scale = scale;
        DisplaceResult result = run(plane, constant_image(0.5f), options);
        for (Vec3 p : result.mesh.positions) EXPECT_DOUBLE_EQ(p.z, scale * 0.5);
        EXPECT_EQ(find_mesh_defect(result.mesh), "");
    }
}
