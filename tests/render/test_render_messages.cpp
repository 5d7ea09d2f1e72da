// Option errors name the RenderOptions and ContactSheetOptions fields they
// begin with, as a library caller knows them; plain descriptions name none.
#include <meshtex/render.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>

namespace meshtex {
namespace {

using meshtex::test_support::Strings;
using meshtex::test_support::usage_error_of;

template <class Set>
std::pair<std::string, Strings> rejection(Set set) {
    render::RenderOptions o;
    set(o);
    return usage_error_of([&] { render::check_render_options(o); });
}

TEST(RenderMessages, OptionErrorsNameTheFields) {
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.width = 0; }),
              std::pair(std::string("render::RenderOptions::{width,height} 0x512: width and height must be 1 to 16384"),
                        Strings{"render::RenderOptions::{width,height}"}));
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.framing.elevation = 100; }),
              std::pair(std::string("render::RenderOptions::framing.{azimuth,elevation} 30,100: the azimuth must be "
                                    "finite and the elevation in [-90, 90]"),
                        Strings{"render::RenderOptions::framing.{azimuth,elevation}"}));
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.framing.fov_y = 0; }),
              std::pair(std::string("render::RenderOptions::framing.fov_y 0: must lie in (0, 180) degrees"),
                        Strings{"render::RenderOptions::framing.fov_y"}));
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.samples = 3; }),
              std::pair(std::string("render::RenderOptions::samples 3: samples per pixel must be 1, 4 or 16"),
                        Strings{"render::RenderOptions::samples"}));
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.ior = 20; }),
              std::pair(std::string("render::RenderOptions::ior 20: the index of refraction must lie in [0.1, 10]"),
                        Strings{"render::RenderOptions::ior"}));
    EXPECT_EQ(rejection([](render::RenderOptions& o) { o.bump_scale = HUGE_VAL; }),
              std::pair(std::string("the bump scale must be finite"), Strings{}));
}

TEST(RenderMessages, ContactSheetErrorsNameTheFields) {
    EXPECT_EQ(usage_error_of([] { render::check_contact_sheet({}, {.views = 0}); }),
              std::pair(std::string("render::ContactSheetOptions::views 0: a contact sheet has 1 to 64 views"),
                        Strings{"render::ContactSheetOptions::views"}));
    EXPECT_EQ(usage_error_of([] { render::check_contact_sheet({}, {.views = 2, .gutter = 300}); }),
              std::pair(std::string("render::ContactSheetOptions::gutter 300: must be 0 to 256 pixels"),
                        Strings{"render::ContactSheetOptions::gutter"}));
}

}  // namespace
}  // namespace meshtex
