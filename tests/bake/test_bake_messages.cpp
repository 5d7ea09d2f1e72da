// Usage errors name the BakeOptions fields, the parse_ramp and SolidTexture
// arguments and the Space setting they are about, as a library caller knows
// them.
#include <meshtex/bake.h>
#include <meshtex/solid.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

using meshtex::test_support::Strings;
using meshtex::test_support::error_of;

TEST(BakeMessages, OptionErrorsNameTheFields) {
    EXPECT_EQ(error_of([] { bake::check_bake_options({.width = 0, .height = 4}); }),
              std::pair(std::string("bake::BakeOptions::{width,height} 0x4: width and height must be 1 to 16384"),
                        Strings{"bake::BakeOptions::{width,height}"}));
    EXPECT_EQ(error_of([] { bake::check_bake_options({.samples = 17}); }),
              std::pair(std::string("bake::BakeOptions::samples 17: must be 1 to 16 (an n x n grid)"),
                        Strings{"bake::BakeOptions::samples"}));
    EXPECT_EQ(error_of([] { bake::check_bake_options({.tolerance = -1}); }),
              std::pair(std::string("bake::BakeOptions::tolerance -1: must be a finite number >= 0"),
                        Strings{"bake::BakeOptions::tolerance"}));
    EXPECT_EQ(error_of([] { bake::check_bake_options({.padding = 5000}); }),
              std::pair(std::string("bake::BakeOptions::padding 5000: must be 0 to 4096 texels"),
                        Strings{"bake::BakeOptions::padding"}));
}

TEST(BakeMessages, RampAndTextureErrorsNameTheArgument) {
    EXPECT_EQ(error_of([] { texture::parse_ramp("0:ff00"); }),
              std::pair(std::string("texture::parse_ramp(text) '0:ff00': stop '0:ff00': 'ff00' is not an RRGGBB colour"),
                        Strings{"texture::parse_ramp(text)"}));
    EXPECT_EQ(error_of([] { texture::SolidTexture("marbel", {}, texture::Space::Object, {}); }),
              std::pair(std::string("texture::SolidTexture(texture) 'marbel': column 1: unknown name 'marbel'"),
                        Strings{"texture::SolidTexture(texture)"}));
}

TEST(BakeMessages, NormalisedSpaceWithoutABoxNamesTheSetting) {
    const Box3 huge{{-1e308, 0, 0}, {1e308, 0, 0}};   // its size overflows
    EXPECT_EQ(error_of([&] { texture::SolidTexture("x", {}, texture::Space::Normalised, huge); }),
              std::pair(std::string("texture::Space::Normalised needs a finite, non-empty bounding box"),
                        Strings{"texture::Space::Normalised"}));
}

}  // namespace
}  // namespace meshtex
