// Image I/O through OpenImageIO in memory: exact round trips per pixel type,
// our rounding, deterministic bytes, and clean errors for bad data.
#include <meshtex/io.h>

#include "fixtures/progress_log.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <tuple>
#include <thread>
#include <vector>

namespace meshtex {
namespace {

// Pixel values that exercise every channel differently; `levels` > 0 puts
// them exactly on that integer grid (k / levels).
Image pattern(int w, int h, int c, int levels = 0) {
    Image img(w, h, c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) {
                double v = std::fmod(0.137 * x + 0.291 * y + 0.173 * k + 0.05, 1.0);
                img.at(x, y, k) = levels ? float(std::round(v * levels) / levels) : float(v);
            }
    return img;
}

ImageWriteOptions as(PixelType type) {
    ImageWriteOptions o;
    o.type = type;
    return o;
}

ExitStatus write_status(const Image& img, const std::string& name, PixelType type) {
    try {
        write_image(img, name, as(type));
    } catch (const Error& e) {
        return e.status();
    }
    return ExitStatus::Success;
}

ExitStatus read_status(const std::string& bytes, const std::string& name) {
    try {
        read_image(bytes, name);
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), name);
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        return e.status();
    }
    return ExitStatus::Success;
}

void expect_same(const Image& a, const Image& b) {
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    ASSERT_EQ(a.channels, b.channels);
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "value " << i;
}

TEST(ImageIo, SixteenBitPngRoundTripsExactly) {
    for (int c = 1; c <= 4; ++c) {
        Image img = pattern(13, 7, c, 65535);
        img.at(0, 0, 0) = 0;
        img.at(1, 0, 0) = 1;
        std::string png = write_image(img, "/no/such/dir/map.png", as(PixelType::UInt16));
        EXPECT_EQ(png.substr(1, 3), "PNG");
        expect_same(read_image(png, "map.png"), img);
    }
}

TEST(ImageIo, EightBitRoundsToNearestAndClamps) {
    Image img(8, 1, 1);
    const float in[8] = {0.5f / 255 - 1e-4f, 0.5f / 255 + 1e-4f, 100.49f / 255, 100.51f / 255, -3, 7, NAN, 1};
    const float expected[8] = {0, 1, 100, 101, 0, 255, 0, 255};
    std::copy(in, in + 8, img.pixels.begin());
    Image back = read_image(write_image(img, "r.png", as(PixelType::UInt8)), "r.png");
    for (int i = 0; i < 8; ++i) EXPECT_EQ(back.pixels[i], expected[i] / 255) << "value " << i;
}

TEST(ImageIo, AlphaIsDataNotPremultiplied) {
    Image img(2, 1, 4);
    img.pixels = {0.8f, 0.4f, 0.2f, 0.0f, 0.6f, 0.6f, 0.6f, 0.2f};
    for (float& v : img.pixels) v = std::round(v * 65535) / 65535;
    expect_same(read_image(write_image(img, "a.png", as(PixelType::UInt16)), "a.png"), img);
}

TEST(ImageIo, ExrFloatAndHalfRoundTrip) {
    for (int c = 1; c <= 4; ++c) {
        Image img = pattern(9, 5, c);
        img.at(2, 2, 0) = -1.5f;   // data maps may be signed and unbounded
        img.at(3, 2, 0) = 1e6f;
        expect_same(read_image(write_image(img, "h.exr", as(PixelType::Float)), "h.exr"), img);

        Image halves = pattern(9, 5, c, 1024);   // k / 1024 is exact in half
        halves.at(2, 2, 0) = -1.5f;
        expect_same(read_image(write_image(halves, "h.exr", as(PixelType::Half)), "h.exr"), halves);
    }
    // Not on the half grid: rounded to 11 significant bits.
    Image one(1, 1, 1);
    one.pixels = {0.1f};
    Image back = read_image(write_image(one, "h.exr", as(PixelType::Half)), "h.exr");
    EXPECT_NE(back.pixels[0], 0.1f);
    EXPECT_NEAR(back.pixels[0], 0.1f, 0.1f / 1024);
}

