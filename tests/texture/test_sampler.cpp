// Samplers: texel centres, exactness on ramps and quadratics, wrap modes
// against hand-computed values, degenerate images.
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace meshtex;
using texture::Filter;
using texture::Sampler;
using texture::Wrap;

namespace {

constexpr Filter kFilters[] = {Filter::Nearest, Filter::Bilinear, Filter::Bicubic};
constexpr Wrap kWraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror};

// An image whose texel (i, j) holds f(i, j) in channel 1 and -f in channel 0.
template <class F>
Image make_image(int w, int h, F f) {
    Image image(w, h, 2);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            image.at(i, j, 1) = float(f(i, j));
            image.at(i, j, 0) = float(-f(i, j));
        }
    return image;
}

Vec2 centre(int i, int j, int w, int h) { return {(i + 0.5) / w, 1 - (j + 0.5) / h}; }

// Continuous texel coordinates to UV (the inverse of the sampler's mapping).
Vec2 uv_at(double x, double y, int w, int h) { return {(x + 0.5) / w, 1 - (y + 0.5) / h}; }

}  // namespace

TEST(TextureSampler, TexelCentresReturnTexelValuesExactly) {
    // 5 x 3: centres like 0.1 or 1/6 are not exact in binary.
    Image image = make_image(5, 3, [](int i, int j) { return std::sin(1.0 + 3 * i + 7 * j); });
    for (Filter filter : kFilters)
        for (Wrap wrap : kWraps)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 5; ++i)
                    for (int c = 0; c < 2; ++c)
                        ASSERT_EQ(texture::sample(image, centre(i, j, 5, 3), c, {filter, wrap}), image.at(i, j, c))
                            << "filter " << int(filter) << " wrap " << int(wrap) << " texel " << i << "," << j;
}

TEST(TextureSampler, BilinearIsExactOnALinearRamp) {
    auto ramp = [](double x, double y) { return 0.25 + 0.5 * x - 0.75 * y; };
    Image image = make_image(8, 6, ramp);
    Sampler sampler{Filter::Bilinear, Wrap::Clamp};
    for (double y = 0; y <= 5; y += 0.37)
        for (double x = 0; x <= 7; x += 0.29)
            EXPECT_NEAR(texture::sample(image, uv_at(x, y, 8, 6), 1, sampler), ramp(x, y), 1e-6)
                << x << "," << y;   // float texels: 1e-6 is their rounding, not the filter's error
}

TEST(TextureSampler, BilinearIsLinearAcrossTheRepeatSeam) {
    // A sawtooth of period 4 texels: texel i holds i, and beyond the last
    // texel the next is texel 0 again, so between x = 3 and x = 4 the sampler
    // blends 3 into 0.
    Image image = make_image(4, 1, [](int i, int) { return i; });
    Sampler sampler{Filter::Bilinear, Wrap::Repeat};
    for (double t : {0.0, 0.25, 0.5, 0.8}) {
        double expected = 3 * (1 - t);
        EXPECT_NEAR(texture::sample(image, uv_at(3 + t, 0, 4, 1), 1, sampler), expected, 1e-12) << t;
        EXPECT_NEAR(texture::sample(image, uv_at(-1 + t, 0, 4, 1), 1, sampler), expected, 1e-12) << t;
    }
}

TEST(TextureSampler, BicubicReproducesQuadratics) {
    auto quadratic = [](double x, double y) { return 0.5 + 0.1 * x - 0.2 * y + 0.03 * x * x - 0.02 * x * y + 0.04 * y * y; };
    Image image = make_image(12, 10, quadratic);
    Sampler sampler{Filter::Bicubic, Wrap::Clamp};
    // At least one texel from the border, where all 16 taps are real texels.
    double worst = 0;
    for (double y = 1; y <= 8; y += 0.31)
        for (double x = 1; x <= 10; x += 0.23)
            worst = std::max(worst, std::abs(texture::sample(image, uv_at(x, y, 12, 10), 1, sampler) - quadratic(x, y)));
    EXPECT_LT(worst, 1e-5);
    // A cubic is not reproduced (except halfway, where Catmull-Rom is cubic
    // Lagrange interpolation): the test above could fail.
    auto cubic = [](double x, double) { return 0.1 * x * x * x; };
    Image cubic_image = make_image(12, 1, cubic);
    double error = std::abs(texture::sample(cubic_image, uv_at(5.25, 0, 12, 1), 1, sampler) - cubic(5.25, 0));
    EXPECT_GT(error, 1e-3);
}

