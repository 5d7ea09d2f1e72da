// Level-of-detail sampling: lambda against analytic footprints (scaled,
// rotated, non-square textures), trilinear weights on a checker whose levels
// are known exactly, the anisotropic probe count and lambda of Vulkan's
// formulas, probe placement, linear ramps at every level, constants under
// every filter, and wrap modes at coarse levels.
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace meshtex;
using texture::LodSelection;
using texture::MipFilter;
using texture::MipMap;
using texture::SampleOptions;
using texture::Wrap;

namespace {

template <class F>
Image make_image(int w, int h, int channels, F f) {
    Image image(w, h, channels);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < channels; ++c) image.at(i, j, c) = float(f(i, j, c));
    return image;
}

SampleOptions with_filter(MipFilter filter, Wrap wrap = Wrap::Repeat) {
    SampleOptions o;
    o.filter = filter;
    o.wrap_u = o.wrap_v = wrap;
    return o;
}

// A footprint given in level-0 texels (x right, y down the image), as UV
// derivatives of a w x h texture.
Vec2 uv_from_texels(double tx, double ty, int w, int h) { return {tx / w, -ty / h}; }

// Derivatives with lengths a (along angle theta) and b (perpendicular), in
// texels of a w x h texture.
std::pair<Vec2, Vec2> rotated_footprint(double a, double b, double theta, int w, int h) {
    double c = std::cos(theta), s = std::sin(theta);
    return {uv_from_texels(a * c, a * s, w, h), uv_from_texels(-b * s, b * c, w, h)};
}

double lcg(unsigned& state) {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1 << 24);
}

}  // namespace

TEST(TextureLod, ScaledIdentityFootprintsGiveIntegerLevels) {
    MipMap map = texture::build_mipmap(Image(256, 256, 1));   // 9 levels
    SampleOptions o = with_filter(MipFilter::Trilinear);
    for (int k = -3; k <= 11; ++k) {
        double texels = std::ldexp(1.0, k);
        LodSelection lod = texture::select_lod(map, {texels / 256, 0}, {0, texels / 256}, o);
        EXPECT_EQ(lod.lambda, float(k)) << k;
        int expected = std::clamp(k, 0, 8);
        EXPECT_EQ(lod.level, float(expected)) << k;
        EXPECT_EQ(lod.level0, expected) << k;
        EXPECT_EQ(lod.blend, 0.0f) << k;
        EXPECT_EQ(lod.probes, 1);
    }
}

TEST(TextureLod, RotatedFootprintsOnNonSquareTexturesGiveLog2OfTheLongerSide) {
    MipMap map = texture::build_mipmap(Image(512, 128, 1));   // 10 levels
    SampleOptions o = with_filter(MipFilter::Trilinear);
    for (double theta : {0.0, 0.3, 1.0, 2.2, -0.7})
        for (double a : {1.0, 3.0, 10.0, 100.0})
            for (double ratio : {1.0, 0.5, 0.1}) {
                auto [dx, dy] = rotated_footprint(a, a * ratio, theta, 512, 128);
                LodSelection lod = texture::select_lod(map, dx, dy, o);
                EXPECT_NEAR(lod.lambda, std::log2(a), 2e-6) << theta << " " << a << " " << ratio;
                // The same footprint with x and y exchanged selects the same level.
                EXPECT_NEAR(texture::select_lod(map, dy, dx, o).lambda, std::log2(a), 2e-6);
            }
}

