// Height map to normal map against exact normals: plane waves per filter
// within the errors measured in docs/normal-maps.md, a
// spherical cap, ramps exact to the borders, the flat map, orientation,
// resolution independence, encoding and bad input.
#include <meshtex/normalmap.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace meshtex;
using normalmap::Filter;
using normalmap::ImageOptions;

namespace {

constexpr double kPi = std::numbers::pi;

double degrees_between(Vec3 a, Vec3 b) {
    return std::atan2(length(cross(a, b)), dot(a, b)) * 180 / kPi;
}

// A height field in world units over texel centres at X = column, Y = -row
// (y up), with its exact normal (-dh/dX, -dh/dY, 1) normalised.
struct Field {
    std::function<double(double, double)> height;
    std::function<Vec3(double, double)> normal;
};

struct Errors {
    double mean = 0, max = 0;
};

// Bakes `field` into a W x W map (heights stored as data in [0, 1] over
// [low, low + range] world units, optionally quantised to 16 bits) and
// measures the angle to the exact normals at least `border` texels from the
// edges, where `inside(X, Y)` holds.
Errors bake_errors(const Field& field, int w, double low, double range, ImageOptions options, int border,
                   bool sixteen_bit_input = false, const std::function<bool(double, double)>& inside = {}) {
    Image height(w, w, 1);
    for (int j = 0; j < w; ++j)
        for (int i = 0; i < w; ++i) {
            double data = (field.height(i, -j) - low) / range;
            if (sixteen_bit_input) data = std::round(data * 65535) / 65535;
            height.at(i, j, 0) = float(data);
        }
    options.height_range = range;
    options.bits = 32;
    Image map = normalmap::normal_map_from_height(height, options, "height.exr");
    Errors e;
    size_t count = 0;
    for (int j = border; j < w - border; ++j)
        for (int i = border; i < w - border; ++i) {
            if (inside && !inside(i, -j)) continue;
            double angle = degrees_between(normalmap::decode_normal(map, i, j), field.normal(i, -j));
            e.mean += angle;
            e.max = std::max(e.max, angle);
            ++count;
        }
    e.mean /= double(count);
    return e;
}

// h = A sin(k (cos t X + sin t Y) + phase) with maximum slope A k = 1. The
// phase keeps texel centres off the wave's zeros, which at a wavelength of 6
// texels would sample only the six phases a multiple of 60 degrees.
Field plane_wave(double wavelength, double degrees, double phase = 0.5) {
    double k = 2 * kPi / wavelength, amplitude = 1 / k;
    double cx = std::cos(degrees * kPi / 180), cy = std::sin(degrees * kPi / 180);
    return {[=](double x, double y) { return amplitude * std::sin(k * (cx * x + cy * y) + phase); },
            [=](double x, double y) {
                double slope = std::cos(k * (cx * x + cy * y) + phase);   // A k = 1
                Vec3 n{-slope * cx, -slope * cy, 1};
                return n * (1 / length(n));
            }};
}

ImageOptions with_filter(Filter filter) {
    ImageOptions options;
    options.filter = filter;
    options.wrap = normalmap::Wrap::Clamp;
    return options;
}

// docs/normal-maps.md's measured mean / max (degrees, worst of 0, 30 and 45
// degrees) at wavelengths 64, 16 and 6 texels.
struct Expected {
    Filter filter;
    double mean[3], max[3];
};

}  // namespace

