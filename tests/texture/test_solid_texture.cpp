// A solid texture as meshtex-bake and meshtex-render --solid specify it:
// colour ramps in linear light, the coordinate spaces, the built-in names
// and the errors a bad specification gives.
#include <meshtex/solid.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>

namespace meshtex {
namespace {

using ::testing::HasSubstr;

// The status and message of the Error `f` throws.
std::pair<ExitStatus, std::string> error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return {e.status(), e.what()};
    }
    return {ExitStatus::Success, ""};
}

TEST(SolidTextureSpec, RampsInterpolateInLinearLight) {
    const texture::Ramp ramp = texture::parse_ramp("0:000000,1:ffffff");
    EXPECT_DOUBLE_EQ(ramp.at(0.5).x, 0.5);   // linear 0.5 is sRGB 188, not 128
    EXPECT_DOUBLE_EQ(ramp.at(-1).y, 0);
    EXPECT_DOUBLE_EQ(ramp.at(2).z, 1);
    const texture::Ramp red = texture::parse_ramp("0:#ff0000,0.5:00ff00,1:0000ff");
    EXPECT_DOUBLE_EQ(red.at(0.25).x, 0.5);
    EXPECT_DOUBLE_EQ(red.at(0.25).y, 0.5);
    EXPECT_FALSE(texture::parse_ramp("marble").empty());
}

TEST(SolidTextureSpec, NormalisedSpaceMakesTheTextureIndependentOfUnits) {
    Box3 box{{-10, 0, 0}, {10, 5, 2}};   // longest side 20
    const texture::SolidTexture normalised("x + 2*y", {}, texture::Space::Normalised, box);
    EXPECT_DOUBLE_EQ(normalised.value({-10, 0, 0}), 0);
    EXPECT_DOUBLE_EQ(normalised.value({10, 5, 0}), 1 + 2 * 0.25);
    const texture::SolidTexture object("x + 2*y", {}, texture::Space::Object, box);
    EXPECT_DOUBLE_EQ(object.value({10, 5, 0}), 20);
    EXPECT_EQ(texture::texture_expression("checker-3d"), "checker(p)");
    EXPECT_EQ(texture::texture_expression("sin(x)"), "sin(x)");
}

TEST(SolidTextureSpec, BadExpressionNamesTheColumn) {
    auto [status, message] = error_of([] { texture::SolidTexture("marble(p) + * 2", {}, texture::Space::Object, {}); });
    EXPECT_EQ(status, ExitStatus::Usage);
    EXPECT_THAT(message, HasSubstr("column 13"));
    auto [s2, m2] = error_of([] { texture::SolidTexture("marbel", {}, texture::Space::Object, {}); });
    EXPECT_EQ(s2, ExitStatus::Usage);
    EXPECT_THAT(m2, HasSubstr("column 1"));
}

TEST(SolidTextureSpec, CheckReportsWhatTheConstructorWould) {
    EXPECT_NO_THROW(texture::check_solid_texture("marble"));
    EXPECT_NO_THROW(texture::check_solid_texture("x + 2*y"));
    for (const char* bad : {"marble(p) + * 2", "marbel", "p", ""}) {
        const auto checked = error_of([&] { texture::check_solid_texture(bad); });
        EXPECT_EQ(checked.first, ExitStatus::Usage) << bad;
        EXPECT_EQ(checked, error_of([&] { texture::SolidTexture(bad, {}, texture::Space::Object, {}); })) << bad;
    }
}

TEST(SolidTextureSpec, BadRampsAreUsageErrors) {
    for (const char* bad : {"", "0:fff", "0:ffffff,0:000000", "x:ffffff", "0.5", "blue"})
        EXPECT_EQ(error_of([&] { texture::parse_ramp(bad); }).first, ExitStatus::Usage) << bad;
}

}  // namespace
}  // namespace meshtex