TEST(TextureLod, TrilinearBlendsTheTwoLevelsAroundLambda) {
    // A checker of 4 x 4 texel squares: level 2 is a one-texel checker of
    // exact 0 and 1, level 3 is 0.5 everywhere.
    MipMap map = texture::build_mipmap(make_image(64, 64, 1, [](int i, int j, int) { return (i / 4 + j / 4) % 2; }));
    SampleOptions o = with_filter(MipFilter::Trilinear);
    double texels = std::exp2(2.3);
    LodSelection lod = texture::select_lod(map, {texels / 64, 0}, {0, texels / 64}, o);
    EXPECT_EQ(lod.level0, 2);
    EXPECT_EQ(lod.level1, 3);
    EXPECT_NEAR(lod.blend, 0.3, 1e-5);
    // Level-2 texel (1, 0) is white: its centre is u = 1.5 / 16, v = 1 - 0.5 / 16.
    float value;
    texture::sample(map, {1.5 / 16, 1 - 0.5 / 16}, {texels / 64, 0}, {0, texels / 64}, o, &value);
    EXPECT_NEAR(value, 0.7 * 1 + 0.3 * 0.5, 1e-5);
    texture::sample(map, {0.5 / 16, 1 - 0.5 / 16}, {texels / 64, 0}, {0, texels / 64}, o, &value);
    EXPECT_NEAR(value, 0.7 * 0 + 0.3 * 0.5, 1e-5);
    // Bias and clamps move the level; Bilinear stays on level 0.
    o.lod_bias = 1;
    EXPECT_NEAR(texture::select_lod(map, {texels / 64, 0}, {0, 0}, o).level, 3.3, 1e-5);
    o.lod_bias = 0;
    o.max_lod = 2.1f;
    EXPECT_NEAR(texture::select_lod(map, {texels / 64, 0}, {0, 0}, o).level, 2.1, 1e-6);
    o.min_lod = o.max_lod = 5.5f;
    EXPECT_NEAR(texture::select_lod(map, {0, 0}, {0, 0}, o).level, 5.5, 1e-6);
    o = with_filter(MipFilter::Bilinear);
    LodSelection bilinear = texture::select_lod(map, {texels / 64, 0}, {0, texels / 64}, o);
    EXPECT_NEAR(bilinear.lambda, 2.3, 1e-5);
    EXPECT_EQ(bilinear.level0, 0);
    EXPECT_EQ(bilinear.blend, 0.0f);
}

TEST(TextureLod, AnisotropicProbeCountAndLambdaFollowVulkan) {
    MipMap map = texture::build_mipmap(Image(1024, 1024, 1));
    SampleOptions o = with_filter(MipFilter::Anisotropic);
    struct Case {
        double aspect;
        int probes;
        double lambda;   // log2(rho_max / eta) with rho_min = 2 texels
    };
    // Rotated by 0.002 rad, the 3:1 footprint's eta rounds to 3.0000005 in
    // float: a plain ceil would take a fourth probe.
    for (Case c : {Case{1, 1, 1}, Case{2, 2, 1}, Case{3, 3, 1}, Case{4, 4, 1}, Case{16, 16, 1}, Case{32, 16, 2},
                   Case{2.5, 3, 1}})
        for (double theta : {0.0, 0.002, 0.25, 1.3, std::numbers::pi / 2}) {
            // Major along x, then along y.
            auto [dx, dy] = rotated_footprint(2 * c.aspect, 2, theta, 1024, 1024);
            for (bool swap : {false, true}) {
                LodSelection lod = swap ? texture::select_lod(map, dy, dx, o) : texture::select_lod(map, dx, dy, o);
                EXPECT_EQ(lod.probes, c.probes) << c.aspect << " " << theta << " " << swap;
                EXPECT_NEAR(lod.eta, std::min(c.aspect, 16.0), 1e-5 * c.aspect);
                EXPECT_NEAR(lod.lambda, c.lambda, 2e-6) << c.aspect << " " << theta;
            }
        }
    // maxAnisotropy 4 with a 16:1 footprint: eta = 4, lambda = log2(32 / 4).
    o.max_anisotropy = 4;
    LodSelection lod = texture::select_lod(map, {32.0 / 1024, 0}, {0, 2.0 / 1024}, o);
    EXPECT_EQ(lod.probes, 4);
    EXPECT_FLOAT_EQ(lod.lambda, 3);
    // A degenerate (line) footprint takes maxAnisotropy.
    o.max_anisotropy = 16;
    lod = texture::select_lod(map, {0, 0}, {0, 64.0 / 1024}, o);
    EXPECT_EQ(lod.probes, 16);
    EXPECT_FLOAT_EQ(lod.lambda, 2);
}