TEST(ImageIo, TiffHoldsEveryType) {
    for (int c : {1, 3, 4}) {
        Image grid = pattern(6, 4, c, 255);
        expect_same(read_image(write_image(grid, "t.tif", as(PixelType::UInt8)), "t.tif"), grid);
        Image fine = pattern(6, 4, c, 65535);
        expect_same(read_image(write_image(fine, "t.tiff", as(PixelType::UInt16)), "t.tiff"), fine);
        Image any = pattern(6, 4, c);
        expect_same(read_image(write_image(any, "t.tif", as(PixelType::Float)), "t.tif"), any);
    }
}

TEST(ImageIo, ContentDecidesOverTheExtension) {
    Image img = pattern(4, 4, 3, 255);
    std::string png = write_image(img, "x.png", as(PixelType::UInt8));
    expect_same(read_image(png, "mislabelled.exr"), img);
    expect_same(read_image(png, "-"), img);
}

TEST(ImageIo, WritesAreByteIdenticalAcrossTime) {
    Image img = pattern(16, 8, 4);
    ImageWriteOptions tagged = as(PixelType::Half);
    tagged.color_space = "Raw";
    std::vector<std::pair<std::string, ImageWriteOptions>> cases = {
        {"d.exr", tagged}, {"d.exr", as(PixelType::Float)}, {"d.png", as(PixelType::UInt16)},
        {"d.tif", as(PixelType::Float)}};
    std::vector<std::string> first;
    for (auto& [name, options] : cases) first.push_back(write_image(img, name, options));
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));   // past a DateTime second
    for (size_t i = 0; i < cases.size(); ++i)
        EXPECT_EQ(write_image(img, cases[i].first, cases[i].second), first[i]) << cases[i].first;
    EXPECT_EQ(first[0].find("DateTime"), std::string::npos);
    EXPECT_EQ(first[0].find("OpenImageIO"), std::string::npos);
}

TEST(ImageIo, ColorSpaceIsWrittenWhereTheFormatHasAField) {
    // PNG records a linear tag as gAMA 1.0 and sRGB as an sRGB chunk;
    // untagged, it has neither. (OpenEXR has no such field.)
    Image img = pattern(2, 2, 3);
    ImageWriteOptions o = as(PixelType::UInt8);
    o.color_space = "linear";
    EXPECT_NE(write_image(img, "c.png", o).find("gAMA"), std::string::npos);
    o.color_space = "sRGB";
    EXPECT_NE(write_image(img, "c.png", o).find("sRGB"), std::string::npos);
    std::string plain = write_image(img, "c.png", as(PixelType::UInt8));
    EXPECT_EQ(plain.find("gAMA"), std::string::npos);
    EXPECT_EQ(plain.find("sRGB"), std::string::npos);
}

TEST(ImageIo, TruncatedAndGarbageImagesAreInvalidInput) {
    Image img = pattern(32, 32, 3);
    for (auto [name, type] : {std::pair{"g.png", PixelType::UInt8}, {"g.exr", PixelType::Half},
                              {"g.tif", PixelType::UInt16}}) {
        std::string bytes = write_image(img, name, as(type));
        EXPECT_EQ(read_status("", name), ExitStatus::InvalidInput);
        // Up to the last chunk: a PNG cut only in its 12-byte IEND trailer
        // still holds every pixel, and libpng reads it.
        for (size_t n : {size_t(1), size_t(8), size_t(40), bytes.size() / 2, bytes.size() - 13})
            EXPECT_EQ(read_status(bytes.substr(0, n), name), ExitStatus::InvalidInput) << name << " cut to " << n;
        for (size_t n = 1; n + 12 < bytes.size(); n += 7)
            EXPECT_EQ(read_status(bytes.substr(0, n), name), ExitStatus::InvalidInput) << name << " cut to " << n;
        std::string garbage = bytes.substr(0, 8) + std::string(200, '\x5a');
        EXPECT_EQ(read_status(garbage, name), ExitStatus::InvalidInput) << name;
    }
    EXPECT_EQ(read_status("this is not an image at all", "notes.png"), ExitStatus::InvalidInput);
}