TEST(NormalMapImage, PlaneWavesWithinTheMeasuredErrors) {
    const double wavelengths[3] = {64, 16, 6};
    const Expected table[] = {
        {Filter::Forward, {1.48, 5.62, 15.1}, {2.81, 11.0, 27.8}},
        {Filter::Central, {0.04, 0.58, 3.99}, {0.05, 0.74, 5.36}},
        {Filter::Central4, {0.00, 0.02, 0.77}, {0.00, 0.02, 1.02}},
        {Filter::Sobel, {0.05, 0.73, 5.09}, {0.06, 0.92, 6.63}},
        {Filter::Scharr, {0.04, 0.62, 4.32}, {0.05, 0.78, 5.59}},
    };
    for (const Expected& row : table)
        for (int w = 0; w < 3; ++w) {
            Errors worst;
            for (double angle : {0.0, 30.0, 45.0}) {
                Errors e = bake_errors(plane_wave(wavelengths[w], angle), 160, -40, 80, with_filter(row.filter), 3);
                worst.mean = std::max(worst.mean, e.mean);
                worst.max = std::max(worst.max, e.max);
            }
            SCOPED_TRACE(::testing::Message() << "filter " << int(row.filter) << ", wavelength " << wavelengths[w]);
            // The page's figures, rounded to 0.01 degree and measured
            // on their own grid: allow the rounding and 2 %.
            EXPECT_LE(worst.mean, row.mean[w] * 1.02 + 0.005);
            EXPECT_LE(worst.max, row.max[w] * 1.02 + 0.005);
            EXPECT_GT(worst.max, row.max[w] * 0.5 - 0.006);   // the figures are the filter's own, not looser
        }
}

// The bar: the default filter at a 16-texel wavelength from 16-bit
// heights has a mean error of at most 0.05 degrees.
TEST(NormalMapImage, DefaultFilterFromSixteenBitHeights) {
    ImageOptions options;   // Central4, repeat
    EXPECT_EQ(options.filter, Filter::Central4);
    for (double angle : {0.0, 30.0, 45.0}) {
        Errors e = bake_errors(plane_wave(16, angle), 160, -40, 80, with_filter(options.filter), 3, true);
        EXPECT_LE(e.mean, 0.05) << angle;
    }
}

TEST(NormalMapImage, SphericalCap) {
    const double radius = 100, cx = 64, cy = -64;
    Field cap{[=](double x, double y) {
                  double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
                  return std::sqrt(std::max(0.0, radius * radius - r2));
              },
              [=](double x, double y) {
                  double z = std::sqrt(radius * radius - (x - cx) * (x - cx) - (y - cy) * (y - cy));
                  return Vec3{x - cx, y - cy, z} * (1 / radius);
              }};
    auto inside = [=](double x, double y) { return std::hypot(x - cx, y - cy) < 0.6 * radius; };
    Errors e = bake_errors(cap, 128, 0, 100, with_filter(Filter::Central4), 3, false, inside);
    EXPECT_LE(e.mean, 0.01);
    EXPECT_LE(e.max, 0.05);
    Errors central = bake_errors(cap, 128, 0, 100, with_filter(Filter::Central), 3, false, inside);
    EXPECT_GT(central.max, e.max);   // second order errs more on the curvature
}

// Every filter is exact on a ramp, at the borders too (one-sided stencils
// under clamp), for any direction.
TEST(NormalMapImage, RampsAreExactToTheBorders) {
    Field ramp{[](double x, double y) { return 0.7 * x - 0.4 * y; },
               [](double, double) { return Vec3{-0.7, 0.4, 1} * (1 / std::sqrt(0.49 + 0.16 + 1)); }};
    for (Filter f : {Filter::Forward, Filter::Central, Filter::Central4, Filter::Sobel, Filter::Scharr}) {
        Errors e = bake_errors(ramp, 32, -60, 120, with_filter(f), 0);
        EXPECT_LT(e.max, 5e-3) << int(f);   // float heights over 120 units: ~1e-5 of slope
    }
}

TEST(NormalMapImage, FlatMapEncodesTheFlatNormalExactly) {
    Image flat(5, 4, 1);
    std::fill(flat.pixels.begin(), flat.pixels.end(), 0.37f);
    for (int bits : {8, 16, 32}) {
        ImageOptions options;
        options.bits = bits;
        Image map = normalmap::normal_map_from_height(flat, options, "flat.png");
        float half = bits == 8 ? 128.0f / 255 : bits == 16 ? 32768.0f / 65535 : 0.5f;
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 5; ++x) {
                EXPECT_EQ(map.at(x, y, 0), half);
                EXPECT_EQ(map.at(x, y, 1), half);
                EXPECT_EQ(map.at(x, y, 2), 1.0f);
            }
    }
}

