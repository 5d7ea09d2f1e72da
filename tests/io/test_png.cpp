// meshtex's own PNG codec (lib/io/png_*.cpp, zlib_bands.cpp): exact round
// trips for every layout, depth and level, checked by decoders that share
// none of its code (OpenImageIO's libpng reader from the codec module, and
// zlib's inflate with its Adler-32 check over the joined IDAT data); bytes
// independent of the thread count; clean errors for damaged files.
#include <meshtex/io.h>

#include "../../lib/io/image_codec.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <dlfcn.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace meshtex {
namespace {

// Smooth ramps with a little per-texel noise, exactly on the grid of
// `levels` (255 or 65535), so every round trip must be exact.
Image pattern(int w, int h, int c, int levels) {
    Image img(w, h, c);
    uint32_t state = 12345;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) {
                state = state * 1664525u + 1013904223u;
                const double smooth = 0.5 + 0.4 * std::sin(0.013 * x * (k + 1) + 0.021 * y);
                const double v = std::clamp(smooth + double(state >> 29) / levels, 0.0, 1.0);
                img.at(x, y, k) = float(std::round(v * levels) / levels);
            }
    return img;
}

ImageWriteOptions png_options(PixelType type, int level) {
    ImageWriteOptions o;
    o.type = type;
    o.png_level = level;
    return o;
}

void expect_same(const Image& a, const Image& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    ASSERT_EQ(a.channels, b.channels) << what;
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << what << ", value " << i;
}

// OpenImageIO's reader (libpng and zlib) from the codec module beside the
// test binary, called directly: read_image would send PNG to our decoder.
const io::ImageCodec& libpng_codec() {
    static const io::ImageCodec* codec = [] {
        void* module = dlopen(MESHTEX_BIN_DIR "/meshtex-image-codec.so", RTLD_NOW | RTLD_LOCAL);
        if (!module) return static_cast<const io::ImageCodec*>(nullptr);
        auto entry = reinterpret_cast<const io::ImageCodec* (*)()>(dlsym(module, "meshtex_image_codec"));
        return entry ? entry() : nullptr;
    }();
    if (!codec) throw std::runtime_error("cannot load " MESHTEX_BIN_DIR "/meshtex-image-codec.so");
    return *codec;
}

uint32_t be32(const std::string& s, size_t at) {
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = v << 8 | uint8_t(s[at + k]);
    return v;
}

struct Chunks {
    std::vector<std::string> types;
    std::string idat;   // the IDAT data joined: one zlib stream
};

// Splits a PNG into chunks, checking each CRC with zlib's crc32.
Chunks split_chunks(const std::string& png) {
    Chunks chunks;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    for (size_t at = 8; at < png.size();) {
        const uint32_t size = be32(png, at);
        const std::string type = png.substr(at + 4, 4);
        const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(png.data() + at + 4), size + 4);
        EXPECT_EQ(be32(png, at + 8 + size), uint32_t(crc)) << type << " at " << at;
        chunks.types.push_back(type);
        if (type == "IDAT") chunks.idat += png.substr(at + 8, size);
        at += size_t(size) + 12;
    }
    return chunks;
}

// zlib's inflate of the whole stream, which checks the Adler-32 trailer;
// returns the filtered rows, or "" if zlib rejects the stream.
std::string inflate_zlib(const std::string& stream, size_t expected_size) {
    std::string out(expected_size + 1, '\0');
    uLongf size = uLongf(out.size());
    if (uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(stream.data()),
                   uLong(stream.size())) != Z_OK)
        return "";
    out.resize(size);
    return out;
}

TEST(PngCodec, EveryLayoutDepthAndLevelRoundTripsExactly) {
    for (int c = 1; c <= 4; ++c)
        for (PixelType type : {PixelType::UInt8, PixelType::UInt16}) {
            const Image img = pattern(37, 23, c, type == PixelType::UInt8 ? 255 : 65535);
            for (int level = 0; level <= 12; ++level) {
                const std::string what = fmt::format("{} channels, {}-bit, level {}", c,
                                                     type == PixelType::UInt8 ? 8 : 16, level);
                const std::string png = write_image(img, "p.png", png_options(type, level));
                expect_same(read_image(png, "p.png"), img, what + " (ours)");
                expect_same(libpng_codec().read(png, "p.png", nullptr, {}), img, what + " (libpng)");
                const Chunks chunks = split_chunks(png);
                const size_t rows = size_t(img.height) * (1 + size_t(img.width) * c * (type == PixelType::UInt8 ? 1 : 2));
                EXPECT_EQ(inflate_zlib(chunks.idat, rows).size(), rows) << what;
            }
        }
}