TEST(ImageIo, AbsurdDimensionsAreRejectedBeforeAllocating) {
    // A PNG header claiming 2^30 x 2^30 pixels (the CRC is checked only by
    // libpng later, if at all); it must fail fast, not try to allocate.
    Image img = pattern(4, 4, 1, 255);
    std::string png = write_image(img, "big.png", as(PixelType::UInt8));
    for (int i : {16, 20}) {
        png[i] = 0x40;
        png[i + 1] = png[i + 2] = png[i + 3] = 0;
    }
    auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(read_status(png, "big.png"), ExitStatus::InvalidInput);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

// Found by fuzz.image (tests/fuzz): an EXR header attribute claiming more
// bytes than the file holds. OpenEXR allocated and zeroed the claimed size
// first (34 s for 371 bytes); read_image now refuses it before OpenEXR
// sees it, naming the attribute. Every attribute of a valid file is
// checked on the way, so the valid file must still read.
TEST(ImageIo, AnExrAttributeLargerThanTheFileIsRefused) {
    const std::string exr = write_image(pattern(4, 3, 3, 255), "a.exr", as(PixelType::Half));
    ASSERT_EQ(read_image(exr, "a.exr").width, 4);
    const size_t channels = exr.find(std::string("channels\0chlist\0", 16));
    ASSERT_NE(channels, std::string::npos);
    for (uint32_t claimed : {0x7fffff00u, 0x80000000u, uint32_t(exr.size())}) {
        std::string bad = exr;
        for (int k = 0; k < 4; ++k) bad[channels + 16 + k] = char(claimed >> (8 * k));
        for (const char* name : {"a.exr", "a"}) {
            try {
                read_image(bad, name);
                ADD_FAILURE() << "read";
            } catch (const Error& e) {
                EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
                EXPECT_NE(std::string(e.what()).find("EXR header attribute 'channels' claims"), std::string::npos)
                    << e.what();
            }
        }
    }
}

// Found by fuzz.image (tests/fuzz, seed 7, iteration 5131): an EXR header
// whose data window claims far more than the file holds. OpenImageIO and
// OpenEXR sized and zeroed the claimed rows before finding the chunks
// missing (2.4 s in Release for under a kilobyte); read_image now weighs the
// window against the file first: the chunks' offsets must fit after the
// header, the samples must fit io::kExrSamplesPerByte a byte, and each
// chunk's rows must fit what its compression makes of its stored bytes.
TEST(ImageIo, AnExrDataWindowLargerThanTheFileIsRefusedAtOnce) {
    const std::string exr = write_image(pattern(16, 16, 3, 255), "w.exr", as(PixelType::Half));
    ASSERT_EQ(read_image(exr, "w.exr").width, 16);   // and the codec is loaded before the clock starts
    const size_t window = exr.find(std::string("dataWindow\0box2i\0", 17));
    ASSERT_NE(window, std::string::npos);
    auto with_window = [&](int32_t width, int32_t height) {
        std::string bad = exr;
        const int32_t box[4] = {0, 0, width - 1, height - 1};
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) bad[window + 21 + 4 * size_t(i) + size_t(k)] = char(uint32_t(box[i]) >> (8 * k));
        return bad;
    };
    // Wide: 2^22 x 128 x 3 samples in a few hundred bytes. Tall: few
    // samples per row, but 2^20 rows need 65536 chunk offsets. Last, within
    // both bounds, but 2^18 x 14 pixels from the one chunk's few dozen bytes
    // of deflate (1032:1 at most).
    for (auto [width, height, what] : {std::tuple{1 << 22, 128, "samples than a file of"},
                                       {1, 1 << 20, "chunks, more than the"},
                                       {1 << 16, 1 << 16, "samples than a file of"},
                                       {1 << 18, 14, "cannot come from its"}}) {
        SCOPED_TRACE(what);
        const std::string bad = with_window(width, height);
        const auto start = std::chrono::steady_clock::now();
        try {
            read_image(bad, "w.exr");
            ADD_FAILURE() << "read";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
            EXPECT_EQ(e.file(), "w.exr");
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
    }
}

TEST(ImageIo, UnsupportedCombinationsAreUnsupported) {
    Image img = pattern(4, 4, 3);
    EXPECT_EQ(write_status(img, "f.png", PixelType::Float), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "f.png", PixelType::Half), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "f.jpg", PixelType::UInt16), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "f.tif", PixelType::Half), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "f.exr", PixelType::UInt8), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "f.nosuchformat", PixelType::UInt8), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(img, "noextension", PixelType::UInt8), ExitStatus::Unsupported);
    EXPECT_EQ(write_status(pattern(4, 4, 5), "f.png", PixelType::UInt8), ExitStatus::Unsupported);
}

}  // namespace
}  // namespace meshtex