// A ramp rising towards +u tilts the normal towards -u (red below 0.5) in
// both conventions; one rising towards +v (up the image) gives green below
// 0.5 in OpenGL and above in DirectX (the glTF NormalTangentTest convention).
TEST(NormalMapImage, OrientationOfRedAndGreen) {
    Image towards_u(8, 8, 1), towards_v(8, 8, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            towards_u.at(x, y, 0) = float(x) / 8;
            towards_v.at(x, y, 0) = float(7 - y) / 8;   // row 0 is the top, v = 1
        }
    for (normalmap::YAxis axis : {normalmap::YAxis::Up, normalmap::YAxis::Down}) {
        ImageOptions options;
        options.y = axis;
        options.wrap = normalmap::Wrap::Clamp;
        Image u = normalmap::normal_map_from_height(towards_u, options, "u.png");
        Image v = normalmap::normal_map_from_height(towards_v, options, "v.png");
        EXPECT_LT(u.at(4, 4, 0), 0.5f);
        EXPECT_EQ(u.at(4, 4, 1), 128.0f / 255);
        if (axis == normalmap::YAxis::Up)
            EXPECT_LT(v.at(4, 4, 1), 0.5f);
        else
            EXPECT_GT(v.at(4, 4, 1), 0.5f);
        EXPECT_EQ(v.at(4, 4, 0), 128.0f / 255);
    }
}

// The same surface at twice the resolution, with texels half the size,
// gives the same normals: strength is physical, not per texel.
TEST(NormalMapImage, SameSurfaceAtAnyResolution) {
    auto bake = [](int w, double texel) {
        Image h(w, w, 1);
        for (int j = 0; j < w; ++j)
            for (int i = 0; i < w; ++i) {
                double x = (i + 0.5) * texel, y = (j + 0.5) * texel;
                h.at(i, j, 0) = float(0.5 + 0.25 * std::sin(2 * kPi * x / 64) * std::cos(2 * kPi * y / 64));
            }
        ImageOptions options;
        options.texel_width = options.texel_height = texel;
        options.height_range = 10;
        options.bits = 32;
        return normalmap::normal_map_from_height(h, options, "h.exr");
    };
    Image coarse = bake(64, 1), fine = bake(128, 0.5);
    double worst = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            // Coarse texel (i, j) is centred where fine texels 2i, 2i + 1 meet:
            // compare with the mean of the four around it.
            Vec3 sum;
            for (int dj = 0; dj < 2; ++dj)
                for (int di = 0; di < 2; ++di) sum = sum + normalmap::decode_normal(fine, 2 * i + di, 2 * j + dj);
            worst = std::max(worst, degrees_between(normalmap::decode_normal(coarse, i, j), sum));
        }
    EXPECT_LT(worst, 0.5);
}

TEST(NormalMapImage, EncodingRoundsToTheNearestLevel) {
    Image ramp(8, 1, 1);
    for (int x = 0; x < 8; ++x) ramp.at(x, 0, 0) = float(x) * 0.1f;
    ImageOptions options;
    options.wrap = normalmap::Wrap::Clamp;
    options.bits = 32;
    Image exact = normalmap::normal_map_from_height(ramp, options, "r.png");
    for (int bits : {8, 16}) {
        options.bits = bits;
        Image map = normalmap::normal_map_from_height(ramp, options, "r.png");
        double levels = bits == 8 ? 255 : 65535;
        for (size_t i = 0; i < map.pixels.size(); ++i) {
            double k = map.pixels[i] * levels;
            EXPECT_NEAR(k, std::round(k), 1e-2);   // a level, as exactly as a float holds it
            EXPECT_LE(std::abs(map.pixels[i] - exact.pixels[i]), 0.5 / levels + 1e-7);   // the nearest one
        }
        EXPECT_GT(map.at(3, 0, 2), 0.5f);   // z stays positive
    }
}