TEST(TextureSampler, WrapModesAtQuarterOutside) {
    // Texels 10, 20, 30, 40 in one row; 4 texels wide.
    Image image = make_image(4, 1, [](int i, int) { return 10.0 * (i + 1); });
    auto at = [&](double u, Filter filter, Wrap wrap) { return texture::sample(image, {u, 0.5}, 1, {filter, wrap}); };
    // Nearest: u = -0.25 is texel -1, u = 1.25 texel 5.
    EXPECT_EQ(at(-0.25, Filter::Nearest, Wrap::Repeat), 40);
    EXPECT_EQ(at(-0.25, Filter::Nearest, Wrap::Clamp), 10);
    EXPECT_EQ(at(-0.25, Filter::Nearest, Wrap::Mirror), 10);
    EXPECT_EQ(at(1.25, Filter::Nearest, Wrap::Repeat), 20);
    EXPECT_EQ(at(1.25, Filter::Nearest, Wrap::Clamp), 40);
    EXPECT_EQ(at(1.25, Filter::Nearest, Wrap::Mirror), 30);
    // Bilinear: u = -0.25 is x = -1.5, halfway between texels -2 and -1;
    // u = 1.25 is x = 4.5, between texels 4 and 5.
    EXPECT_EQ(at(-0.25, Filter::Bilinear, Wrap::Repeat), 35);   // texels 2, 3
    EXPECT_EQ(at(-0.25, Filter::Bilinear, Wrap::Clamp), 10);    // 0, 0
    EXPECT_EQ(at(-0.25, Filter::Bilinear, Wrap::Mirror), 15);   // 1, 0
    EXPECT_EQ(at(1.25, Filter::Bilinear, Wrap::Repeat), 15);    // 0, 1
    EXPECT_EQ(at(1.25, Filter::Bilinear, Wrap::Clamp), 40);     // 3, 3
    EXPECT_EQ(at(1.25, Filter::Bilinear, Wrap::Mirror), 35);    // 3, 2
    // Bicubic halfway: weights -1/16, 9/16, 9/16, -1/16 on texels -3..0 at
    // u = -0.25 and 3..6 at u = 1.25.
    EXPECT_DOUBLE_EQ(at(-0.25, Filter::Bicubic, Wrap::Repeat), (-20 + 9 * 30 + 9 * 40 - 10) / 16.0);
    EXPECT_DOUBLE_EQ(at(-0.25, Filter::Bicubic, Wrap::Clamp), 10);
    EXPECT_DOUBLE_EQ(at(-0.25, Filter::Bicubic, Wrap::Mirror), (-30 + 9 * 20 + 9 * 10 - 10) / 16.0);
    EXPECT_DOUBLE_EQ(at(1.25, Filter::Bicubic, Wrap::Repeat), (-40 + 9 * 10 + 9 * 20 - 30) / 16.0);
    EXPECT_DOUBLE_EQ(at(1.25, Filter::Bicubic, Wrap::Clamp), 40);
    EXPECT_DOUBLE_EQ(at(1.25, Filter::Bicubic, Wrap::Mirror), (-40 + 9 * 40 + 9 * 30 - 20) / 16.0);
}

TEST(TextureSampler, WrapIndex) {
    EXPECT_EQ(texture::wrap_index(-1, 4, Wrap::Repeat), 3);
    EXPECT_EQ(texture::wrap_index(9, 4, Wrap::Repeat), 1);
    EXPECT_EQ(texture::wrap_index(-5, 4, Wrap::Clamp), 0);
    EXPECT_EQ(texture::wrap_index(4, 4, Wrap::Mirror), 3);
    EXPECT_EQ(texture::wrap_index(8, 4, Wrap::Mirror), 0);
    EXPECT_EQ(texture::wrap_index(-6, 4, Wrap::Mirror), 2);
    EXPECT_EQ(texture::wrap_index(-9, 4, Wrap::Mirror), 0);
    // Huge indices stay in range instead of overflowing an int.
    for (Wrap wrap : kWraps) {
        int i = texture::wrap_index(1e300, 7, wrap);
        EXPECT_TRUE(i >= 0 && i < 7) << int(wrap);
        i = texture::wrap_index(-1e19, 7, wrap);
        EXPECT_TRUE(i >= 0 && i < 7) << int(wrap);
    }
}

TEST(TextureSampler, OneTexelImageIsConstant) {
    Image image(1, 1, 1);
    image.at(0, 0, 0) = 0.625f;
    for (Filter filter : kFilters)
        for (Wrap wrap : kWraps)
            for (Vec2 uv : {Vec2{0.5, 0.5}, Vec2{0, 0}, Vec2{-0.25, 1.25}, Vec2{3.7, -2.1}})
                EXPECT_DOUBLE_EQ(texture::sample(image, uv, 0, {filter, wrap}), 0.625)
                    << int(filter) << " " << int(wrap) << " " << uv.x << "," << uv.y;
}

TEST(TextureSampler, VIsCountedFromTheBottom) {
    // Row 0 (top) holds 1, row 1 holds 2: v near 1 is the top row.
    Image image = make_image(1, 2, [](int, int j) { return j + 1; });
    EXPECT_EQ(texture::sample(image, {0.5, 0.9}, 1, {Filter::Nearest, Wrap::Clamp}), 1);
    EXPECT_EQ(texture::sample(image, {0.5, 0.1}, 1, {Filter::Nearest, Wrap::Clamp}), 2);
}