TEST(TextureLod, AnisotropicProbesLieAlongTheMajorAxis) {
    MipMap map = texture::build_mipmap(Image(256, 128, 1));
    SampleOptions o = with_filter(MipFilter::Anisotropic);
    Vec2 uv{0.3, 0.6};
    for (double theta : {0.0, 0.4, 2.0})
        for (bool major_is_y : {false, true}) {
            auto [a, b] = rotated_footprint(24, 3, theta, 256, 128);   // a is the major axis
            Vec2 dx = major_is_y ? b : a, dy = major_is_y ? a : b;
            LodSelection lod = texture::select_lod(map, dx, dy, o);
            ASSERT_EQ(lod.probes, 8);
            std::vector<Vec2> offsets;
            for (int k = 0; k < lod.probes; ++k) offsets.push_back(texture::probe_uv(lod, uv, k) - uv);
            for (int k = 0; k < lod.probes; ++k) {
                // On the line through uv along a, k / N - (N - 1) / (2 N) of the way.
                double t = (k + 0.5) / 8 - 0.5;
                EXPECT_NEAR(offsets[k].x, a.x * t, 1e-12) << theta << " " << major_is_y << " " << k;
                EXPECT_NEAR(offsets[k].y, a.y * t, 1e-12);
                EXPECT_NEAR(cross2(offsets[k], a), 0, 1e-15);
                Vec2 mirrored = offsets[k] + offsets[lod.probes - 1 - k];
                EXPECT_NEAR(mirrored.x, 0, 1e-15);
                EXPECT_NEAR(mirrored.y, 0, 1e-15);
            }
        }
}

TEST(TextureLod, AnisotropicFilteringBlursAlongTheMajorAxisOnly) {
    // Stripes of period 16 texels; the footprint is 1 texel across u and 16
    // along v. Anisotropic: lambda 0, probes along v. Trilinear: lambda 4.
    auto stripes = [](double x) { return 0.5 + 0.5 * std::cos(2 * std::numbers::pi * x / 16); };
    MipMap across_u = texture::build_mipmap(make_image(256, 256, 1, [&](int i, int, int) { return stripes(i + 0.5); }));
    MipMap across_v = texture::build_mipmap(make_image(256, 256, 1, [&](int, int j, int) { return stripes(j + 0.5); }));
    Vec2 dx = uv_from_texels(1, 0, 256, 256), dy = uv_from_texels(0, 16, 256, 256);
    Vec2 crest = {0.5 / 256 + 16.0 / 256 * 3, 1 - (0.5 / 256 + 16.0 / 256 * 5)};   // x = y = 0 mod 16
    float aniso, tri;
    texture::sample(across_u, crest, dx, dy, with_filter(MipFilter::Anisotropic), &aniso);
    texture::sample(across_u, crest, dx, dy, with_filter(MipFilter::Trilinear), &tri);
    // Stripes that do not change along the major axis stay sharp (the probes
    // are exact texel-centre reads at level 0 in x); trilinear washes them out.
    EXPECT_NEAR(aniso, stripes(0.5), 1e-5);
    EXPECT_LT(tri, 0.6);
    // Stripes that change along the major axis average out either way: the
    // 16 probes over one period sample it uniformly.
    texture::sample(across_v, crest, dx, dy, with_filter(MipFilter::Anisotropic), &aniso);
    EXPECT_NEAR(aniso, 0.5, 0.02);
}

