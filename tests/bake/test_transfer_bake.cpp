// bake_transfer against analytic answers: a bump field over a plane (height
// and normals from the field's own formula and gradient), a sphere (normals
// and curvature of the exact sphere at every hit), the occlusion a square
// casts on the plane beneath it (the view factor of a parallel rectangle),
// a closed dome, the inside of a hemisphere (half the sky open), a
// sphere's thickness (its mean chord), a texture through the detailed mesh's own UVs; and its
// contract: thread counts, cages, misses and bad input.
#include <meshtex/bake.h>

#include "bake_meshes.h"
#include "transfer_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meshtex {
namespace {

using bake::TransferMap;
using testing::height_field;
using testing::texel_centre_uv;

Vec3 decode(const Image& map, int x, int y) {
    return {map.at(x, y, 0) * 2.0 - 1, map.at(x, y, 1) * 2.0 - 1, map.at(x, y, 2) * 2.0 - 1};
}

double degrees_between(Vec3 a, Vec3 b) {
    return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

std::vector<bake::TransferRequest> requests(std::initializer_list<TransferMap> maps) {
    std::vector<bake::TransferRequest> r;
    for (TransferMap m : maps) r.push_back({m, std::string(bake::name(m)), nullptr});
    return r;
}

bake::TransferOptions options_at(int size) {
    bake::TransferOptions o;
    o.width = o.height = size;
    return o;
}

// h = A sin(2 pi k x) cos(2 pi k y) over the unit square.
constexpr double kAmplitude = 0.02, kWaves = 2;
double bump(double x, double y) {
    return kAmplitude * std::sin(2 * std::numbers::pi * kWaves * x) * std::cos(2 * std::numbers::pi * kWaves * y);
}
Vec3 bump_normal(double x, double y) {
    const double w = 2 * std::numbers::pi * kWaves;
    const double hx = kAmplitude * w * std::cos(w * x) * std::cos(w * y),
                 hy = -kAmplitude * w * std::sin(w * x) * std::sin(w * y);
    return normalized({-hx, -hy, 1});
}

TEST(TransferBake, HeightAndNormalsOfABumpFieldOverAPlane) {
    const Mesh low = height_field(1, 0, 1, 0, 1, [](double, double) { return 0.0; });
    // 250 quads a side: texel centres fall between HIGH's vertices.
    const Mesh high = height_field(250, 0, 1, 0, 1, bump);
    const int size = 128;
    bake::TransferOptions o = options_at(size);
    o.max_distance = 0.1, o.max_distance_relative = false;
    const auto maps = requests({TransferMap::Height, TransferMap::Normal, TransferMap::ObjectNormal});
    const bake::TransferResult r = bake::bake_transfer(low, high, maps, o);
    ASSERT_EQ(r.maps.size(), 3u);
    EXPECT_EQ(r.missed_texels, 0u);
    EXPECT_EQ(r.covered_texels, size_t(size * size));
    // Linear interpolation of the field over HIGH's right triangles (legs
    // s = 1/250): at most |H| R^2 / 2 with R = s / sqrt(2) the circumradius
    // and |H| <= sqrt(2) A (2 pi k)^2 the Hessian's norm: 1.8e-5.
    double worst_height = 0, worst_tangent = 0, worst_object = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const Vec2 uv = texel_centre_uv(x, y, size, size);
            worst_height = std::max(worst_height, std::abs(r.maps[0].image.at(x, y, 0) - bump(uv.x, uv.y)));
            // UVs along x and y: the tangent frame is the object frame.
            worst_tangent = std::max(worst_tangent, degrees_between(decode(r.maps[1].image, x, y), bump_normal(uv.x, uv.y)));
            worst_object = std::max(worst_object, degrees_between(decode(r.maps[2].image, x, y), bump_normal(uv.x, uv.y)));
        }
    EXPECT_LT(worst_height, 1.8e-5);
    EXPECT_LT(worst_tangent, 0.1);
    EXPECT_LT(worst_object, 0.1);
    EXPECT_NEAR(r.maps[0].max, kAmplitude, 1e-3);
    EXPECT_NEAR(r.maps[0].min, -kAmplitude, 1e-3);
    EXPECT_LT(r.refinement, 1e-6);
}

// LOW a coarse sphere, HIGH a fine one of radius R: at every covered texel
// the hit lies on the sphere, HIGH's normal is the sphere's there, and the
// mean curvature is 1 / R.
TEST(TransferBake, NormalsAndCurvatureOfASphere) {
    const Mesh low = testing::uv_sphere(16, 8);
    Mesh high = testing::uv_sphere(512, 256);
    const double radius = 1.03;
    for (Vec3& p : high.positions) p = p * radius;
    const int size = 256;
    bake::TransferOptions o = options_at(size);
    o.padding = 0;
    const auto maps = requests({TransferMap::ObjectNormal, TransferMap::Position, TransferMap::Curvature,
                                TransferMap::Height});
    const bake::TransferResult r = bake::bake_transfer(low, high, maps, o);
    EXPECT_EQ(r.missed_texels, 0u);
    // The fine sphere's chords sag by at most R (1 - cos(pi / 256)).
    const double sag = radius * (1 - std::cos(std::numbers::pi / 256));
    double worst_angle = 0, worst_radius = 0, worst_curvature = 0;
    size_t checked = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const Vec3 p{r.maps[1].image.at(x, y, 0), r.maps[1].image.at(x, y, 1), r.maps[1].image.at(x, y, 2)};
            // Rows next to the poles hold texels on degenerate UV triangles.
            if (y < 2 || y >= size - 2) continue;
            ++checked;
            worst_angle = std::max(worst_angle, degrees_between(decode(r.maps[0].image, x, y), p));
            worst_radius = std::max(worst_radius, std::abs(length(p) - radius));
            worst_curvature = std::max(worst_curvature, std::abs(r.maps[2].image.at(x, y, 0) * radius - 1));
        }
    EXPECT_GT(checked, size_t(size * (size - 4) * 9 / 10));
    EXPECT_LT(worst_angle, 0.1);
    EXPECT_LT(worst_radius, sag + 1e-6);   // float storage of the position map
    EXPECT_LT(worst_curvature, 1e-3);
    // LOW lies inside the sphere of radius 1: every height is outward.
    EXPECT_GT(r.maps[3].min, 0.0);
    EXPECT_LT(r.maps[3].max, radius - 1 + sag + 1e-9 + (1 - std::cos(std::numbers::pi / 8)));
}

