// Mip pyramids: level sizes, mean preservation on even and odd sizes, the
// 3-tap weights of odd sizes, linear-light averaging of sRGB input,
// constants, periodicity, thread-count independence.
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace meshtex;
using texture::MipMap;
using texture::MipOptions;

namespace {

template <class F>
Image make_image(int w, int h, int channels, F f) {
    Image image(w, h, channels);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < channels; ++c) image.at(i, j, c) = float(f(i, j, c));
    return image;
}

double mean(const Image& image, int channel) {
    double sum = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) sum += image.at(i, j, channel);
    return sum / (double(image.width) * image.height);
}

// The sRGB encoding of IEC 61966-2-1, written out here so the test does not
// lean on the library's own.
double encode_srgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

}  // namespace

TEST(TextureMipmap, LevelSizesHalveWithFloorDownToOne) {
    std::vector<std::pair<int, int>> expected_256 = {{256, 256}, {128, 128}, {64, 64}, {32, 32}, {16, 16},
                                                     {8, 8},     {4, 4},     {2, 2},   {1, 1}};
    std::vector<std::pair<int, int>> expected_300x17 = {{300, 17}, {150, 8}, {75, 4}, {37, 2}, {18, 1},
                                                        {9, 1},    {4, 1},   {2, 1},  {1, 1}};
    std::vector<std::pair<int, int>> expected_7x5 = {{7, 5}, {3, 2}, {1, 1}};
    std::vector<std::pair<int, int>> expected_1x1 = {{1, 1}};
    for (const auto& expected : {expected_256, expected_300x17, expected_7x5, expected_1x1}) {
        auto [w, h] = expected[0];
        MipMap map = texture::build_mipmap(Image(w, h, 1));
        EXPECT_EQ(texture::mip_level_count(w, h), int(expected.size()));
        ASSERT_EQ(map.level_count(), int(expected.size())) << w << "x" << h;
        for (size_t k = 0; k < expected.size(); ++k) {
            EXPECT_EQ(map.levels[k].width, expected[k].first) << w << "x" << h << " level " << k;
            EXPECT_EQ(map.levels[k].height, expected[k].second) << w << "x" << h << " level " << k;
            EXPECT_EQ(map.levels[k].channels, 1);
        }
    }
}

TEST(TextureMipmap, EveryLevelKeepsTheMeanOfLevelZero) {
    // Powers of two, odd, prime and one-texel-wide sizes.
    for (auto [w, h] : std::vector<std::pair<int, int>>{{64, 32}, {7, 5}, {13, 1}, {1, 9}, {6, 10}, {21, 12}, {97, 61}}) {
        Image image = make_image(w, h, 2, [](int i, int j, int c) {
            return c == 0 ? std::sin(0.7 * i + 1.3 * j) + 0.2 * i : std::cos(0.37 * i * j) * (j + 1);
        });
        MipMap map = texture::build_mipmap(image);
        for (int c = 0; c < 2; ++c) {
            double m0 = mean(image, c);
            for (int k = 1; k < map.level_count(); ++k)
                EXPECT_NEAR(mean(map.levels[k], c), m0, 1e-6 * (1 + std::abs(m0)))
                    << w << "x" << h << " level " << k << " channel " << c;
        }
    }
}

TEST(TextureMipmap, OddSizesUseTheAreaAverage) {
    // 5 -> 2: output 0 covers input [0, 2.5), output 1 covers [2.5, 5), so the
    // weights are (1, 1, 0.5) / 2.5 and (0.5, 1, 1) / 2.5.
    Image row = make_image(5, 1, 1, [](int i, int, int) { return std::vector<double>{1, 10, 100, 1000, 10000}[i]; });
    MipMap map = texture::build_mipmap(row);
    ASSERT_EQ(map.levels[1].width, 2);
    EXPECT_NEAR(map.levels[1].at(0, 0, 0), 0.4 * 1 + 0.4 * 10 + 0.2 * 100, 1e-4);
    EXPECT_NEAR(map.levels[1].at(1, 0, 0), 0.2 * 100 + 0.4 * 1000 + 0.4 * 10000, 1e-3);
    // 3 x 3 -> 1 x 1 is the plain mean of all nine texels.
    Image square = make_image(3, 3, 1, [](int i, int j, int) { return i * i + 3 * j; });
    EXPECT_NEAR(texture::build_mipmap(square).levels[1].at(0, 0, 0), (0 + 1 + 4) / 3.0 + 3.0, 1e-6);
}

