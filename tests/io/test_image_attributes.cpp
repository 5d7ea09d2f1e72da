// ImageWriteOptions::attributes: text pairs written with an image, read back
// by readers that share none of our code (pngcheck -t prints a PNG's tEXt
// chunks, oiiotool --info -v an image's metadata through libpng and
// OpenEXR); keys checked against PNG's keyword rules; no attributes, the
// encoder's bytes as they were before the field existed.
#include <meshtex/io.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace meshtex {
namespace {

using Attributes = std::vector<std::pair<std::string, std::string>>;

Image ramp(int w, int h, int c) {
    Image img(w, h, c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) img.at(x, y, k) = float(0.5 + 0.5 * std::sin(0.3 * x + 0.7 * y + k));
    return img;
}

ImageWriteOptions with(PixelType type, Attributes attributes) {
    ImageWriteOptions o;
    o.type = type;
    o.attributes = std::move(attributes);
    return o;
}

bool installed(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

// Writes `bytes` to a file of the test's temporary directory; returns its path.
std::string save(const std::string& bytes, const std::string& name) {
    const std::string path = ::testing::TempDir() + "/attributes-" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

struct ToolRun {
    int status = -1;
    std::string output;   // standard output and error
};

ToolRun run(const std::string& command) {
    ToolRun r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.output.append(buffer, n);
    r.status = pclose(pipe);
    return r;
}

// A height map as a bake writes it: [0, 1] standing for a world-unit range.
const Attributes kRange = {{"meshtex:height_max", "0.125"}, {"meshtex:height_min", "-0.0625"}};

TEST(ImageAttributes, PngTextChunksAreWhatPngcheckPrintsInOrder) {
    if (!installed("pngcheck")) GTEST_SKIP() << "pngcheck not installed (scripts/install-deps)";
    const std::string path = save(write_image(ramp(31, 17, 1), "h.png", with(PixelType::UInt16, kRange)), "h.png");
    const ToolRun r = run("pngcheck -t " + path);
    EXPECT_EQ(r.status, 0) << r.output;
    // pngcheck -t prints each tEXt chunk as "keyword:" and the text indented.
    const size_t max = r.output.find("meshtex:height_max:\n    0.125\n");
    const size_t min = r.output.find("meshtex:height_min:\n    -0.0625\n");
    EXPECT_NE(max, std::string::npos) << r.output;
    EXPECT_NE(min, std::string::npos) << r.output;
    EXPECT_LT(max, min) << "the chunks are in the given order\n" << r.output;
    EXPECT_NE(r.output.find("OK: "), std::string::npos) << r.output;
}

TEST(ImageAttributes, PngAndExrAttributesAreWhatOiiotoolReads) {
    if (!installed("oiiotool")) GTEST_SKIP() << "oiiotool not installed (scripts/install-deps)";
    const struct {
        const char* name;
        PixelType type;
    } cases[] = {{"h.png", PixelType::UInt16}, {"h.exr", PixelType::Half}, {"f.exr", PixelType::Float}};
    for (const auto& c : cases) {
        const std::string path = save(write_image(ramp(31, 17, 1), c.name, with(c.type, kRange)), c.name);
        const ToolRun r = run("oiiotool --info -v " + path);
        EXPECT_EQ(r.status, 0) << c.name << "\n" << r.output;
        EXPECT_NE(r.output.find("meshtex:height_max: \"0.125\"\n"), std::string::npos) << c.name << "\n" << r.output;
        EXPECT_NE(r.output.find("meshtex:height_min: \"-0.0625\"\n"), std::string::npos) << c.name << "\n"
                                                                                        << r.output;
    }
}

TEST(ImageAttributes, EveryKeyRuleIsAUsageErrorNamingTheField) {
    const std::string long_key(80, 'k');
    const Attributes wrong[] = {{{"", "v"}},          {{long_key, "v"}},       {{" lead", "v"}},
                                {{"trail ", "v"}},    {{"two  spaces", "v"}},  {{"line\nbreak", "v"}},
                                {{"del\x7f", "v"}},   {{"oiio:ColorSpace", "sRGB"}},
                                {{"k", "v"}, {"k", "w"}},
                                {{"k", std::string("a\0b", 3)}}};
    for (const char* name : {"x.png", "x.exr"})
        for (const Attributes& attributes : wrong) {
            const auto [what, parameters] = test_support::usage_error_of(
                [&] { write_image(ramp(4, 4, 1), name, with(PixelType::UInt16, attributes)); });
            EXPECT_EQ(parameters, test_support::Strings{"ImageWriteOptions::attributes"})
                << name << ": " << attributes[0].first << " -> " << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    // The limits themselves: 79 characters, Latin-1 letters, inner spaces.
    const Attributes right = {{std::string(79, 'k'), ""}, {"H\xf6he in m", "1"}, {"a b", "\xe9\n"}};
    EXPECT_NO_THROW(write_image(ramp(4, 4, 1), "x.png", with(PixelType::UInt16, right)));
}

// The encoder's CRC-32 and size for two images, recorded with the encoder
// before ImageWriteOptions::attributes existed: without attributes, not a
// byte has changed.
TEST(ImageAttributes, WithoutAttributesThePngBytesAreAsBefore) {
    const struct {
        int channels;
        PixelType type;
        const char* color_space;
        size_t size;
        uLong crc;
    } cases[] = {{1, PixelType::UInt16, "", 834, 0xfe1b6eed}, {3, PixelType::UInt8, "sRGB", 867, 0x31a4fe02}};
    for (const auto& c : cases) {
        ImageWriteOptions o = with(c.type, {});
        o.color_space = c.color_space;
        const std::string png = write_image(ramp(37, 23, c.channels), "pin.png", o);
        EXPECT_EQ(png.size(), c.size) << c.channels;
        EXPECT_EQ(crc32(0, reinterpret_cast<const Bytef*>(png.data()), uInt(png.size())), c.crc) << c.channels;
        if (installed("pngcheck")) {
            const ToolRun r = run("pngcheck " + save(png, "pin.png"));
            EXPECT_EQ(r.status, 0) << r.output;
        }
    }
}

// Attributes only add chunks: taking the tEXt chunks out gives the bytes
// written without them, and the same input gives the same bytes.
TEST(ImageAttributes, AttributesOnlyAddTextChunksDeterministically) {
    const Image img = ramp(300, 200, 3);
    const std::string plain = write_image(img, "a.png", with(PixelType::UInt8, {}));
    const std::string tagged = write_image(img, "a.png", with(PixelType::UInt8, kRange));
    EXPECT_EQ(tagged, write_image(img, "a.png", with(PixelType::UInt8, kRange)));
    std::string stripped = tagged.substr(0, 8);
    for (size_t at = 8; at + 12 <= tagged.size();) {
        const size_t size = size_t(uint8_t(tagged[at])) << 24 | size_t(uint8_t(tagged[at + 1])) << 16 |
                            size_t(uint8_t(tagged[at + 2])) << 8 | uint8_t(tagged[at + 3]);
        if (tagged.compare(at + 4, 4, "tEXt") != 0) stripped += tagged.substr(at, size + 12);
        at += size + 12;
    }
    EXPECT_EQ(stripped, plain);
    EXPECT_EQ(tagged.size(), plain.size() + 2 * 12 + 2 * 19 + 5 + 7);
    const Image exr = ramp(40, 40, 1);
    EXPECT_EQ(write_image(exr, "a.exr", with(PixelType::Half, kRange)),
              write_image(exr, "a.exr", with(PixelType::Half, kRange)));
}

// A tiled EXR (oiiotool's, since write_image writes scanlines) reads with
// its values: OpenImageIO 2.4's scanline reading of a tiled file divided by
// zero (SIGFPE), so tiled files are read whole. Sizes that are not a
// multiple of the tile leave partial tiles at the right and the bottom.
TEST(ImageAttributes, ATiledExrReads) {
    if (!installed("oiiotool")) GTEST_SKIP() << "oiiotool not installed (scripts/install-deps)";
    const std::string path = ::testing::TempDir() + "/attributes-tiled.exr";
    const ToolRun made =
        run("oiiotool --pattern constant:color=0.25,0.5,0.75 100x70 3 -d half --tile 32 32 -o " + path);
    ASSERT_EQ(made.status, 0) << made.output;
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Image image = read_image(bytes, "tiled.exr");
    ASSERT_EQ(image.width, 100);
    ASSERT_EQ(image.height, 70);
    ASSERT_EQ(image.channels, 3);
    for (int j : {0, 69})
        for (int i : {0, 99}) {
            EXPECT_EQ(image.at(i, j, 0), 0.25f);
            EXPECT_EQ(image.at(i, j, 1), 0.5f);
            EXPECT_EQ(image.at(i, j, 2), 0.75f);
        }
}

}  // namespace
}  // namespace meshtex