// The view factor from a point to a parallel rectangle with one corner
// straight above it, sides w and h at height c (Howell's catalogue, B-3).
double corner_view_factor(double w, double h, double c) {
    const double x = w / c, y = h / c, sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
    return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * std::numbers::pi);
}

TEST(TransferBake, OcclusionUnderASquareIsOneMinusItsViewFactor) {
    const Mesh low = height_field(1, -2, 2, -2, 2, [](double, double) { return 0.0; });
    Mesh high = height_field(8, -4, 4, -4, 4, [](double, double) { return 0.0; });
    const double a = 0.5, c = 0.5;   // the box's bottom: [-a, a]^2 at height c
    testing::add_box(high, {-a, -a, c}, {a, a, c + 0.5});
    high.uv = {};
    const int size = 64;
    bake::TransferOptions o = options_at(size);
    o.max_distance = 0.1, o.max_distance_relative = false;
    o.ao_rays = 1024;
    const bake::TransferResult r = bake::bake_transfer(low, high, requests({TransferMap::Ao}), o);
    double worst = 0;
    int under = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const Vec2 uv = texel_centre_uv(x, y, size, size);
            const double px = -2 + 4 * uv.x, py = -2 + 4 * uv.y;
            const double ao = r.maps[0].image.at(x, y, 0);
            if (std::abs(px) < a && std::abs(py) < a) {
                const double f = corner_view_factor(a - px, a - py, c) + corner_view_factor(a + px, a - py, c) +
                                 corner_view_factor(a - px, a + py, c) + corner_view_factor(a + px, a + py, c);
                worst = std::max(worst, std::abs(ao - (1 - f)));
                ++under;
            } else if (std::abs(px) > 1.8 || std::abs(py) > 1.8) {
                EXPECT_GT(ao, 0.9);   // far from the box, open sky mostly
            }
        }
    EXPECT_GT(under, 200);
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(r.secondary_rays, size_t(size * size) * 1024);
}

