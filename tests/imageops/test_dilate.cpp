// Gutter padding by dilation grows exactly the asked number of rings.
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace meshtex;

TEST(ImageopsDilate, GrowsExactlyTheAskedRings) {
    Image image(20, 20, 1);
    std::vector<uint8_t> filled(400, 0);
    for (int y = 8; y < 12; ++y)
        for (int x = 8; x < 12; ++x) {
            image.at(x, y, 0) = 1.0f;
            filled[size_t(y * 20 + x)] = 1;
        }
    imageops::dilate(image, filled, 3);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            int ring = std::max({8 - x, x - 11, 8 - y, y - 11, 0});   // Chebyshev distance to the island
            EXPECT_EQ(bool(filled[size_t(y * 20 + x)]), ring <= 3) << x << "," << y;
            EXPECT_EQ(image.at(x, y, 0), ring <= 3 ? 1.0f : 0.0f);
        }
}
