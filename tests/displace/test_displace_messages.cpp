// Errors about options name the DisplaceOptions fields and NormalSource
// settings they are about, as a library caller knows them.
#include <meshtex/displace.h>

#include "fixtures/error_of.h"

#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

using displace::DisplaceOptions;
using meshtex::test_support::Strings;
using meshtex::test_support::error_of;

// Default options changed by `set` (designated initializers would leave the
// sampler and subdivision members to warnings).
template <class Set>
DisplaceOptions with(Set set) {
    DisplaceOptions options;
    set(options);
    return options;
}

std::pair<std::string, Strings> rejection(const DisplaceOptions& options) {
    return error_of([&] { displace::check_displace_options(options); });
}

TEST(DisplaceMessages, OptionErrorsNameTheFields) {
    EXPECT_EQ(rejection(with([](DisplaceOptions& o) { o.scale = std::nan(""); })),
              std::pair(std::string("displace::DisplaceOptions::scale and displace::DisplaceOptions::midlevel must be "
                                    "finite"),
                        Strings{"displace::DisplaceOptions::scale", "displace::DisplaceOptions::midlevel"}));
    EXPECT_EQ(rejection(with([](DisplaceOptions& o) { o.levels = 11; })),
              std::pair(std::string("displace::DisplaceOptions::levels must be 0 to 10, not 11"),
                        Strings{"displace::DisplaceOptions::levels"}));
    EXPECT_EQ(rejection(with([](DisplaceOptions& o) { o.tolerance_relative = true; })),
              std::pair(std::string("displace::DisplaceOptions::tolerance_relative needs "
                                    "displace::DisplaceOptions::tolerance"),
                        Strings{"displace::DisplaceOptions::tolerance_relative",
                                "displace::DisplaceOptions::tolerance"}));
    EXPECT_EQ(rejection(with([](DisplaceOptions& o) { o.normals = displace::NormalSource::Mesh, o.tolerance = 0.1; })),
              std::pair(std::string("a tolerance displaces along the limit surface's normals; drop "
                                    "displace::NormalSource::Mesh"),
                        Strings{"displace::NormalSource::Mesh"}));
}

TEST(DisplaceMessages, MissingNormalsNameTheSmoothSetting) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    quad.uv = Channel{2, {0, 0, 1, 0, 1, 1, 0, 1}, {0, 1, 2, 3}};
    const Image height(2, 2, 1);
    Diagnostics diag;
    const auto [message, parameters] = error_of([&] {
        const DisplaceOptions options = with([](DisplaceOptions& o) { o.normals = displace::NormalSource::Mesh; });
        displace::displace(quad, height, options, "quad.obj", "h.png", diag);
    });
    EXPECT_EQ(message, "mesh has no normals to displace along (use displace::NormalSource::Smooth)");
    EXPECT_EQ(parameters, Strings{"displace::NormalSource::Smooth"});
}

TEST(DisplaceMessages, ScaleBeyondDoubleNamesTheScale) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    quad.uv = Channel{2, {0, 0, 1, 0, 1, 1, 0, 1}, {0, 1, 2, 3}};
    Image height(2, 2, 1);
    for (float& h : height.pixels) h = 1e30f;
    Diagnostics diag;
    const auto [message, parameters] = error_of([&] {
        displace::displace(quad, height, with([](DisplaceOptions& o) { o.scale = 1e308; }), "quad.obj", "h.png", diag);
    });
    EXPECT_EQ(message.find("displace::DisplaceOptions::scale 1e+308 moves vertex"), 0u) << message;
    EXPECT_EQ(parameters, Strings{"displace::DisplaceOptions::scale"});
}

}  // namespace
}  // namespace meshtex