// 1400 x 400 RGB at 16 bits: 8401 bytes a row, 3.4 MB, seven bands.
TEST(PngCodec, ManyBandsJoinIntoOneValidZlibStream) {
    const Image img = pattern(1400, 400, 3, 65535);
    for (int level : {0, 1, 6, 9}) {
        const std::string png = write_image(img, "big.png", png_options(PixelType::UInt16, level));
        const Chunks chunks = split_chunks(png);
        EXPECT_GT(std::count(chunks.types.begin(), chunks.types.end(), "IDAT"), 4) << "level " << level;
        const std::string rows = inflate_zlib(chunks.idat, 400 * 8401);
        ASSERT_EQ(rows.size(), 400u * 8401) << "level " << level;
        for (size_t y = 0; y < 400; ++y) EXPECT_LE(uint8_t(rows[y * 8401]), 4) << "filter type of row " << y;
        expect_same(libpng_codec().read(png, "big.png", nullptr, {}), img, fmt::format("level {} (libpng)", level));
        expect_same(read_image(png, "big.png"), img, fmt::format("level {} (ours)", level));
        // A damaged Adler-32 (the stream's last four bytes, CRC repaired) is caught.
        std::string bad = png;
        const size_t iend = bad.size() - 12, adler = iend - 8;
        bad[adler] ^= 0x10;
        size_t at = 8, idat_start = 0;
        while (at < iend) {
            if (bad.substr(at + 4, 4) == "IDAT") idat_start = at;
            at += size_t(be32(bad, at)) + 12;
        }
        const uint32_t size = be32(bad, idat_start);
        const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bad.data() + idat_start + 4), size + 4);
        for (int k = 0; k < 4; ++k) bad[idat_start + 8 + size + k] = char(crc >> (24 - 8 * k) & 0xff);
        EXPECT_EQ(inflate_zlib(split_chunks(bad).idat, 400 * 8401), "") << "zlib must refuse a bad Adler-32";
        try {
            read_image(bad, "bad.png");
            ADD_FAILURE() << "a wrong Adler-32 was accepted at level " << level;
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
            EXPECT_EQ(e.file(), "bad.png");
        }
    }
}

// A chunk as PNG stores it: length, type, data, zlib's CRC-32.
std::string make_chunk(const std::string& type, const std::string& data) {
    std::string c;
    for (int shift = 24; shift >= 0; shift -= 8) c += char(data.size() >> shift & 0xff);
    c += type + data;
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(c.data() + 4), uInt(c.size() - 4));
    for (int shift = 24; shift >= 0; shift -= 8) c += char(crc >> shift & 0xff);
    return c;
}

std::string ihdr(uint32_t w, uint32_t h, int bits, int colour_type) {
    std::string d;
    for (uint32_t v : {w, h})
        for (int shift = 24; shift >= 0; shift -= 8) d += char(v >> shift & 0xff);
    return d + std::string{char(bits), char(colour_type), 0, 0, 0};
}

// Each band's IDAT chunk inflates alone (zlib's raw inflate, given only that
// chunk) to whole rows whose first is filtered None or Sub: what the bands
// chunk promises, checked by a decoder that shares no code with ours.
TEST(PngCodec, BandsDeclaredDecodeAlone) {
    const Image img = pattern(1400, 400, 3, 65535);   // 8401 bytes a row: 62 rows a band
    const std::string png = write_image(img, "b.png", png_options(PixelType::UInt16, 2));
    std::vector<std::string> idat;
    uint32_t band_rows = 0;
    for (size_t at = 8; at < png.size(); at += size_t(be32(png, at)) + 12) {
        const std::string type = png.substr(at + 4, 4);
        if (type == "mtBD") band_rows = be32(png, at + 8);
        if (type == "IDAT") idat.push_back(png.substr(at + 8, be32(png, at)));
    }
    ASSERT_EQ(band_rows, 62u);
    ASSERT_EQ(idat.size(), 7u);
    for (size_t b = 0; b < idat.size(); ++b) {
        z_stream z{};
        ASSERT_EQ(inflateInit2(&z, -15), Z_OK);
        const std::string in = b == 0 ? idat[b].substr(2) : idat[b];
        const size_t rows = std::min<size_t>(band_rows, 400 - b * band_rows);
        std::string out(rows * 8401 + 1, '\0');
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
        z.avail_in = uInt(in.size());
        z.next_out = reinterpret_cast<Bytef*>(out.data());
        z.avail_out = uInt(out.size());
        const int status = inflate(&z, Z_SYNC_FLUSH);
        EXPECT_TRUE(status == Z_OK || status == Z_STREAM_END) << "band " << b << ": " << status;
        EXPECT_EQ(z.total_out, rows * 8401) << "band " << b;
        EXPECT_LE(uint8_t(out[0]), 1) << "first row of band " << b;
        inflateEnd(&z);
    }
    // One band: no bands chunk.
    const std::string small = write_image(pattern(40, 30, 3, 255), "s.png", png_options(PixelType::UInt8, 2));
    EXPECT_EQ(small.find("mtBD"), std::string::npos);
}