namespace meshtex {

// OpenImageIO calls every PNG without colour chunks sRGB; what the file
// itself declares is read from its chunks (meshtex-check's IMAGE_DATA_SRGB).
TEST(ImageIo, SrgbTagComesFromThePngsOwnChunks) {
    Image image(4, 4, 3);
    ImageWriteOptions tagged, raw, untagged;
    tagged.color_space = "sRGB";
    raw.color_space = "Raw";
    ImageSourceFormat source;
    read_image(write_image(image, "a.png", tagged), "a.png", &source);
    EXPECT_TRUE(source.srgb_tagged);
    read_image(write_image(image, "a.png", raw), "a.png", &source);
    EXPECT_FALSE(source.srgb_tagged);
    read_image(write_image(image, "a.png", untagged), "a.png", &source);
    EXPECT_FALSE(source.srgb_tagged) << source.color_space;
    // A gAMA chunk of 1/2.2 declares the sRGB-like curve; IDAT ends the scan.
    std::string png = write_image(image, "a.png", untagged);
    const std::string type_and_data("gAMA\0\0\xb1\x8f", 8);   // 45455 = 100000 / 2.2
    uint32_t crc = 0xffffffffu;   // the PNG chunk CRC (ISO 3309), bit by bit
    for (char c : type_and_data) {
        crc ^= uint8_t(c);
        for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
    }
    crc ^= 0xffffffffu;
    std::string chunk = std::string("\0\0\0\4", 4) + type_and_data;
    for (int shift = 24; shift >= 0; shift -= 8) chunk += char(crc >> shift & 0xff);
    ImageSourceFormat g;
    read_image(png.substr(0, 33) + chunk + png.substr(33), "g.png", &g);   // after the 8 + 25 bytes of IHDR
    EXPECT_TRUE(g.srgb_tagged);
    Image exr(2, 2, 1);
    ImageWriteOptions linear;
    linear.type = PixelType::Half;
    read_image(write_image(exr, "a.exr", linear), "a.exr", &source);
    EXPECT_FALSE(source.srgb_tagged);
}

using testing::ProgressLog;

TEST(ImageIo, ProgressCountsRowsAndChangesNoByte) {
    const Image img = pattern(64, 600, 3);
    // PNG (our encoder and decoder), EXR and TIFF (OpenImageIO, in bands).
    for (const char* name : {"p.png", "p.exr", "p.tif"}) {
        ImageWriteOptions options = as(std::string_view(name) == "p.exr" ? PixelType::Half : PixelType::UInt16);
        const std::string plain = write_image(img, name, options);
        ProgressLog written;
        options.progress = written.sink();
        EXPECT_EQ(write_image(img, name, options), plain) << name;
        // A PNG band holds 512 KiB of rows, so 600 rows of 384 bytes make
        // one, written and read in one step; OpenImageIO is called with
        // bands of 1024 rows here (2^18 values). The contract, no steps.
        written.steps(600, std::string("write ") + name);
        ProgressLog read;
        expect_same(read_image(plain, name, nullptr, read.sink()), read_image(plain, name));
        read.steps(600, std::string("read ") + name);
    }
}

TEST(ImageIo, WriteAndReadProgressFollowTheirBands) {
    // 1024 rows of 3072 values: PNG bands of 170 rows (six and a rest),
    // OpenImageIO bands of 128 rows (an eighth, in 16-row steps).
    const Image img = pattern(1024, 1024, 3);
    for (const char* name : {"big.png", "big.exr"}) {
        ProgressLog written, read;
        ImageWriteOptions options = as(std::string_view(name) == "big.exr" ? PixelType::Half : PixelType::UInt8);
        options.progress = written.sink();
        const std::string bytes = write_image(img, name, options);
        EXPECT_GE(written.steps(1024, std::string("write ") + name), 5u) << name;
        read_image(bytes, name, nullptr, read.sink());
        EXPECT_GE(read.steps(1024, std::string("read ") + name), 5u) << name;
    }
}

}  // namespace meshtex
