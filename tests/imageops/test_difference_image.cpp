// The difference image: |a - b| * scale, clamped to [0, 1].
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

using namespace meshtex;

TEST(ImageopsDifferenceImage, ScalesAndClampsTheDifference) {
    Image a(7, 5, 3);
    for (size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = float(i % 11) / 11;
    Image b = a;
    b.at(4, 2, 1) += 0.25f;
    b.at(1, 1, 0) += 0.75f;
    Image picture = imageops::difference_image(a, b, 2);
    EXPECT_FLOAT_EQ(picture.at(4, 2, 1), 0.5f);
    EXPECT_EQ(picture.at(1, 1, 0), 1.0f);
    EXPECT_EQ(picture.at(0, 0, 0), 0.0f);
}