// Ambient occlusion casts its rays from the charts' texels only: a gutter
// adds no secondary rays, and its values extend the chart's (pull-push
// blends them, so they stay within the chart's range), while the primary
// maps trace their gutters.
TEST(TransferBake, SecondaryMapsTraceOnlyTheCharts) {
    Mesh low = height_field(1, -2, 2, -2, 2, [](double, double) { return 0.0; });
    for (double& t : low.uv.values) t = 0.25 + 0.5 * t;   // one chart in the middle of the image
    Mesh high = height_field(8, -4, 4, -4, 4, [](double, double) { return 0.0; });
    testing::add_box(high, {-0.5, -0.5, 0.5}, {0.5, 0.5, 1});
    high.uv = {};
    const int size = 32;
    bake::TransferOptions o = options_at(size);
    o.max_distance = 0.1, o.max_distance_relative = false;
    o.ao_rays = 64;
    const auto maps = requests({TransferMap::Ao, TransferMap::Height});
    o.padding = 0;
    const bake::TransferResult bare = bake::bake_transfer(low, high, maps, o);
    o.padding = 4;
    const bake::TransferResult padded = bake::bake_transfer(low, high, maps, o);
    EXPECT_EQ(bare.gutter_texels, 0u);
    EXPECT_GT(padded.gutter_texels, 4u * 4 * 16);
    EXPECT_EQ(padded.secondary_rays, bare.secondary_rays);
    EXPECT_GT(padded.primary_rays, bare.primary_rays);
    const Image& ao = padded.maps[0].image;
    const int first = size / 4, last = 3 * size / 4 - 1;   // the chart's texels
    float lo = 1, hi = 0;
    for (int y = first; y <= last; ++y)
        for (int x = first; x <= last; ++x) lo = std::min(lo, ao.at(x, y, 0)), hi = std::max(hi, ao.at(x, y, 0));
    for (int k = 1; k <= 4; ++k) {
        for (int x = first; x <= last; ++x) {
            EXPECT_GE(ao.at(x, first - k, 0), lo - 1e-6f);
            EXPECT_LE(ao.at(x, first - k, 0), hi + 1e-6f);
        }
        // The height map's gutter is traced: the plane continues, height 0.
        EXPECT_NEAR(padded.maps[1].image.at(size / 2, first - k, 0), 0, 1e-9);
    }
    EXPECT_LT(lo, 0.9f);   // the box occludes part of the chart
}

TEST(TransferBake, InsideAClosedDomeEverythingIsOccludedWithinReach) {
    const Mesh low = height_field(1, -0.5, 0.5, -0.5, 0.5, [](double, double) { return 0.0; });
    Mesh dome = testing::uv_sphere(64, 32);   // the whole sphere: closed around the plane
    Mesh high = testing::merged_positions(height_field(4, -1.2, 1.2, -1.2, 1.2, [](double, double) { return 0.0; }), dome);
    bake::TransferOptions o = options_at(32);
    o.max_distance = 0.05, o.max_distance_relative = false;
    o.ao_rays = 64;
    o.ao_distance = 10;
    const auto closed = bake::bake_transfer(low, high, requests({TransferMap::Ao}), o);
    // The sphere's facets lie within 1 - cos(pi / 32) = 0.005 of radius 1.
    o.ao_distance = 0.99 - 0.5 * std::sqrt(2.0);
    const auto short_reach = bake::bake_transfer(low, high, requests({TransferMap::Ao}), o);
    for (size_t t = 0; t < 32 * 32; ++t) {
        EXPECT_EQ(closed.maps[0].image.pixels[t], 0.0f);
        EXPECT_EQ(short_reach.maps[0].image.pixels[t], 1.0f);
    }
}

// From a point on the inside of a sphere, every patch of it subtends a view
// factor of its area over the sphere's, 1 / (4 pi R^2) per unit area (the
// sphere's classic property): a bowl, half of it, hides half of the
// cosine-weighted sky from every point inside it, rim and bottom alike.
TEST(TransferBake, InsideAHemisphereHalfTheSkyIsOpen) {
    Mesh low = testing::hemisphere_bowl(32, 8, 0.99), high = testing::hemisphere_bowl(256, 64, 1);
    const int size = 32;
    bake::TransferOptions o = options_at(size);
    o.padding = 0;
    o.max_distance = 0.05, o.max_distance_relative = false;
    o.ao_rays = 1024;
    o.ao_distance = 10;
    const bake::TransferResult r = bake::bake_transfer(low, high, requests({TransferMap::Ao}), o);
    EXPECT_EQ(r.missed_texels, 0u);
    // HIGH's facets tilt its normals by up to pi / 256 from the sphere's.
    double worst = 0, sum = 0;
    for (int y = 1; y < size - 1; ++y)   // rows next to the pole hold degenerate UV triangles
        for (int x = 0; x < size; ++x) {
            const double ao = r.maps[0].image.at(x, y, 0);
            worst = std::max(worst, std::abs(ao - 0.5));
            sum += ao - 0.5;
        }
    EXPECT_LT(worst, 0.015);   // measured 0.0068
    EXPECT_LT(std::abs(sum / (size * (size - 2))), 0.001);
}

