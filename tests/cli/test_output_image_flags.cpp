// The output image flags shared by meshtex-render, meshtex-bake and
// meshtex-normalmap: the forms --size accepts and the messages it gives,
// and the encoding --image-format, --bits and the content choose.
#include <meshtex/cli.h>

#include <gtest/gtest.h>

#include <string>
#include <utility>

using namespace meshtex;
using cli::ImageContent;
using cli::SizeSyntax;

namespace {

// The status and message of the Error `f` throws.
template <class F>
std::pair<ExitStatus, std::string> error_of(F f) {
    try {
        f();
    } catch (const Error& e) {
        return {e.status(), e.what()};
    }
    return {ExitStatus::Success, ""};
}

void expect_size(std::string_view text, SizeSyntax syntax, int width, int height) {
    const cli::ImageSize size = cli::parse_size(text, syntax);
    EXPECT_EQ(size.width, width) << text;
    EXPECT_EQ(size.height, height) << text;
}

TEST(ParseSize, WidthByHeightWithEitherX) {
    for (SizeSyntax syntax : {SizeSyntax::WidthByHeight, SizeSyntax::SideOrWidthByHeight}) {
        expect_size("512x256", syntax, 512, 256);
        expect_size("64X48", syntax, 64, 48);
        // Only the form is checked here; the range is the library's.
        expect_size("0x4", syntax, 0, 4);
        expect_size("-3x2", syntax, -3, 2);
    }
}

TEST(ParseSize, ASingleSideOnlyWhereTheProgramTakesOne) {
    expect_size("1024", SizeSyntax::SideOrWidthByHeight, 1024, 1024);
    EXPECT_EQ(error_of([] { cli::parse_size("1024", SizeSyntax::WidthByHeight); }),
              std::make_pair(ExitStatus::Usage, std::string("--size '1024': expected WIDTHxHEIGHT, e.g. 512x512")));
}

TEST(ParseSize, MalformedSizesAreUsageErrorsInEachProgramsWords) {
    for (const char* bad : {"", "x", "4x", "x4", "4x4x4", "abc", " 4x4", "4x4 ", "4.5x4", "1e2x3", "4,4"}) {
        EXPECT_EQ(error_of([&] { cli::parse_size(bad, SizeSyntax::WidthByHeight); }),
                  std::make_pair(ExitStatus::Usage,
                                 "--size '" + std::string(bad) + "': expected WIDTHxHEIGHT, e.g. 512x512"));
        EXPECT_EQ(error_of([&] { cli::parse_size(bad, SizeSyntax::SideOrWidthByHeight); }),
                  std::make_pair(ExitStatus::Usage, "--size '" + std::string(bad) +
                                                        "': expected W or WxH, e.g. 1024 or 2048x1024"));
    }
    EXPECT_EQ(error_of([] { cli::parse_size("12a", SizeSyntax::SideOrWidthByHeight); }).first, ExitStatus::Usage);
}

TEST(ImageEncoding, FormatFromTheFlagElseTheName) {
    EXPECT_EQ(cli::image_encoding("out.png", "", 0, ImageContent::Data, "a map").format, "png");
    EXPECT_EQ(cli::image_encoding("out.TIFF", "", 0, ImageContent::Data, "a map").format, "tif");
    EXPECT_EQ(cli::image_encoding("-", "tiff", 0, ImageContent::Data, "a map").format, "tif");
    EXPECT_EQ(cli::image_encoding("out.png", "exr", 0, ImageContent::Data, "a map").format, "exr");
    const std::string to_stdout = "standard output has no name to take the image format from: give -o FILE.png "
                                  "(or .exr, .tif) or --image-format png";
    EXPECT_EQ(error_of([] { cli::image_encoding("-", "", 0, ImageContent::Data, "a map"); }),
              std::make_pair(ExitStatus::Usage, to_stdout));
    EXPECT_EQ(error_of([] { cli::image_encoding("out", "", 8, ImageContent::Colour, "a map"); }),
              std::make_pair(ExitStatus::Usage,
                             std::string("'out' has no image extension: name it .png, .exr or .tif, or give "
                                         "--image-format")));
}

TEST(ImageEncoding, DefaultDepthIsHalfForExrAndEightBitsElsewhere) {
    const cli::ImageEncoding exr = cli::image_encoding("a.exr", "", 0, ImageContent::Data, "a map");
    EXPECT_EQ(exr.bits, 16);
    EXPECT_EQ(exr.write.type, PixelType::Half);
    const cli::ImageEncoding png = cli::image_encoding("a.png", "", 0, ImageContent::Data, "a map");
    EXPECT_EQ(png.bits, 8);
    EXPECT_EQ(png.write.type, PixelType::UInt8);
    EXPECT_EQ(cli::image_encoding("a.png", "", 16, ImageContent::Data, "a map").write.type, PixelType::UInt16);
    EXPECT_EQ(cli::image_encoding("a.tif", "", 32, ImageContent::Data, "a map").write.type, PixelType::Float);
    EXPECT_EQ(cli::image_encoding("a.exr", "", 32, ImageContent::Data, "a map").write.type, PixelType::Float);
}

TEST(ImageEncoding, ColourIsSrgbInIntegerFilesAndLinearInFloatOnes) {
    const cli::ImageEncoding png = cli::image_encoding("a.png", "", 16, ImageContent::Colour, "a map");
    EXPECT_TRUE(png.srgb);
    EXPECT_EQ(png.write.color_space, "sRGB");
    for (auto [name, bits] : {std::pair{"a.exr", 0}, {"a.exr", 32}, {"a.tif", 32}}) {
        const cli::ImageEncoding linear = cli::image_encoding(name, "", bits, ImageContent::Colour, "a map");
        EXPECT_FALSE(linear.srgb) << name << " " << bits;
        EXPECT_EQ(linear.write.color_space, "linear") << name << " " << bits;
    }
    for (const char* name : {"a.png", "a.exr", "a.tif"}) {
        const cli::ImageEncoding data = cli::image_encoding(name, "", 0, ImageContent::Data, "a map");
        EXPECT_FALSE(data.srgb) << name;
        EXPECT_EQ(data.write.color_space, "Raw") << name;
    }
}

// io's messages name pixel_type_for_bits's arguments; a program binds them
// to --image-format and --bits (bake, normalmap).
TEST(ImageEncoding, FormatsAndDepthsItCannotWriteAreUsageErrors) {
    EXPECT_EQ(error_of([] { cli::image_encoding("a.jpg", "", 0, ImageContent::Data, "a normal map"); }),
              std::make_pair(ExitStatus::Usage,
                             std::string("cannot write a normal map as 'jpg': use png, exr or tif (or "
                                         "pixel_type_for_bits(format))")));
    // --image-format is taken as given here, not case-folded.
    EXPECT_EQ(error_of([] { cli::image_encoding("-", "PNG", 0, ImageContent::Data, "a map"); }).first,
              ExitStatus::Usage);
    EXPECT_EQ(error_of([] { cli::image_encoding("a.exr", "", 8, ImageContent::Data, "a map"); }),
              std::make_pair(ExitStatus::Usage,
                             std::string("pixel_type_for_bits(bits) 8 does not fit exr: png takes 8 or 16, exr 16 (half) or 32, tif 8, "
                                         "16 or 32")));
    EXPECT_EQ(error_of([] { cli::image_encoding("a.png", "", 32, ImageContent::Colour, "a map"); }).first,
              ExitStatus::Usage);
}

TEST(PreviewEncoding, LinearFloatFormatsAndEightBitSrgbOtherwise) {
    const cli::ImageEncoding exr = cli::preview_encoding("a.exr", "");
    EXPECT_EQ(exr.write.type, PixelType::Half);
    EXPECT_EQ(exr.write.color_space, "linear");
    EXPECT_FALSE(exr.srgb);
    for (const char* name : {"a.hdr", "a.pfm"}) {
        const cli::ImageEncoding f = cli::preview_encoding(name, "");
        EXPECT_EQ(f.write.type, PixelType::Float) << name;
        EXPECT_FALSE(f.srgb) << name;
    }
    for (const char* name : {"a.png", "a.jpg", "a.tif", "a.bmp"}) {
        const cli::ImageEncoding srgb = cli::preview_encoding(name, "");
        EXPECT_EQ(srgb.write.type, PixelType::UInt8) << name;
        EXPECT_EQ(srgb.write.color_space, "sRGB") << name;
        EXPECT_TRUE(srgb.srgb) << name;
    }
}

TEST(PreviewEncoding, ImageFormatIsReadAsAnExtension) {
    EXPECT_EQ(cli::preview_encoding("-", "EXR").format, "exr");
    EXPECT_EQ(cli::preview_encoding("-", "tiff").format, "tif");
    EXPECT_EQ(cli::preview_encoding("a.exr", "png").format, "png");
    EXPECT_EQ(error_of([] { cli::preview_encoding("-", ""); }).second.substr(0, 40),
              "standard output has no name to take the ");
}

}  // namespace
