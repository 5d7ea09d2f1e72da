// The sRGB transfer functions against IEC 61966-2-1, their 8-bit round
// trip, and the image encoding built on them.
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace meshtex;

TEST(ImageopsSrgb, TransferFunctionsMatchTheStandard) {
    EXPECT_NEAR(imageops::srgb_to_linear(0.5f), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-7);
    EXPECT_NEAR(imageops::srgb_to_linear(0.04f), 0.04 / 12.92, 1e-9);
    EXPECT_NEAR(imageops::linear_to_srgb(0.5f), 0.7353569, 1e-6);
    EXPECT_FLOAT_EQ(imageops::srgb_to_linear(1.0f), 1.0f);
    for (int v = 0; v < 256; ++v)
        EXPECT_EQ(std::lround(imageops::linear_to_srgb(imageops::srgb_to_linear(v / 255.0f)) * 255), v) << v;
}

TEST(ImageopsSrgb, EncodeSrgbClampsAndEncodesEveryChannel) {
    Image linear(3, 2, 2);
    for (size_t i = 0; i < linear.pixels.size(); ++i) linear.pixels[i] = float(i) / 4 - 0.5f;
    const Image encoded = imageops::encode_srgb(linear);
    ASSERT_EQ(encoded.width, 3);
    ASSERT_EQ(encoded.height, 2);
    ASSERT_EQ(encoded.channels, 2);
    for (size_t i = 0; i < linear.pixels.size(); ++i)
        EXPECT_EQ(encoded.pixels[i], imageops::linear_to_srgb(linear.pixels[i])) << i;
    EXPECT_EQ(encoded.pixels[0], 0.0f);
    EXPECT_EQ(encoded.pixels.back(), 1.0f);
}
