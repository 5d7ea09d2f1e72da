// Mesh mode: a height field defined on a planar quad, baked through UV
// layouts that are stretched, sheared, rotated and mirrored, gives the exact
// surface normal (object space directly, tangent space decoded through the
// MikkTSpace frame as a renderer does); padding and degenerate UVs.
#include <meshtex/normalmap.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace meshtex;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kTexels = 256;

// UV = M (X, Y) + c on the unit square of the plane z = 0.
struct Layout {
    const char* name;
    double m[2][2];
    double c[2];
    Vec2 uv(double x, double y) const { return {m[0][0] * x + m[0][1] * y + c[0], m[1][0] * x + m[1][1] * y + c[1]}; }
    Vec2 xy(Vec2 t) const {   // the inverse
        double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        double u = t.x - c[0], v = t.y - c[1];
        return {(m[1][1] * u - m[0][1] * v) / det, (-m[1][0] * u + m[0][0] * v) / det};
    }
};

const double kCos = std::cos(kPi / 6) * 0.55, kSin = std::sin(kPi / 6) * 0.55;
const Layout kLayouts[] = {
    {"square", {{0.8, 0}, {0, 0.8}}, {0.1, 0.1}},
    {"stretched", {{0.8, 0}, {0, 0.4}}, {0.1, 0.3}},
    {"sheared", {{0.6, 0.25}, {0, 0.6}}, {0.1, 0.2}},
    {"rotated", {{kCos, -kSin}, {kSin, kCos}}, {0.5 - 0.5 * (kCos - kSin), 0.5 - 0.5 * (kSin + kCos)}},
    {"mirrored", {{-0.8, 0}, {0, 0.8}}, {0.9, 0.1}},
};

Mesh quad(const Layout& layout) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({0, 2, 3});
    for (Vec3 p : mesh.positions) {
        Vec2 t = layout.uv(p.x, p.y);
        mesh.uv.values.insert(mesh.uv.values.end(), {t.x, t.y});
    }
    mesh.uv.indices = mesh.face_vertices;
    mesh.normal.values = {0, 0, 1};
    mesh.normal.indices.assign(mesh.corner_count(), 0);
    return mesh;
}

// h(X, Y) in world units, and its exact normal.
const double kAmplitude = 0.02, kWave = 0.5;
double surface_height(double x, double y) { return kAmplitude * std::sin(2 * kPi * x / kWave) * std::cos(2 * kPi * y / kWave); }
Vec3 surface_normal(double x, double y) {
    double k = 2 * kPi / kWave;
    double hx = kAmplitude * k * std::cos(k * x) * std::cos(k * y), hy = -kAmplitude * k * std::sin(k * x) * std::sin(k * y);
    Vec3 n{-hx, -hy, 1};
    return n * (1 / length(n));
}

constexpr double kRange = 0.1;   // world units of a height of 1

Image height_image(const Layout& layout) {
    Image image(kTexels, kTexels, 1);
    for (int j = 0; j < kTexels; ++j)
        for (int i = 0; i < kTexels; ++i) {
            Vec2 p = layout.xy({(i + 0.5) / kTexels, 1 - (j + 0.5) / kTexels});
            image.at(i, j, 0) = float(0.5 + surface_height(p.x, p.y) / kRange);
        }
    return image;
}

double degrees_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)) * 180 / kPi; }

Vec3 decode(const Image& map, int x, int y) {
    Vec3 n{map.at(x, y, 0) * 2.0 - 1, map.at(x, y, 1) * 2.0 - 1, map.at(x, y, 2) * 2.0 - 1};
    return n * (1 / length(n));
}

// Worst angle over texels whose centre lies in the quad at least 4 texels
// (in UV) inside its edges; `to_world` turns a decoded texel into a world normal.
double worst_error(const Layout& layout, const Image& map, const std::function<Vec3(Vec3)>& to_world) {
    double worst = 0;
    for (int j = 0; j < kTexels; ++j)
        for (int i = 0; i < kTexels; ++i) {
            Vec2 p = layout.xy({(i + 0.5) / kTexels, 1 - (j + 0.5) / kTexels});
            double margin = 6.0 / kTexels / 0.4;   // texels in world units at the most stretched layout
            if (p.x < margin || p.y < margin || p.x > 1 - margin || p.y > 1 - margin) continue;
            worst = std::max(worst, degrees_between(to_world(decode(map, i, j)), surface_normal(p.x, p.y)));
        }
    return worst;
}