TEST(NormalMapImage, ThreadCountDoesNotChangeTheMap) {
    Image h(300, 200, 2);
    for (size_t i = 0; i < h.pixels.size(); ++i) h.pixels[i] = float(std::sin(double(i) * 0.37) * 0.5 + 0.5);
    ImageOptions options;
    options.channel = 1;
    options.filter = Filter::Scharr;
    set_thread_count(1);
    Image one = normalmap::normal_map_from_height(h, options, "h.png");
    set_thread_count(0);
    Image all = normalmap::normal_map_from_height(h, options, "h.png");
    EXPECT_EQ(one.pixels, all.pixels);
}

// The rows handed to an encoder are the map's rows however they are asked
// for: bands of any size, in any order, against the whole map computed at
// once (the accuracy tests above check that map against exact normals).
TEST(NormalMapImage, RowsAskedInAnyBandsAreTheMapsRows) {
    Image h(97, 61, 1);
    for (size_t i = 0; i < h.pixels.size(); ++i) h.pixels[i] = float(std::sin(double(i) * 0.21) * 0.5 + 0.5);
    for (Filter filter : {Filter::Central4, Filter::Sobel}) {
        ImageOptions options;
        options.filter = filter;
        options.bits = 16;
        const Image whole = normalmap::normal_map_from_height(h, options, "h.png");
        const ImageRows rows = normalmap::normal_map_rows(h, options, "h.png");
        ASSERT_EQ(rows.width, 97);
        ASSERT_EQ(rows.height, 61);
        ASSERT_EQ(rows.channels, 3);
        const size_t values = rows.row_values();
        for (size_t band : {size_t(1), size_t(7), size_t(61)}) {
            std::vector<float> scratch(band * values);
            for (size_t first = ((61 - 1) / band) * band;; first -= band) {   // last band first
                const size_t count = std::min(band, size_t(61) - first);
                const float* got = rows.rows(first, count, scratch.data());
                for (size_t i = 0; i < count * values; ++i)
                    ASSERT_EQ(got[i], whole.pixels[first * values + i]) << "band " << band << ", row " << first;
                if (first == 0) break;
            }
        }
    }
}

TEST(NormalMapImage, TinyImages) {
    for (int w : {1, 2, 3, 4}) {
        Image h(w, 1, 1);
        for (int x = 0; x < w; ++x) h.at(x, 0, 0) = float(x) * 0.25f;
        for (auto wrap : {normalmap::Wrap::Repeat, normalmap::Wrap::Clamp}) {
            ImageOptions options;
            options.wrap = wrap;
            options.bits = 32;
            Image map = normalmap::normal_map_from_height(h, options, "h.png");
            for (float v : map.pixels) EXPECT_TRUE(std::isfinite(v));
        }
    }
}

TEST(NormalMapImage, Errors) {
    auto status = [](const Image& image, const ImageOptions& options) {
        try {
            normalmap::normal_map_from_height(image, options, "h.png");
        } catch (const Error& e) {
            return e.status();
        }
        return ExitStatus::Success;
    };
    Image h(4, 4, 1);
    EXPECT_EQ(status(Image(), {}), ExitStatus::InvalidInput);
    ImageOptions options;
    options.channel = 1;
    EXPECT_EQ(status(h, options), ExitStatus::Usage);
    options = {};
    options.bits = 12;
    EXPECT_EQ(status(h, options), ExitStatus::Usage);
    options = {};
    options.texel_width = 0;
    EXPECT_EQ(status(h, options), ExitStatus::Usage);
    h.at(2, 1, 0) = std::nanf("");
    try {
        normalmap::normal_map_from_height(h, {}, "h.png");
        ADD_FAILURE() << "NaN accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.where(), "texel (2, 1)");
        EXPECT_EQ(e.file(), "h.png");
    }
}