TEST(TextureMipmap, SrgbCheckerboardAveragesInLinearLight) {
    // Black and white (0 and 255) RGB checker with a constant encoded alpha
    // of 0.5 and a data channel: the colour mean is linear 0.5, which encodes
    // to about 188 / 255, not the 127.5 of averaging encoded values; alpha
    // and data are never decoded.
    Image checker = make_image(8, 8, 5, [](int i, int j, int c) {
        if (c == 3) return 0.5;
        if (c == 4) return (i + j) % 2 ? 0.25 : 0.75;
        return (i + j) % 2 ? 1.0 : 0.0;
    });
    MipOptions options;
    options.srgb = true;
    MipMap map = texture::build_mipmap(checker, options);
    const Image& level1 = map.levels[1];
    for (int j = 0; j < level1.height; ++j)
        for (int i = 0; i < level1.width; ++i) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(level1.at(i, j, c), 0.5, 1e-6);
                EXPECT_NEAR(encode_srgb(level1.at(i, j, c)) * 255, 187.5, 0.1);
            }
            EXPECT_FLOAT_EQ(level1.at(i, j, 3), 0.5f);
            EXPECT_FLOAT_EQ(level1.at(i, j, 4), 0.5f);
        }
    // Without the sRGB flag the same values average as data.
    MipMap data = texture::build_mipmap(make_image(2, 2, 1, [](int i, int j, int) { return (i + j) % 2 ? 0.8 : 0.2; }));
    EXPECT_FLOAT_EQ(data.levels[1].at(0, 0, 0), 0.5f);
    // Level 0 is decoded too: 128 / 255 is linear 0.2158605.
    Image grey = make_image(1, 1, 3, [](int, int, int) { return 128 / 255.0; });
    EXPECT_NEAR(texture::build_mipmap(grey, options).levels[0].at(0, 0, 1), 0.2158605, 1e-6);
}

TEST(TextureMipmap, ConstantImagesStayConstantAtEveryLevel) {
    Image image = make_image(37, 23, 3, [](int, int, int c) { return std::vector<double>{0.3, 0.7, -2}[c]; });
    MipMap map = texture::build_mipmap(image);
    for (const Image& level : map.levels)
        for (int j = 0; j < level.height; ++j)
            for (int i = 0; i < level.width; ++i)
                for (int c = 0; c < 3; ++c) ASSERT_EQ(level.at(i, j, c), image.at(0, 0, c));
}

TEST(TextureMipmap, TiledImagesStayTiled) {
    // Two copies of a 16 x 16 tile side by side: every level down to width 2
    // holds two identical halves, so the map still tiles with period 1/2.
    Image image = make_image(32, 16, 1, [](int i, int j, int) { return std::sin(1.0 + 3 * (i % 16) + 7 * j); });
    MipMap map = texture::build_mipmap(image);
    for (const Image& level : map.levels) {
        if (level.width < 2) break;
        int half = level.width / 2;
        for (int j = 0; j < level.height; ++j)
            for (int i = 0; i < half; ++i) ASSERT_EQ(level.at(i, j, 0), level.at(i + half, j, 0)) << level.width;
    }
}

TEST(TextureMipmap, ResultDoesNotDependOnTheThreadCount) {
    Image image = make_image(301, 203, 3, [](int i, int j, int c) { return std::sin(0.1 * i * (c + 1) + 0.03 * j * j); });
    set_thread_count(1);
    MipMap one = texture::build_mipmap(image, {true, -1});
    set_thread_count(2);
    MipMap two = texture::build_mipmap(image, {true, -1});
    set_thread_count(0);
    ASSERT_EQ(one.level_count(), two.level_count());
    for (int k = 0; k < one.level_count(); ++k) EXPECT_TRUE(one.levels[k].pixels == two.levels[k].pixels) << k;
}
