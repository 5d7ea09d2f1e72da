// NORMAL_MAP_GREEN_FLIPPED on maps made here from analytic height fields
// (not by meshtex's baker): green up passes, green down is flagged at the
// material's normalTexture, and maps that cannot tell (flat, noise, a
// separable sum f(u) + g(v) whose cross derivative is 0) stay silent.
// tests/e2e/check_normal_maps.sh runs meshtex-normalmap's own maps.
#include <meshtex/check.h>
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace meshtex;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSize = 64;

// The 8-bit PNG of the tangent-space map of `normal` over the unit square,
// green up unless `green_down`.
std::string normal_map_png(const std::function<Vec3(double, double)>& normal, bool green_down) {
    Image map(kSize, kSize, 3);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            Vec3 n = normal((x + 0.5) / kSize, 1 - (y + 0.5) / kSize);
            if (green_down) n.y = -n.y;
            map.at(x, y, 0) = float(n.x * 0.5 + 0.5), map.at(x, y, 1) = float(n.y * 0.5 + 0.5);
            map.at(x, y, 2) = float(n.z * 0.5 + 0.5);
        }
    return write_image(map, "n.png", {});
}

// n = normalize(-s h_u, -s h_v, 1) from the height's partial derivatives.
std::function<Vec3(double, double)> from_height(std::function<double(double, double)> h_u,
                                                std::function<double(double, double)> h_v) {
    return [=](double u, double v) { return normalized(Vec3{-0.05 * h_u(u, v), -0.05 * h_v(u, v), 1}); };
}

// h = sin(4 pi u) sin(6 pi v): h_uv is nowhere small for long.
const auto kBumps = from_height([](double u, double v) { return 4 * kPi * std::cos(4 * kPi * u) * std::sin(6 * kPi * v); },
                                [](double u, double v) { return 6 * kPi * std::sin(4 * kPi * u) * std::cos(6 * kPi * v); });

// A unit quad whose one material binds `png` as its normal map.
Mesh mapped_quad(const std::string& png) {
    Mesh mesh = meshtex::testing::uv_grid(1, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    mesh.materials.resize(1);
    mesh.materials[0].normal_texture = TextureRef{};
    mesh.materials[0].normal_texture->image.bytes = png;
    mesh.face_material.assign(mesh.face_count(), 0);
    return mesh;
}

std::vector<check::Finding> flipped(const Mesh& mesh) {
    std::vector<check::Finding> out;
    for (const check::Finding& f : check::check_mesh(mesh, {}, "quad.glb", {}).findings)
        if (f.code == "NORMAL_MAP_GREEN_FLIPPED") out.push_back(f);
    return out;
}

}  // namespace

TEST(CheckNormalMapConvention, GreenUpPassesAndGreenDownIsFlagged) {
    EXPECT_TRUE(flipped(mapped_quad(normal_map_png(kBumps, false))).empty());
    const auto found = flipped(mapped_quad(normal_map_png(kBumps, true)));
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].pointer, "/materials/0/normalTexture");
    const size_t at = found[0].message.find("curl correlation ");
    ASSERT_NE(at, std::string::npos) << found[0].message;
    EXPECT_LT(std::stod(found[0].message.substr(at + 17)), -0.95) << found[0].message;
}

TEST(CheckNormalMapConvention, MapsThatCannotTellStaySilent) {
    const auto flat = [](double, double) { return Vec3{0, 0, 1}; };
    const auto separable = from_height([](double u, double) { return 4 * kPi * std::cos(4 * kPi * u); },
                                       [](double, double v) { return 6 * kPi * std::cos(6 * kPi * v); });
    uint32_t state = 12345;
    const auto noise = [&](double, double) {
        auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0 - 0.5; };
        return normalized(Vec3{next(), next(), 2});
    };
    for (bool down : {false, true}) {
        EXPECT_TRUE(flipped(mapped_quad(normal_map_png(flat, down))).empty()) << down;
        EXPECT_TRUE(flipped(mapped_quad(normal_map_png(separable, down))).empty()) << down;
        EXPECT_TRUE(flipped(mapped_quad(normal_map_png(noise, down))).empty()) << down;
    }
}

TEST(CheckNormalMapConvention, OnlyMapsOfUsedMaterialsAreRead) {
    Mesh mesh = mapped_quad(normal_map_png(kBumps, true));
    mesh.materials.push_back({});
    mesh.face_material.assign(mesh.face_count(), 1);
    EXPECT_TRUE(flipped(mesh).empty());
    mesh.face_material.assign(mesh.face_count(), 0);
    mesh.materials[0].normal_texture->image.bytes = "not an image";
    EXPECT_TRUE(flipped(mesh).empty());
}
