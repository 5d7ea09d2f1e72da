// crop: the rectangle's pixels, every channel, in place order.
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

using namespace meshtex;

TEST(Crop, CopiesTheRectangle) {
    Image image(5, 4, 2);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x)
            for (int c = 0; c < 2; ++c) image.at(x, y, c) = float(100 * y + 10 * x + c);
    const Image part = imageops::crop(image, 1, 2, 3, 2);
    ASSERT_EQ(part.width, 3);
    ASSERT_EQ(part.height, 2);
    ASSERT_EQ(part.channels, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 2; ++c) EXPECT_EQ(part.at(x, y, c), float(100 * (y + 2) + 10 * (x + 1) + c));
}
