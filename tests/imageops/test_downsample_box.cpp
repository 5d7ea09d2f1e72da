// The box-filter downsample gives each texel the mean of its block; factor 1
// is the identity. (Its use as the supersampling resolve is tested in
// tests/raster/test_screen_supersampling.cpp.)
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

using namespace meshtex;

TEST(ImageopsDownsampleBox, AveragesEachBlock) {
    Image image(4, 2, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) image.at(x, y, 0) = float(x + 4 * y), image.at(x, y, 1) = 1;
    Image out = imageops::downsample_box(image, 2);
    ASSERT_EQ(out.width, 2);
    ASSERT_EQ(out.height, 1);
    EXPECT_EQ(out.at(0, 0, 0), (0 + 1 + 4 + 5) / 4.0f);
    EXPECT_EQ(out.at(1, 0, 0), (2 + 3 + 6 + 7) / 4.0f);
    EXPECT_EQ(out.at(1, 0, 1), 1.0f);
    Image same = imageops::downsample_box(image, 1);
    EXPECT_EQ(same.pixels, image.pixels);
}