// Into a sphere of radius R from its surface, a ray at angle t to the inward
// normal runs a chord of 2 R cos t; over cosine-weighted directions the mean
// of cos t is 2/3, so the thickness is 4 R / 3 at every point.
TEST(TransferBake, ThicknessOfASphereIsItsMeanChord) {
    const Mesh low = testing::uv_sphere(16, 8);
    Mesh high = testing::uv_sphere(256, 128);
    const double radius = 1.02;
    for (Vec3& p : high.positions) p = p * radius;
    const int size = 32;
    bake::TransferOptions o = options_at(size);
    o.padding = 0;
    o.ao_rays = 1024;
    o.ao_distance = 10;
    const bake::TransferResult r = bake::bake_transfer(low, high, requests({TransferMap::Thickness}), o);
    EXPECT_EQ(r.missed_texels, 0u);
    double worst = 0, sum = 0;
    for (int y = 1; y < size - 1; ++y)
        for (int x = 0; x < size; ++x) {
            const double t = r.maps[0].image.at(x, y, 0) / radius;
            worst = std::max(worst, std::abs(t - 4.0 / 3));
            sum += t - 4.0 / 3;
        }
    EXPECT_LT(worst, 0.005);   // measured 0.0011
    EXPECT_LT(std::abs(sum / (size * (size - 2))), 0.001);
}

// HIGH's UVs run along y where LOW's run along x: the texture arrives
// through HIGH's, exactly for a ramp (bilinear reconstructs it exactly).
TEST(TransferBake, TexturesTravelThroughTheDetailedMeshsUvs) {
    const Mesh low = height_field(1, 0, 1, 0, 1, [](double, double) { return 0.0; });
    Mesh high = height_field(4, 0, 1, 0, 1, [](double, double) { return 0.0; });
    for (size_t i = 0; i < high.uv.values.size(); i += 2) std::swap(high.uv.values[i], high.uv.values[i + 1]);
    Image ramp(64, 4, 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 64; ++x) ramp.at(x, y, 0) = float((x + 0.5) / 64);
    const int size = 32;
    bake::TransferOptions o = options_at(size);
    const std::vector<bake::TransferRequest> maps{{TransferMap::Texture, "albedo", &ramp}};
    const auto r = bake::bake_transfer(low, high, maps, o);
    ASSERT_EQ(r.maps[0].name, "albedo");
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const Vec2 uv = texel_centre_uv(x, y, size, size);
            // High's u is low's v; the ramp is exact away from its wrapped ends.
            if (uv.y > 1.0 / 64 && uv.y < 1 - 1.0 / 64) {
                EXPECT_NEAR(r.maps[0].image.at(x, y, 0), uv.y, 1e-6);
            }
        }
}

TEST(TransferBake, SameImagesForAnyThreadCount) {
    const Mesh low = testing::uv_sphere(12, 6);
    Mesh high = testing::uv_sphere(96, 48);
    for (Vec3& p : high.positions) p = p * (1 + 0.01 * std::sin(7 * p.x) * std::cos(5 * p.y));
    bake::TransferOptions o = options_at(48);
    o.samples = 2;
    o.ao_rays = 8;
    const auto maps = requests({TransferMap::Normal, TransferMap::Ao, TransferMap::Height, TransferMap::Thickness});
    set_thread_count(1);
    const auto one = bake::bake_transfer(low, high, maps, o);
    set_thread_count(2);
    const auto two = bake::bake_transfer(low, high, maps, o);
    set_thread_count(0);
    for (size_t m = 0; m < maps.size(); ++m) {
        EXPECT_TRUE(one.maps[m].image.pixels == two.maps[m].image.pixels) << one.maps[m].name;
        EXPECT_EQ(one.maps[m].error_estimate, two.maps[m].error_estimate);
    }
    EXPECT_EQ(one.secondary_rays, two.secondary_rays);
}

