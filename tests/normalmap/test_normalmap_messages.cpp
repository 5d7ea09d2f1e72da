// Option errors name the ImageOptions and MeshOptions fields they are
// about, as a library caller knows them.
#include <meshtex/normalmap.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>

namespace meshtex {
namespace {

using meshtex::test_support::Strings;
using meshtex::test_support::usage_error_of;

TEST(NormalmapMessages, OptionErrorsNameTheFields) {
    normalmap::MeshOptions mesh;
    mesh.image.bits = 12;
    EXPECT_EQ(usage_error_of([&] { normalmap::check_mesh_options(mesh); }),
              std::pair(std::string("normalmap::ImageOptions::bits must be 8, 16 or 32, not 12"),
                        Strings{"normalmap::ImageOptions::bits"}));
    mesh = {};
    mesh.padding = 5000;
    EXPECT_EQ(usage_error_of([&] { normalmap::check_mesh_options(mesh); }),
              std::pair(std::string("normalmap::MeshOptions::padding must be 0 to 4096 texels, not 5000"),
                        Strings{"normalmap::MeshOptions::padding"}));
    normalmap::ImageOptions image;
    image.channel = -1;   // a plain description names no parameter
    EXPECT_EQ(usage_error_of([&] { normalmap::check_image_options(image); }),
              std::pair(std::string("the channel must not be negative"), Strings{}));
}

}  // namespace
}  // namespace meshtex