normalmap::MeshOptions options_for(normalmap::Space space) {
    normalmap::MeshOptions options;
    options.space = space;
    options.image.height_range = kRange;
    options.image.bits = 32;
    return options;
}

}  // namespace

TEST(NormalMapMesh, ObjectSpaceIsTheExactSurfaceNormalForEveryLayout) {
    for (const Layout& layout : kLayouts) {
        normalmap::MeshBakeResult r = normalmap::normal_map_from_height(
            height_image(layout), quad(layout), options_for(normalmap::Space::Object), "h.exr", "quad.obj");
        EXPECT_LE(worst_error(layout, r.map, [](Vec3 n) { return n; }), 0.1) << layout.name;
    }
}

TEST(NormalMapMesh, TangentSpaceDecodesThroughTheMikkTSpaceFrame) {
    for (normalmap::Bitangent mode : {normalmap::Bitangent::PerPixel, normalmap::Bitangent::PerVertex})
    for (const Layout& layout : kLayouts) {
        Mesh mesh = quad(layout);
        normalmap::MeshOptions options = options_for(normalmap::Space::Tangent);
        options.bitangent = mode;
        normalmap::MeshBakeResult r =
            normalmap::normal_map_from_height(height_image(layout), mesh, options, "h.exr", "quad.obj");
        // A planar quad with affine UVs has one frame everywhere.
        const double* t = r.mesh.tangent.value(r.mesh.tangent.indices[0]);
        Vec3 tangent{t[0], t[1], t[2]}, normal{0, 0, 1};
        Vec3 bitangent = cross(normal, tangent) * t[3];
        EXPECT_EQ(t[3] < 0, std::string(layout.name) == "mirrored") << layout.name;
        auto to_world = [&](Vec3 n) {
            Vec3 w = tangent * n.x + bitangent * n.y + normal * n.z;
            return w * (1 / length(w));
        };
        EXPECT_LE(worst_error(layout, r.map, to_world), 0.1) << layout.name;
    }
}

// Every texel within `padding` of the layout is filled from it (here a ramp,
// so not flat); beyond, the flat normal.
TEST(NormalMapMesh, PaddingFillsTheAskedRingsAndTheRestIsFlat) {
    const Layout& layout = kLayouts[0];
    Image ramp(kTexels, kTexels, 1);
    for (int j = 0; j < kTexels; ++j)
        for (int i = 0; i < kTexels; ++i) ramp.at(i, j, 0) = float(i) / kTexels;
    normalmap::MeshOptions options = options_for(normalmap::Space::Object);
    options.padding = 5;
    normalmap::MeshBakeResult r = normalmap::normal_map_from_height(ramp, quad(layout), options, "h.exr", "quad.obj");
    // The layout covers UV [0.1, 0.9]^2: texels 25.6 .. 230.4.
    EXPECT_NEAR(double(r.covered_texels), 204.8 * 204.8, 4 * 205.0);
    auto flat = [&](int x, int y) { return r.map.at(x, y, 0) == 0.5f && r.map.at(x, y, 1) == 0.5f; };
    int first = 25, last = 230;   // the covered columns and rows
    for (int d = 1; d <= 5; ++d) {
        EXPECT_FALSE(flat(first - d, 128)) << d;
        EXPECT_FALSE(flat(last + d, 128)) << d;
        EXPECT_FALSE(flat(128, first - d)) << d;
    }
    EXPECT_TRUE(flat(first - 7, 128));
    EXPECT_TRUE(flat(last + 7, 128));
    EXPECT_TRUE(flat(0, 0));
}

