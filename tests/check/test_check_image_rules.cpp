// The image rules of meshtex-check on images built here: each rule on one
// that triggers it and one that does not, with the pointer to the first
// offending texel.
#include <meshtex/check.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace meshtex;


namespace {

ImageSourceFormat eight_bit() { return {8, false, "", false}; }

check::FileReport run(const Image& image, const std::string& name, ImageSourceFormat source = eight_bit(),
                      check::Settings settings = {}, const Mesh* layout = nullptr) {
    return check::check_image(image, source, name, settings, layout);
}

std::vector<std::string> pointers(const check::FileReport& r, const std::string& code) {
    std::vector<std::string> out;
    for (const check::Finding& f : r.findings)
        if (f.code == code) {
            out.push_back(f.pointer);
            EXPECT_EQ(f.severity, check::find_rule(code)->severity);
        }
    return out;
}

using Pointers = std::vector<std::string>;

Image flat_normal_map(int w, int h) {
    Image image(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.at(x, y, 0) = 0.5f, image.at(x, y, 1) = 0.5f, image.at(x, y, 2) = 1.0f;
    return image;
}

}  // namespace

TEST(CheckImage, RolesFromNames) {
    EXPECT_EQ(check::image_role_for("maps/rock_Normal.png"), check::ImageRole::Normal);
    EXPECT_EQ(check::image_role_for("rock_n.png"), check::ImageRole::Normal);
    EXPECT_EQ(check::image_role_for("bumps.png"), check::ImageRole::Height);
    EXPECT_EQ(check::image_role_for("BaseColor.exr"), check::ImageRole::Color);
    EXPECT_EQ(check::image_role_for("normal/rock.png"), check::ImageRole::Unknown);   // the file's name only
}

TEST(CheckImage, NonFiniteTexels) {
    Image image(8, 4, 1);
    image.at(3, 2, 0) = NAN;
    image.at(5, 3, 0) = INFINITY;
    const check::FileReport r = run(image, "mask.exr");
    EXPECT_EQ(pointers(r, "IMAGE_NON_FINITE"), Pointers{"/texels/3/2"});
    EXPECT_NE(r.findings[0].message.find("2 texel values"), std::string::npos) << r.findings[0].message;
    EXPECT_EQ(pointers(run(Image(8, 4, 1), "mask.exr"), "IMAGE_NON_FINITE"), Pointers{});
}

TEST(CheckImage, SizeLimitAndPowerOfTwo) {
    check::Settings small;
    small.thresholds.max_image_size = 8;
    EXPECT_EQ(pointers(run(Image(16, 8, 1), "a.png", eight_bit(), small), "IMAGE_TOO_LARGE"), Pointers{""});
    EXPECT_EQ(pointers(run(Image(8, 8, 1), "a.png", eight_bit(), small), "IMAGE_TOO_LARGE"), Pointers{});
    EXPECT_EQ(pointers(run(Image(12, 8, 1), "a.png"), "IMAGE_NOT_POWER_OF_TWO"), Pointers{""});
    EXPECT_EQ(pointers(run(Image(16, 8, 1), "a.png"), "IMAGE_NOT_POWER_OF_TWO"), Pointers{});
}

TEST(CheckImage, HeightMapDepthAndSrgbTagOnData) {
    EXPECT_EQ(pointers(run(Image(4, 4, 1), "height.png"), "IMAGE_HEIGHT_LOW_BIT_DEPTH"), Pointers{""});
    EXPECT_EQ(pointers(run(Image(4, 4, 1), "height.png", {16, false, "", false}), "IMAGE_HEIGHT_LOW_BIT_DEPTH"), Pointers{});
    EXPECT_EQ(pointers(run(Image(4, 4, 1), "albedo.png"), "IMAGE_HEIGHT_LOW_BIT_DEPTH"), Pointers{});
    const ImageSourceFormat tagged{8, false, "sRGB", true};
    EXPECT_EQ(pointers(run(flat_normal_map(4, 4), "rock_normal.png", tagged), "IMAGE_DATA_SRGB"), Pointers{""});
    EXPECT_EQ(pointers(run(flat_normal_map(4, 4), "rock_normal.png"), "IMAGE_DATA_SRGB"), Pointers{});
    EXPECT_EQ(pointers(run(Image(4, 4, 3), "rock_albedo.png", tagged), "IMAGE_DATA_SRGB"), Pointers{});
    // The role flag overrides the name.
    check::Settings data;
    data.image_role = check::ImageRole::Data;
    EXPECT_EQ(pointers(run(Image(4, 4, 3), "rock_albedo.png", tagged, data), "IMAGE_DATA_SRGB"), Pointers{""});
}

TEST(CheckImage, NormalMapTexels) {
    EXPECT_TRUE(run(flat_normal_map(8, 8), "normal.png").findings.empty());
    Image image = flat_normal_map(8, 8);
    image.at(6, 1, 2) = 0.5f;   // decodes to (0, 0, 0): no direction at all
    image.at(2, 5, 2) = 0.2f;   // (0, 0, -0.6): into the surface, and short
    const check::FileReport r = run(image, "normal.png");
    EXPECT_EQ(pointers(r, "IMAGE_NORMAL_NOT_UNIT"), Pointers{"/texels/6/1"});
    EXPECT_EQ(pointers(r, "IMAGE_NORMAL_NEGATIVE_Z"), Pointers{"/texels/2/5"});
    // A float map holding the vectors themselves is read as such.
    Image raw(2, 1, 3);
    raw.at(0, 0, 2) = 1, raw.at(1, 0, 0) = -1;
    EXPECT_TRUE(run(raw, "normal.exr", {32, true, "", false}).findings.empty());
}

TEST(CheckImage, UnpaddedGutterAroundTheLayout) {
    // One quad over UV [0.25, 0.75]^2 of a 16 x 16 map: texels 4..11 inside.
    Mesh layout;
    layout.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    layout.add_face({0, 1, 2, 3});
    layout.uv.values = {0.25, 0.25, 0.75, 0.25, 0.75, 0.75, 0.25, 0.75};
    layout.uv.indices = {0, 1, 2, 3};
    Image image(16, 16, 1);
    for (int y = 4; y < 12; ++y)
        for (int x = 4; x < 12; ++x) image.at(x, y, 0) = 1;
    const check::FileReport bare = run(image, "albedo.png", eight_bit(), {}, &layout);
    EXPECT_EQ(pointers(bare, "IMAGE_UNPADDED"), Pointers{"/texels/2/2"});
    // 12^2 - 8^2 gutter texels within 2 of the chart, all background.
    EXPECT_NE(bare.findings[0].message.find("80 gutter texels"), std::string::npos) << bare.findings[0].message;
    for (int y = 2; y < 14; ++y)
        for (int x = 2; x < 14; ++x) image.at(x, y, 0) = 1;   // padded by two texels
    EXPECT_EQ(pointers(run(image, "albedo.png", eight_bit(), {}, &layout), "IMAGE_UNPADDED"), Pointers{});
    EXPECT_EQ(pointers(run(image, "albedo.png"), "IMAGE_UNPADDED"), Pointers{});   // no layout: not run
}

TEST(CheckImage, UnreadableFile) {
    const Error error(ExitStatus::InvalidInput, "x.png", "not a PNG file", "byte 0");
    const check::FileReport r = check::unreadable_file("x.png", error, check::Subject::Image, {});
    EXPECT_EQ(pointers(r, "IMAGE_UNREADABLE"), Pointers{""});
    EXPECT_EQ(r.unreadable_status, 3);
    EXPECT_EQ(r.findings[0].message, "not a PNG file (byte 0)");
}
