// Gutter padding by dilation grows exactly the asked number of rings, and
// gives the serial definition's values for any thread count.
#include <meshtex/imageops.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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

namespace {

// The definition, one pass at a time over the whole image: every empty
// texel with a filled 8-neighbour takes their mean, from the previous pass.
void serial_dilate(Image& image, std::vector<uint8_t>& filled, int texels) {
    const int w = image.width, h = image.height, c = image.channels;
    for (int pass = 0; pass < texels; ++pass) {
        Image next = image;
        std::vector<uint8_t> grown = filled;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (filled[size_t(y * w + x)]) continue;
                int count = 0;
                std::vector<float> sum(size_t(c), 0.0f);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int nx = x + dx, ny = y + dy;
                        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                        if (!filled[size_t(ny * w + nx)]) continue;
                        ++count;
                        for (int k = 0; k < c; ++k) sum[size_t(k)] += image.at(nx, ny, k);
                    }
                if (count == 0) continue;
                grown[size_t(y * w + x)] = 1;
                for (int k = 0; k < c; ++k) next.at(x, y, k) = sum[size_t(k)] / float(count);
            }
        image = next;
        filled = grown;
    }
}

// Random islands of random colours on a 90 x 150 image (10 bands of rows).
void islands(Image& image, std::vector<uint8_t>& filled) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> x(0, image.width - 1), y(0, image.height - 1), r(0, 6);
    std::uniform_real_distribution<float> value(-1, 1);
    for (int island = 0; island < 40; ++island) {
        const int cx = x(rng), cy = y(rng), radius = r(rng);
        for (int j = std::max(0, cy - radius); j <= std::min(image.height - 1, cy + radius); ++j)
            for (int i = std::max(0, cx - radius); i <= std::min(image.width - 1, cx + radius); ++i) {
                filled[size_t(j * image.width + i)] = 1;
                for (int k = 0; k < image.channels; ++k) image.at(i, j, k) = value(rng);
            }
    }
}

}  // namespace

// Passes run over bands of rows in parallel; each pass still reads the
// previous one only, so 1, 2 and 3 threads give the serial definition's
// values exactly.
TEST(ImageopsDilate, BandsGiveTheSerialPassesForAnyThreadCount) {
    Image start(90, 150, 3);
    std::vector<uint8_t> start_filled(90 * 150, 0);
    islands(start, start_filled);
    Image expected = start;
    std::vector<uint8_t> expected_filled = start_filled;
    serial_dilate(expected, expected_filled, 7);
    for (int threads : {1, 2, 3}) {
        Image image = start;
        std::vector<uint8_t> filled = start_filled;
        set_thread_count(threads);
        imageops::dilate(image, filled, 7);
        set_thread_count(0);
        EXPECT_EQ(filled, expected_filled) << threads;
        EXPECT_EQ(image.pixels, expected.pixels) << threads;
    }
}
