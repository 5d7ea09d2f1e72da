// The built-in solid textures and the box filters they use: formulas
// recomputed by hand, filters against numerical box averages, the checker's
// parity and the wood's ring radius.
#include <meshtex/solid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace meshtex;
using namespace meshtex::texture;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec3> random_points(size_t n, double lo, double hi, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Vec3> points(n);
    for (Vec3& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
}

// The mean of f over [a - w/2, a + w/2] by the midpoint rule.
template <class F>
double box_average(F f, double a, double w, int n = 20000) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += f(a - w / 2 + w * (i + 0.5) / n);
    return sum / n;
}

}  // namespace

TEST(SolidFilters, StripesArePerlinsSineProfile) {
    EXPECT_DOUBLE_EQ(stripes(0.5), 1.0);
    EXPECT_DOUBLE_EQ(stripes(-0.5), 0.0);
    EXPECT_DOUBLE_EQ(stripes(0), 0.5);
    EXPECT_DOUBLE_EQ(stripes(2.5), 1.0);   // period 2
    for (double s : {-3.7, -0.1, 0.3, 1.9, 12.25}) EXPECT_EQ(stripes(s), 0.5 + 0.5 * std::sin(kPi * s));
}

TEST(SolidFilters, BoxFiltersEqualNumericalAverages) {
    for (double a : {-2.3, 0.1, 0.45, 0.97, 5.5})
        for (double w : {0.05, 0.3, 0.999, 1.7}) {
            EXPECT_NEAR(filtered_sin(a, w), box_average([](double t) { return std::sin(t); }, a, w), 1e-7);
            EXPECT_NEAR(filtered_cos(a, w), box_average([](double t) { return std::cos(t); }, a, w), 1e-7);
            EXPECT_NEAR(filtered_frac(a, w), box_average([](double t) { return t - std::floor(t); }, a, w), 1e-4)
                << a << " " << w;
            EXPECT_NEAR(stripes(a, w), box_average([](double s) { return stripes(s); }, a, w), 1e-7);
        }
    // Width 0 is the plain profile.
    EXPECT_EQ(filtered_frac(3.25, 0), 0.25);
    EXPECT_EQ(filtered_sin(0.7, 0), std::sin(0.7));
    // A whole period averages to the mean, and beyond it the stripes stay grey.
    EXPECT_NEAR(filtered_frac(0.3, 1), 0.5, 1e-15);
    EXPECT_NEAR(filtered_frac(0.3, 3), 0.5, 1e-15);
    EXPECT_NEAR(stripes(0.5, 2), 0.5, 1e-15);
    EXPECT_EQ(stripes(0.5, 7.3), 0.5);
}

TEST(SolidTextures, MarbleIsStripesOfDistortedX) {
    const MarbleOptions o{1.5, 3, 2.5, 5};
    for (Vec3 p : random_points(300, -5, 5, 1)) {
        double t = turbulence(p * 2.5, {5, 2, 0.5});
        ASSERT_DOUBLE_EQ(marble(p, o), stripes(1.5 * p.x + 3 * t));
        ASSERT_DOUBLE_EQ(marble(p), 0.5 + 0.5 * std::sin(kPi * (p.x + 4 * turbulence(p * 2, {6, 2, 0.5}))));
        // With a footprint: the turbulence clamped at footprint * scale and the
        // stripes filtered over the argument's width.
        const double w = 0.01;
        double tc = turbulence(p * 2.5, {5, 2, 0.5}, w * 2.5);
        double width = 1.5 * w + 3 * turbulence_width({5, 2, 0.5}, w * 2.5);
        ASSERT_DOUBLE_EQ(marble(p, o, w), stripes(1.5 * p.x + 3 * tc, width));
    }
}

TEST(SolidTextures, MarbleFadesToGreyWithALargeFootprint) {
    // Every octave is clamped away, but the spread they had still blurs the
    // stripes by more than a period: grey, not clean unturbulent stripes.
    for (Vec3 p : random_points(50, -5, 5, 2)) EXPECT_EQ(marble(p, {}, 0.5), 0.5);
    // A small footprint changes the value only a little.
    for (Vec3 p : random_points(50, -5, 5, 3)) EXPECT_NEAR(marble(p, {}, 1e-4), marble(p), 0.01);
}