// Files of other encoders take the one-stream path: libpng's (OpenImageIO's
// writer, IDAT in 8 KiB chunks) and hand-built ones with every filter type
// at every pixel size, against libpng's reading of the same bytes.
TEST(PngCodec, OtherEncodersFilesDecodeAsLibpngReadsThem) {
    for (int c = 1; c <= 4; ++c)
        for (PixelType type : {PixelType::UInt8, PixelType::UInt16}) {
            const Image img = pattern(300, 200, c, type == PixelType::UInt8 ? 255 : 65535);
            ImageWriteOptions options = png_options(type, 2);
            const std::string png = libpng_codec().write(img, "l.png", options);
            EXPECT_GT(split_chunks(png).types.size(), 4u);
            expect_same(read_image(png, "l.png"), img, fmt::format("libpng's file, {} channels", c));
        }
    static constexpr int kColourType[5] = {0, 0, 4, 2, 6};
    uint32_t state = 99;
    for (int c = 1; c <= 4; ++c)
        for (int bits : {8, 16}) {
            const size_t w = 33, h = 25, row = w * c * bits / 8;
            std::string rows;
            for (size_t y = 0; y < h; ++y) {
                rows += char(y % 5);   // None, Sub, Up, Average, Paeth in turn
                for (size_t i = 0; i < row; ++i) rows += char((state = state * 1664525u + 1013904223u) >> 24);
            }
            uLongf size = compressBound(uLong(rows.size()));
            std::string deflated(size, '\0');
            compress(reinterpret_cast<Bytef*>(deflated.data()), &size, reinterpret_cast<const Bytef*>(rows.data()),
                     uLong(rows.size()));
            deflated.resize(size);
            // Split into three IDAT chunks anywhere: one stream.
            const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) +
                                    make_chunk("IHDR", ihdr(w, h, bits, kColourType[c])) +
                                    make_chunk("IDAT", deflated.substr(0, 7)) +
                                    make_chunk("IDAT", deflated.substr(7, size / 2)) +
                                    make_chunk("IDAT", deflated.substr(7 + size / 2)) + make_chunk("IEND", "");
            expect_same(read_image(png, "f.png"), libpng_codec().read(png, "f.png", nullptr, {}),
                        fmt::format("every filter, {} channels, {}-bit", c, bits));
        }
}

// A bands chunk that does not hold (libpng's file, with one added that
// claims its 8 KiB IDAT chunks are bands) costs a second decode, not a
// wrong image.
TEST(PngCodec, AFalseBandsChunkIsNotBelieved) {
    const Image img = pattern(300, 200, 3, 255);
    const std::string png = libpng_codec().write(img, "l.png", png_options(PixelType::UInt8, 2));
    const std::vector<std::string> types = split_chunks(png).types;
    const size_t idat_count = size_t(std::count(types.begin(), types.end(), "IDAT"));
    ASSERT_GT(idat_count, 2u);
    const uint32_t rows = uint32_t((200 + idat_count - 1) / idat_count);
    ASSERT_EQ((200 + rows - 1) / rows, idat_count);
    const std::string claim{char(rows >> 24), char(rows >> 16 & 0xff), char(rows >> 8 & 0xff), char(rows & 0xff)};
    const std::string forged = png.substr(0, 33) + make_chunk("mtBD", claim) + png.substr(33);
    expect_same(read_image(forged, "f.png"), img, "a false bands chunk");
}

// The banded decode hands bands to the threads; the image is the same for
// any count.
TEST(PngCodec, DecodedImageDoesNotDependOnTheThreadCount) {
    const Image img = pattern(1100, 300, 4, 255);
    const std::string png = write_image(img, "t.png", png_options(PixelType::UInt8, 2));
    const int before = thread_count();
    for (int threads : {1, 2, 3, 8}) {
        set_thread_count(threads);
        expect_same(read_image(png, "t.png"), img, fmt::format("{} threads", threads));
    }
    set_thread_count(before);
}

