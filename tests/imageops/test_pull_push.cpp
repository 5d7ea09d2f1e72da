// Pull-push hole filling: a single value spreads everywhere, filled texels
// keep theirs, and the fill stays within their range.
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

using namespace meshtex;

TEST(ImageopsPullPush, SpreadsTheOnlyValue) {
    Image image(37, 21, 2);
    std::vector<uint8_t> filled(37 * 21, 0);
    image.at(5, 7, 0) = 0.25f, image.at(5, 7, 1) = 3.0f, filled[7 * 37 + 5] = 1;
    imageops::pull_push(image, filled);
    for (size_t t = 0; t < filled.size(); ++t) {
        ASSERT_FLOAT_EQ(image.pixels[2 * t], 0.25f);
        ASSERT_FLOAT_EQ(image.pixels[2 * t + 1], 3.0f);
    }
}

TEST(ImageopsPullPush, KeepsFilledTexelsAndStaysWithinTheirRange) {
    Image image(16, 16, 1);
    std::vector<uint8_t> filled(256, 0);
    for (int x = 0; x < 16; ++x) image.at(x, 0, 0) = float(x) / 15, filled[size_t(x)] = 1;
    imageops::pull_push(image, filled);
    for (int x = 0; x < 16; ++x) EXPECT_EQ(image.at(x, 0, 0), float(x) / 15);
    for (float v : image.pixels) EXPECT_TRUE(v >= 0 && v <= 1);
    EXPECT_LT(image.at(1, 1, 0), image.at(14, 1, 0));   // near the filled row its gradient carries on
    EXPECT_NEAR(image.at(8, 15, 0), 0.5, 0.05);         // far from it, the mean
}