TEST(SolidTextures, GraniteIsHalfATurbulenceAtFourTimesTheFrequency) {
    for (Vec3 p : random_points(300, -5, 5, 3)) {
        double sum = 0;
        for (int i = 0; i < 6; ++i) {
            double f = std::ldexp(1, i);
            double u = 0.5 + 0.5 * perlin_noise(p * (4 * f) + octave_offset(i));   // unsigned noise
            sum += std::abs(0.5 - u) / f;
        }
        ASSERT_NEAR(granite(p), sum, 1e-14);
        ASSERT_DOUBLE_EQ(granite(p, {2, 3}, 0.01), 0.5 * turbulence(p * 8, {3, 2, 0.5}, 0.08));
    }
}

TEST(SolidTextures, CheckerParityAtKnownPoints) {
    EXPECT_EQ(checker({0.5, 0.5, 0.5}), 1.0);
    EXPECT_EQ(checker({1.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(checker({-0.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(checker({-0.5, -0.5, 0.5}), 1.0);
    EXPECT_EQ(checker({-0.5, -0.5, -0.5}), 0.0);
    EXPECT_EQ(checker({7.2, -3.1, 0.9}), 0.0);    // 7 - 4 + 0 = 3: odd
    EXPECT_EQ(checker({7.2, -2.1, 0.9}), 1.0);    // 7 - 3 + 0 = 4: even
    EXPECT_EQ(checker({1.5, 0.5, 0.5}, {2}), 1.0);   // cells of side 2
    EXPECT_EQ(checker({2.5, 0.5, 0.5}, {2}), 0.0);
}

TEST(SolidTextures, CheckerIsBoxFilteredExactly) {
    // A cube of side 0.2 centred at x = 0.05 is 3/4 in cell 0 (+1), 1/4 in
    // cell -1 (-1): mean wave 0.5, value 0.5 + 0.5 * 0.5.
    EXPECT_NEAR(checker({0.05, 0.5, 0.5}, {}, 0.2), 0.75, 1e-14);
    // Straddling an edge in two axes: 0.5 * 0.5.
    EXPECT_NEAR(checker({0.05, 0.05, 0.5}, {}, 0.2), 0.625, 1e-14);
    // Well inside a cell the footprint changes nothing; over two cells it is grey.
    EXPECT_EQ(checker({0.5, 0.5, 0.5}, {}, 0.3), 1.0);
    EXPECT_NEAR(checker({0.3, 0.8, 0.1}, {}, 2), 0.5, 1e-14);
}

TEST(SolidTextures, WoodRingEdgesLieAtMultiplesOfTheRingSpacing) {
    const WoodOptions plain{8, 0, 2, 1};   // no distortion: rings of radius k / 8
    for (int k = 1; k <= 5; ++k) {
        double r = k / 8.0;
        for (double angle : {0.0, 1.0, 2.5, 4.0}) {
            double c = std::cos(angle), s = std::sin(angle);
            EXPECT_GT(wood({(r - 1e-6) * c, (r - 1e-6) * s, 0.3}, plain), 0.999);
            EXPECT_LT(wood({(r + 1e-6) * c, (r + 1e-6) * s, -2.0}, plain), 0.001);
            EXPECT_NEAR(wood({(r + 1 / 16.0) * c, (r + 1 / 16.0) * s, 1.7}, plain), 0.5, 1e-12);
        }
    }
    // The default distorts the rings with noise: frac(8 r + 0.5 noise(2 p)).
    for (Vec3 p : random_points(200, -2, 2, 4)) {
        double v = 8 * std::sqrt(p.x * p.x + p.y * p.y) + 0.5 * perlin_noise(p * 2);
        ASSERT_DOUBLE_EQ(wood(p), v - std::floor(v));
    }
    // Filtered over many rings the sawtooth averages to 1/2.
    EXPECT_NEAR(wood({0.6, 0.2, 0.1}, plain, 0.5), 0.5, 1e-12);
}