// An image handed over as rows computed on request encodes to the bytes of
// the same image held whole, PNG (asked band by band, never whole) and EXR
// (gathered first) alike.
TEST(PngCodec, RowsOnRequestEncodeAsTheWholeImage) {
    const Image img = pattern(1400, 400, 3, 65535);   // seven PNG bands
    std::atomic<size_t> largest_request{0}, rows_made{0};
    ImageRows rows{img.width, img.height, img.channels, {}};
    rows.rows = [&](size_t first, size_t count, float* scratch) {
        size_t seen = largest_request;
        while (count > seen && !largest_request.compare_exchange_weak(seen, count)) {
        }
        rows_made += count;
        std::copy_n(img.pixels.data() + first * rows.row_values(), count * rows.row_values(), scratch);
        return static_cast<const float*>(scratch);
    };
    for (PixelType type : {PixelType::UInt8, PixelType::UInt16}) {
        rows_made = 0;
        EXPECT_EQ(write_image(rows, "r.png", png_options(type, 2)), write_image(img, "r.png", png_options(type, 2)));
        EXPECT_EQ(rows_made, 400u);   // each row once
    }
    EXPECT_LT(largest_request, 400u);   // in bands, not whole
    ImageWriteOptions half;
    half.type = PixelType::Half;
    EXPECT_EQ(write_image(rows, "r.exr", half), write_image(img, "r.exr", half));
    EXPECT_EQ(to_image(rows).pixels, img.pixels);
}

TEST(PngCodec, BytesDoNotDependOnTheThreadCount) {
    const Image img = pattern(1100, 300, 4, 255);   // 4401 bytes a row: three bands
    const int before = thread_count();
    std::vector<std::string> outputs;
    for (int threads : {1, 2, 3, 8}) {
        set_thread_count(threads);
        outputs.push_back(write_image(img, "t.png", png_options(PixelType::UInt8, 2)));
    }
    set_thread_count(before);
    for (size_t i = 1; i < outputs.size(); ++i) EXPECT_EQ(outputs[i], outputs[0]) << "run " << i;
}

TEST(PngCodec, ColourChunksAreOpenImageIOs) {
    const Image img = pattern(4, 4, 3, 255);
    auto chunk_types = [&](const char* space) {
        ImageWriteOptions o;
        o.color_space = space;
        return split_chunks(write_image(img, "c.png", o)).types;
    };
    using Types = std::vector<std::string>;
    EXPECT_EQ(chunk_types("sRGB"), (Types{"IHDR", "gAMA", "sRGB", "cHRM", "tEXt", "IDAT", "IEND"}));
    EXPECT_EQ(chunk_types("linear"), (Types{"IHDR", "gAMA", "tEXt", "IDAT", "IEND"}));
    EXPECT_EQ(chunk_types("Raw"), (Types{"IHDR", "tEXt", "IDAT", "IEND"}));
    EXPECT_EQ(chunk_types(""), (Types{"IHDR", "IDAT", "IEND"}));
    // What each reader reports: the same colour space and sRGB declaration.
    for (const char* space : {"sRGB", "linear", "Raw", "Gamma2.2", ""}) {
        ImageWriteOptions o;
        o.color_space = space;
        const std::string png = write_image(img, "c.png", o);
        ImageSourceFormat ours, theirs;
        read_image(png, "c.png", &ours);
        libpng_codec().read(png, "c.png", &theirs, {});
        EXPECT_EQ(ours.color_space, theirs.color_space) << space;
        EXPECT_EQ(ours.srgb_tagged, theirs.srgb_tagged) << space;
        EXPECT_EQ(ours.bits, 8);
        EXPECT_FALSE(ours.floating);
    }
}

TEST(PngCodec, LevelOutsideZeroToTwelveIsAUsageError) {
    const Image img = pattern(4, 4, 1, 255);
    for (int level : {-1, 13}) {
        try {
            write_image(img, "l.png", png_options(PixelType::UInt8, level));
            ADD_FAILURE() << "level " << level << " accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage);
            ASSERT_EQ(e.parameters().size(), 1u);
            EXPECT_EQ(e.parameters()[0], "ImageWriteOptions::png_level");
        }
    }
}