TEST(NormalMapMesh, DegenerateUvsAndBadInput) {
    Mesh mesh = quad(kLayouts[0]);
    // The second triangle's UVs collapse onto a line.
    mesh.uv.values.insert(mesh.uv.values.end(), {0.5, 0.5, 0.6, 0.6, 0.7, 0.7});
    mesh.uv.indices[3] = 4, mesh.uv.indices[4] = 5, mesh.uv.indices[5] = 6;
    normalmap::MeshOptions options = options_for(normalmap::Space::Tangent);
    normalmap::MeshBakeResult r = normalmap::normal_map_from_height(height_image(kLayouts[0]), mesh, options, "h.exr", "m.obj");
    for (float v : r.map.pixels) ASSERT_TRUE(std::isfinite(v));
    EXPECT_EQ(r.degenerate_uv_triangles, 1u);

    Mesh no_uv = quad(kLayouts[0]);
    no_uv.uv = {2, {}, {}};
    try {
        normalmap::normal_map_from_height(height_image(kLayouts[0]), no_uv, options, "h.exr", "m.obj");
        ADD_FAILURE() << "a mesh without UVs was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "m.obj");
    }
    Mesh no_normals = quad(kLayouts[0]);
    no_normals.normal = {3, {}, {}};
    normalmap::MeshBakeResult smooth =
        normalmap::normal_map_from_height(height_image(kLayouts[0]), no_normals, options_for(normalmap::Space::Object),
                                          "h.exr", "m.obj");
    EXPECT_LE(worst_error(kLayouts[0], smooth.map, [](Vec3 n) { return n; }), 0.1);
}

// Two islands side by side in UV with different constant heights: the step
// between them is not a slope of either, so every texel stays flat.
TEST(NormalMapMesh, StencilsDoNotReadAcrossIslands) {
    Mesh mesh;
    for (double x0 : {0.0, 2.0}) {
        uint32_t base = uint32_t(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {{x0, 0, 0}, {x0 + 1, 0, 0}, {x0 + 1, 1, 0}, {x0, 1, 0}});
        double u0 = x0 == 0 ? 0 : 0.5;
        mesh.uv.values.insert(mesh.uv.values.end(), {u0, 0, u0 + 0.5, 0, u0 + 0.5, 1, u0, 1});
        mesh.add_face({base, base + 1, base + 2});
        mesh.add_face({base, base + 2, base + 3});
    }
    mesh.uv.indices = mesh.face_vertices;
    Image step(64, 64, 1);
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) step.at(i, j, 0) = i < 32 ? 0.2f : 0.8f;
    for (normalmap::Filter filter : {normalmap::Filter::Central4, normalmap::Filter::Central, normalmap::Filter::Sobel,
                                     normalmap::Filter::Scharr, normalmap::Filter::Forward}) {
        normalmap::MeshOptions options = options_for(normalmap::Space::Object);
        options.image.filter = filter;
        options.padding = 0;
        normalmap::MeshBakeResult r = normalmap::normal_map_from_height(step, mesh, options, "step.exr", "two.obj");
        EXPECT_EQ(r.covered_texels, 64u * 64u);
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) ASSERT_EQ(r.map.at(i, j, 2), 1.0f) << int(filter) << " " << i << "," << j;
    }
}

// Coverage, the normals, padding and encoding run in parallel over rows: the
// map (8-bit, tangent space, 16 rings of padding over the 16 bands of 256
// rows) and the counts are the same for 1, 2 and 3 threads.
TEST(NormalMapMesh, SameForAnyThreadCount) {
    const Layout& layout = kLayouts[3];   // rotated: islands' edges cross every band
    normalmap::MeshOptions options = options_for(normalmap::Space::Tangent);
    options.image.bits = 8;
    options.padding = 16;
    auto bake = [&](int threads) {
        set_thread_count(threads);
        normalmap::MeshBakeResult r =
            normalmap::normal_map_from_height(height_image(layout), quad(layout), options, "h.exr", "quad.obj");
        set_thread_count(0);
        return r;
    };
    const normalmap::MeshBakeResult one = bake(1);
    for (int threads : {2, 3}) {
        const normalmap::MeshBakeResult r = bake(threads);
        EXPECT_EQ(r.covered_texels, one.covered_texels);
        EXPECT_EQ(r.map.pixels, one.map.pixels) << threads;
    }
}