// How far (in UV) the texel values of `level` may sit from the ramp's
// values at their centres: 0 for even sizes, whose 2 x 2 box is centred; an
// odd axis n = 2m + 1 is reduced by the 3-tap (m - k, m, k + 1) / n, whose
// weights' centroid (2k + 1.5 + (2k + 1 - m) / n input texels) lies within
// (m - 1) / (2m (2m + 1)) <= 1/20 input texel of the box centre (k + 0.5) n / m.
Vec2 odd_size_shift(const MipMap& map, int level) {
    Vec2 shift;
    for (int l = 0; l < level; ++l) {
        int w = map.levels[l].width, h = map.levels[l].height;
        if (w % 2 && w > 1) shift.x += 0.05 / w;
        if (h % 2 && h > 1) shift.y += 0.05 / h;
    }
    return shift;
}

TEST(TextureLod, LinearRampsSampleToTheValueAtTheCentreAtEveryLevel) {
    // The box filter maps a linear function of UV to the same function at
    // every level of a power-of-two texture (odd sizes: within the bound of
    // odd_size_shift), and bilinear, trilinear and the symmetric probe
    // pattern reproduce it, so every filter returns ramp(uv) wherever its
    // taps stay inside the image.
    auto ramp = [](double u, double v) { return 0.2 + 0.5 * u - 0.3 * v; };
    auto tolerance = [](Vec2 shift) { return 0.5 * shift.x + 0.3 * shift.y + 2e-6; };
    for (auto [w, h] : std::vector<std::pair<int, int>>{{64, 64}, {45, 27}}) {
        MipMap map = texture::build_mipmap(make_image(w, h, 2, [&](int i, int j, int c) {
            double value = ramp((i + 0.5) / w, 1 - (j + 0.5) / h);
            return c ? -value : value;
        }));
        unsigned seed = 7;
        for (int level = 0; level < map.level_count(); ++level) {
            const Image& l = map.levels[level];
            // Keep the whole footprint (an anisotropic one spans 2 level texels
            // along its major axis) plus the bilinear taps inside the image.
            double margin_u = 2.5 / l.width, margin_v = 2.5 / l.height;
            if (margin_u >= 0.5 || margin_v >= 0.5) break;
            for (int n = 0; n < 20; ++n) {
                Vec2 uv{margin_u + (1 - 2 * margin_u) * lcg(seed), margin_v + (1 - 2 * margin_v) * lcg(seed)};
                float out[2];
                texture::sample_level(map, level, uv, Wrap::Clamp, Wrap::Clamp, out);
                double tol = tolerance(odd_size_shift(map, level));
                EXPECT_NEAR(out[0], ramp(uv.x, uv.y), tol) << w << "x" << h << " level " << level;
                EXPECT_NEAR(out[1], -ramp(uv.x, uv.y), tol);
                // Trilinear and anisotropic with footprints that select this
                // level and the next (lambda = level + 0.5 where possible).
                double texels = std::exp2(level + (level + 1 < map.level_count() ? 0.5 : 0));
                double theta = 6 * lcg(seed);
                auto [iso_x, iso_y] = rotated_footprint(texels, texels, theta, w, h);
                auto [an_x, an_y] = rotated_footprint(4 * texels, texels, theta, w, h);
                double next_margin = level + 1 < map.level_count() ? 2.5 / map.levels[level + 1].width : 0;
                if (uv.x < next_margin || uv.x > 1 - next_margin) continue;
                next_margin = level + 1 < map.level_count() ? 2.5 / map.levels[level + 1].height : 0;
                if (uv.y < next_margin || uv.y > 1 - next_margin) continue;
                for (auto [filter, dx, dy] : {std::tuple{MipFilter::Trilinear, iso_x, iso_y},
                                              std::tuple{MipFilter::Anisotropic, an_x, an_y}}) {
                    texture::sample(map, uv, dx, dy, with_filter(filter, Wrap::Clamp), out);
                    double tol = tolerance(odd_size_shift(map, std::min(level + 1, map.level_count() - 1))) + 1e-5;
                    EXPECT_NEAR(out[0], ramp(uv.x, uv.y), tol) << w << "x" << h << " level " << level
                                                                 << " filter " << int(filter);
                }
            }
        }
    }
}

