// Choice flags built from the enums' name tables, and the tables themselves:
// every name parses to its value, name() gives a value's first name, and no
// name is given twice.
#include <meshtex/bake.h>
#include <meshtex/check.h>
#include <meshtex/cli.h>
#include <meshtex/displace.h>
#include <meshtex/normalmap.h>
#include <meshtex/solid.h>
#include <meshtex/subdiv.h>
#include <meshtex/texture.h>
#include <meshtex/uv.h>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <set>

using namespace meshtex;

namespace {

template <class T, size_t N>
void expect_consistent(const NamedValue<T> (&table)[N], std::string_view (*name)(T),
                       std::optional<T> (*parse)(std::string_view)) {
    std::set<std::string_view> names;
    for (const NamedValue<T>& entry : table) {
        EXPECT_TRUE(names.insert(entry.name).second) << entry.name << " is given twice";
        EXPECT_EQ(parse(entry.name), entry.value) << entry.name;
        EXPECT_EQ(name(entry.value), name_in(std::span(table), entry.value)) << entry.name;
        EXPECT_EQ(parse(name(entry.value)), entry.value) << entry.name;
    }
    EXPECT_EQ(parse("no such name"), std::nullopt);
}

int parse_flags(cli::Program& program, std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return program.run(int(argv.size()), argv.data(), [] { return 0; });
}

}  // namespace

TEST(NameTables, EveryTableRoundTrips) {
    expect_consistent(texture::kFilterNames, texture::name, texture::parse_filter);
    expect_consistent(texture::kWrapNames, texture::name, texture::parse_wrap);
    expect_consistent(texture::kMipFilterNames, texture::name, texture::parse_mip_filter);
    expect_consistent(texture::kSpaceNames, texture::name, texture::parse_space);
    expect_consistent(bake::kGutterNames, bake::name, bake::parse_gutter);
    expect_consistent(displace::kNormalSourceNames, displace::name, displace::parse_normal_source);
    expect_consistent(subdiv::kSchemeNames, subdiv::name, subdiv::parse_scheme);
    expect_consistent(subdiv::kBoundaryNames, subdiv::name, subdiv::parse_boundary);
    expect_consistent(subdiv::kUvInterpolationNames, subdiv::name, subdiv::parse_uv_interpolation);
    expect_consistent(subdiv::kTriangleRuleNames, subdiv::name, subdiv::parse_triangle_rule);
    expect_consistent(uv::kVModeNames, uv::name, uv::parse_v_mode);
    expect_consistent(uv::kProfileSmoothingNames, uv::name, uv::parse_profile_smoothing);
    expect_consistent(uv::kProjectionNames, uv::name, uv::parse_projection);
    expect_consistent(normalmap::kFilterNames, normalmap::name, normalmap::parse_filter);
    expect_consistent(normalmap::kWrapNames, normalmap::name, normalmap::parse_wrap);
    expect_consistent(normalmap::kYAxisNames, normalmap::name, normalmap::parse_y_axis);
    expect_consistent(normalmap::kSpaceNames, normalmap::name, normalmap::parse_space);
    expect_consistent(normalmap::kBitangentNames, normalmap::name, normalmap::parse_bitangent);
    expect_consistent(check::kSeverityNames, check::name, check::parse_severity);
    expect_consistent(check::kImageRoleNames, check::name, check::parse_image_role);
    EXPECT_EQ(texture::name(texture::Space::Normalised), "normalised");   // the first of its two names
    EXPECT_EQ(texture::parse_space("normalized"), texture::Space::Normalised);
    EXPECT_EQ(parse_in<Vec3>(kAxisNames, "z"), (Vec3{0, 0, 1}));
}

TEST(ChoiceFlag, StoresTheNamedValueAndListsTheNamesSortedWithTheDefault) {
    cli::Program program("meshtex-test", "choices");
    texture::Filter filter = texture::Filter::Bilinear;
    cli::add_choice(program.app(), "--filter", filter, texture::kFilterNames, "Sampling");
    const std::string help = program.app().help();
    EXPECT_NE(help.find("--filter TEXT:{bicubic,bilinear,nearest}=bilinear"), std::string::npos) << help;
    EXPECT_EQ(parse_flags(program, {"meshtex-test", "--filter", "bicubic"}), 0);
    EXPECT_EQ(filter, texture::Filter::Bicubic);
}

TEST(ChoiceFlag, KeepsTheValueWithoutTheFlagAndRejectsOtherNames) {
    cli::Program program("meshtex-test", "choices");
    texture::Space space = texture::Space::World;
    cli::add_choice(program.app(), "--space", space, texture::kSpaceNames, "Space");
    EXPECT_EQ(parse_flags(program, {"meshtex-test"}), 0);
    EXPECT_EQ(space, texture::Space::World);
    EXPECT_EQ(parse_flags(program, {"meshtex-test", "--space", "normalized"}), 0);
    EXPECT_EQ(space, texture::Space::Normalised);
    cli::Program strict("meshtex-test", "choices");
    cli::add_choice(strict.app(), "--space", space, texture::kSpaceNames, "Space");
    EXPECT_EQ(parse_flags(strict, {"meshtex-test", "--space", "galactic"}), int(ExitStatus::Usage));
}
