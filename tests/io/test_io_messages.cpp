// Usage errors name the argument they are about, as a library caller knows
// it (pixel_type_for_bits(bits), detect_mesh_format(declared)).
#include <meshtex/io.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>

using namespace meshtex;

namespace {

using meshtex::test_support::Strings;
using meshtex::test_support::error_of;

}  // namespace

TEST(IoMessages, PixelTypeErrorsNameTheArgument) {
    EXPECT_EQ(error_of([] { pixel_type_for_bits("exr", 8, "a normal map"); }),
              std::pair(std::string("pixel_type_for_bits(bits) 8 does not fit exr: png takes 8 or 16, exr 16 (half) or "
                                    "32, tif 8, 16 or 32"),
                        Strings{"pixel_type_for_bits(bits)"}));
    EXPECT_EQ(error_of([] { pixel_type_for_bits("bmp", 8, "a normal map"); }),
              std::pair(std::string("cannot write a normal map as 'bmp': use png, exr or tif (or "
                                    "pixel_type_for_bits(format))"),
                        Strings{"pixel_type_for_bits(format)"}));
}

TEST(IoMessages, AnUnknownMeshFormatNamesTheDeclaredArgument) {
    EXPECT_EQ(error_of([] { detect_mesh_format("????", "x.unknown", std::nullopt); }),
              std::pair(std::string("unknown mesh format (not recognised by content or extension; use "
                                    "detect_mesh_format(declared))"),
                        Strings{"detect_mesh_format(declared)"}));
}