TEST(TextureLod, ConstantTexturesStayConstantUnderEveryFilterAndWrap) {
    MipMap map = texture::build_mipmap(make_image(50, 30, 3, [](int, int, int c) { return 0.25 + c; }));
    unsigned seed = 3;
    for (MipFilter filter : {MipFilter::Nearest, MipFilter::Bilinear, MipFilter::Trilinear, MipFilter::Anisotropic})
        for (Wrap wrap : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror})
            for (int n = 0; n < 200; ++n) {
                Vec2 uv{40 * lcg(seed) - 20, 40 * lcg(seed) - 20};
                Vec2 dx{std::exp2(-12 + 14 * lcg(seed)) * (lcg(seed) - 0.5), std::exp2(-12 + 14 * lcg(seed)) * (lcg(seed) - 0.5)};
                Vec2 dy{std::exp2(-12 + 14 * lcg(seed)) * (lcg(seed) - 0.5), std::exp2(-12 + 14 * lcg(seed)) * (lcg(seed) - 0.5)};
                float out[3];
                texture::sample(map, uv, dx, dy, with_filter(filter, wrap), out);
                for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[c], 0.25 + c, 2e-6) << int(filter) << " " << int(wrap);
            }
}

TEST(TextureLod, NearestAndBilinearReadLevelZero) {
    Image image = make_image(16, 8, 1, [](int i, int j, int) { return i + 100 * j; });
    MipMap map = texture::build_mipmap(image);
    Vec2 big{0.5, 0}, uv{(3 + 0.9) / 16, 1 - (5 + 0.2) / 8};   // inside texel (3, 5)
    float out;
    texture::sample(map, uv, big, big, with_filter(MipFilter::Nearest), &out);
    EXPECT_EQ(out, 503);
    texture::sample(map, {(3 + 0.5) / 16, 1 - (5 + 0.5) / 8}, big, big, with_filter(MipFilter::Bilinear), &out);
    EXPECT_EQ(out, 503);
}

TEST(TextureLod, WrapModesApplyAtCoarseLevels) {
    MipMap map = texture::build_mipmap(make_image(64, 32, 1, [](int i, int j, int) { return std::sin(0.3 * i + 0.11 * j * j); }));
    const int level = 2;   // 16 x 8
    const Image& l = map.levels[level];
    unsigned seed = 11;
    for (int n = 0; n < 50; ++n) {
        double u = lcg(seed), v = (std::floor(8 * lcg(seed)) + 0.5) / 8;   // on a row centre
        float a, b;
        // Repeat: whole periods apart are the same point.
        texture::sample_level(map, level, {u, v}, Wrap::Repeat, Wrap::Repeat, &a);
        texture::sample_level(map, level, {u + 3, v - 2}, Wrap::Repeat, Wrap::Repeat, &b);
        EXPECT_NEAR(a, b, 1e-5);
        // Mirror: reflected about u = 0 and about u = 1.
        texture::sample_level(map, level, {u, v}, Wrap::Mirror, Wrap::Mirror, &a);
        texture::sample_level(map, level, {-u, v}, Wrap::Mirror, Wrap::Mirror, &b);
        EXPECT_NEAR(a, b, 1e-5);
        texture::sample_level(map, level, {2 - u, v}, Wrap::Mirror, Wrap::Mirror, &b);
        EXPECT_NEAR(a, b, 1e-5);
    }
    // Clamp: left of the first texel centre is the first column's value.
    int row = 3;
    double v = 1 - (row + 0.5) / l.height;
    for (double u : {0.5 / l.width, 0.0, -0.3, -7.0}) {
        float out;
        texture::sample_level(map, level, {u, v}, Wrap::Clamp, Wrap::Clamp, &out);
        EXPECT_FLOAT_EQ(out, l.at(0, row, 0)) << u;
    }
    // Repeat at the seam blends the last column into the first.
    float seam;
    texture::sample_level(map, level, {0, v}, Wrap::Repeat, Wrap::Repeat, &seam);
    EXPECT_NEAR(seam, 0.5 * (l.at(0, row, 0) + l.at(l.width - 1, row, 0)), 1e-6);
}