TEST(PngCodec, DamagedBandsAreInvalidInput) {
    const Image img = pattern(1400, 200, 3, 65535);   // four bands
    const std::string png = write_image(img, "d.png", png_options(PixelType::UInt16, 1));
    auto status = [](const std::string& bytes) {
        try {
            read_image(bytes, "d.png");
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "d.png");
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
            return e.status();
        }
        return ExitStatus::Success;
    };
    for (size_t n = 0; n + 12 < png.size(); n += png.size() / 97)
        EXPECT_EQ(status(png.substr(0, n)), ExitStatus::InvalidInput) << "cut to " << n;
    // Garbage in the middle of the deflate data, each chunk's CRC repaired:
    // only the deflate stream or its Adler-32 can tell.
    for (size_t at = 8; at < png.size();) {
        const uint32_t size = be32(png, at);
        if (png.substr(at + 4, 4) == "IDAT") {
            std::string bad = png;
            for (size_t k = size / 2; k < size / 2 + 64; ++k) bad[at + 8 + k] = char(0x5a ^ k);
            const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bad.data() + at + 4), size + 4);
            for (int k = 0; k < 4; ++k) bad[at + 8 + size + k] = char(crc >> (24 - 8 * k) & 0xff);
            EXPECT_EQ(status(bad), ExitStatus::InvalidInput) << "IDAT at " << at;
        }
        at += size_t(size) + 12;
    }
}

// Found by fuzz.png (tests/fuzz): a header claiming 70 million columns of
// RGBA over a 2-byte IDAT. The decoder allocated 5.6 GB of floats and
// zeroed 1.4 GB of rows before finding the data short (27 s); it now
// refuses the header against deflate's 1032:1 limit before allocating.
TEST(PngCodec, AHeaderItsDataCannotHoldIsRefusedUpFront) {
    const std::string idat_cut = std::string("\0\0\0\x16IDATx^", 10);   // claims 22 bytes, holds 2
    for (bool interlaced : {false, true}) {
        std::string header = ihdr(0x04390007, 5, 8, 6);
        header.back() = char(interlaced);
        const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + make_chunk("IHDR", header) + idat_cut;
        try {
            read_image(png, "wide.png");
            ADD_FAILURE() << "read";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
            EXPECT_NE(std::string(e.what()).find("2 bytes of image data cannot hold a 70844423 x 5 image"),
                      std::string::npos) << e.what();
        }
    }
}

// The bound is deflate's, not a guess: the most compressible image there
// is (zeros, the smallest level-12 stream) still reads.
TEST(PngCodec, TheMostCompressibleImageIsNotRefused) {
    const Image zeros(2048, 2048, 1);
    const std::string png = write_image(zeros, "z.png", png_options(PixelType::UInt8, 12));
    ASSERT_LT(png.size() * 200, size_t(2048) * 2048) << "not compressible enough to test the bound";
    const Image back = read_image(png, "z.png");
    EXPECT_EQ(back.width, 2048);
    EXPECT_EQ(back.height, 2048);
}

// A palette PNG (which our decoder leaves to OpenImageIO) still reads: a
// 2 x 1 image of two palette colours, built here with zlib.
TEST(PngCodec, PaletteImagesFallBackToOpenImageIO) {
    auto chunk = [](const std::string& type, const std::string& data) {
        std::string c;
        for (int shift = 24; shift >= 0; shift -= 8) c += char(data.size() >> shift & 0xff);
        c += type + data;
        const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(c.data() + 4), uInt(c.size() - 4));
        for (int shift = 24; shift >= 0; shift -= 8) c += char(crc >> shift & 0xff);
        return c;
    };
    const std::string rows("\0\0\1", 3);   // filter None, indices 0 and 1
    std::string deflated(64, '\0');
    uLongf size = 64;
    compress(reinterpret_cast<Bytef*>(deflated.data()), &size, reinterpret_cast<const Bytef*>(rows.data()), 3);
    deflated.resize(size);
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) +
                            chunk("IHDR", std::string("\0\0\0\2\0\0\0\1\x08\x03\0\0\0", 13)) +
                            chunk("PLTE", std::string("\xff\0\0\0\0\xff", 6)) + chunk("IDAT", deflated) +
                            chunk("IEND", "");
    const Image image = read_image(png, "palette.png");
    ASSERT_EQ(image.channels, 3);
    EXPECT_EQ(std::vector<float>(image.pixels.begin(), image.pixels.end()), (std::vector<float>{1, 0, 0, 0, 0, 1}));
}

}  // namespace
}  // namespace meshtex