// A cage around LOW finds what the rays along the normal find.
TEST(TransferBake, ACageFindsTheSameSurface) {
    const Mesh low = testing::uv_sphere(16, 8);
    Mesh high = testing::uv_sphere(128, 64);
    for (Vec3& p : high.positions) p = p * 1.02;
    Mesh cage = low;
    for (Vec3& p : cage.positions) p = p * 1.2;
    bake::TransferOptions o = options_at(64);
    o.padding = 0;
    const auto maps = requests({TransferMap::ObjectNormal});
    const auto plain = bake::bake_transfer(low, high, maps, o);
    o.cage = &cage;
    const auto caged = bake::bake_transfer(low, high, maps, o);
    EXPECT_EQ(caged.missed_texels, 0u);
    double worst = 0;
    for (int y = 2; y < 62; ++y)
        for (int x = 0; x < 64; ++x)
            worst = std::max(worst, degrees_between(decode(plain.maps[0].image, x, y), decode(caged.maps[0].image, x, y)));
    // The cage's rays hit a little off the normal's point on a curved surface.
    EXPECT_LT(worst, 3.0);
    Mesh other = testing::uv_sphere(16, 9);
    o.cage = &other;
    try {
        bake::bake_transfer(low, high, maps, o, "low.obj", "high.obj", "cage.obj");
        FAIL() << "a cage of other topology was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "cage.obj");
    }
}

TEST(TransferBake, MissesAreCountedAndMasked) {
    const Mesh low = height_field(1, 0, 1, 0, 1, [](double, double) { return 0.0; });
    // HIGH covers the left half only.
    const Mesh high = height_field(4, -0.5, 0.5, 0, 1, [](double, double) { return 0.01; });
    bake::TransferOptions o = options_at(32);
    const auto r = bake::bake_transfer(low, high, requests({TransferMap::Height}), o);
    EXPECT_EQ(r.missed_texels, size_t(16 * 32));
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) EXPECT_EQ(r.missed[size_t(y * 32 + x)], x >= 16) << x << "," << y;
    // Missed texels are filled from their neighbours, not left at zero.
    EXPECT_NEAR(r.maps[0].image.at(31, 16, 0), 0.01, 1e-6);
}

TEST(TransferBake, RejectsWhatItCannotBake) {
    const Mesh low = height_field(1, 0, 1, 0, 1, [](double, double) { return 0.0; });
    const Mesh high = height_field(2, 0, 1, 0, 1, [](double, double) { return 0.0; });
    const bake::TransferOptions o = options_at(16);
    auto fails = [&](const Mesh& l, const Mesh& h, std::vector<bake::TransferRequest> maps, ExitStatus status,
                     const std::string& file, const std::string& words) {
        try {
            bake::bake_transfer(l, h, maps, o, "low.obj", "high.obj");
            ADD_FAILURE() << "accepted: " << words;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), status) << e.what();
            EXPECT_EQ(e.file(), file) << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    Mesh no_uv = low;
    no_uv.uv = {};
    fails(no_uv, high, requests({TransferMap::Normal}), ExitStatus::InvalidInput, "low.obj", "meshtex-atlas");
    fails(low, Mesh{}, requests({TransferMap::Normal}), ExitStatus::InvalidInput, "high.obj", "no faces");
    Mesh nan = high;
    nan.positions[4].z = std::nan("");
    fails(low, nan, requests({TransferMap::Normal}), ExitStatus::InvalidInput, "high.obj", "not finite");
    fails(low, high, {{TransferMap::Texture, "albedo", nullptr}}, ExitStatus::Usage, "", "no texture");
    fails(low, high, {}, ExitStatus::Usage, "", "no map");
    Mesh high_no_uv = high;
    high_no_uv.uv = {};
    Image texture(2, 2, 3);
    fails(low, high_no_uv, {{TransferMap::Texture, "albedo", &texture}}, ExitStatus::InvalidInput, "high.obj", "UV");
    bake::TransferOptions bad = o;
    bad.max_distance = 0;
    EXPECT_THROW(bake::check_transfer_options(bad), Error);
    bad = o, bad.ao_rays = 0;
    EXPECT_THROW(bake::check_transfer_options(bad), Error);
}

}  // namespace
}  // namespace meshtex
