// Errors and warnings about options name the SubdivideOptions fields (and
// the Boundary setting) they are about, as a library caller knows them.
#include <meshtex/subdiv.h>

#include <gtest/gtest.h>

namespace meshtex {
namespace {

// The message and parameters of the Error check_subdivide_options throws.
std::pair<std::string, std::vector<std::string>> rejection(const subdiv::SubdivideOptions& options) {
    try {
        subdiv::check_subdivide_options(options);
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
        return {e.what(), e.parameters()};
    }
    return {};
}

using namespace std::string_literals;
using Strings = std::vector<std::string>;

TEST(SubdivideMessages, OptionErrorsNameTheFields) {
    EXPECT_EQ(rejection({.levels = 11}),
              std::pair("subdiv::SubdivideOptions::levels must be 0 to 10, not 11"s,
                        Strings{"subdiv::SubdivideOptions::levels"}));
    EXPECT_EQ(rejection({.limit_normals = true}),
              std::pair("limit normals need subdiv::SubdivideOptions::limit or subdiv::SubdivideOptions::tolerance"s,
                        Strings{"subdiv::SubdivideOptions::limit", "subdiv::SubdivideOptions::tolerance"}));
    EXPECT_EQ(rejection({.tolerance_relative = true}),
              std::pair("subdiv::SubdivideOptions::tolerance_relative needs subdiv::SubdivideOptions::tolerance"s,
                        Strings{"subdiv::SubdivideOptions::tolerance_relative",
                                "subdiv::SubdivideOptions::tolerance"}));
    EXPECT_EQ(rejection({.limit = true, .tolerance = 0.1}),
              std::pair("subdiv::SubdivideOptions::tolerance output already lies on the limit surface; "
                        "drop subdiv::SubdivideOptions::limit"s,
                        Strings{"subdiv::SubdivideOptions::tolerance", "subdiv::SubdivideOptions::limit"}));
    // A plain description names no parameter.
    EXPECT_EQ(rejection({.tolerance = -1}), std::pair("the tolerance must be a finite positive number"s, Strings{}));
}

TEST(SubdivideMessages, LimitOnANonManifoldEdgeNamesLimit) {
    Mesh fin;   // three triangles on the edge (0, 1)
    fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    fin.add_face({0, 1, 2}), fin.add_face({1, 0, 3}), fin.add_face({0, 1, 4});
    Diagnostics diag;
    try {
        subdiv::subdivide(fin, {.limit = true}, "fin.obj", diag);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Unsupported);
        EXPECT_EQ(std::string(e.what()).find("subdiv::SubdivideOptions::limit is not supported"), 0u) << e.what();
        EXPECT_EQ(e.parameters(), Strings{"subdiv::SubdivideOptions::limit"});
    }
}

TEST(SubdivideMessages, FacesWithoutALimitNameBoundaryNone) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    Diagnostics diag;
    subdiv::subdivide(quad, {.boundary = subdiv::Boundary::None, .tolerance = 0.01}, "quad.obj", diag);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_EQ(diag.warnings[0],
              "1 faces have no limit surface (holes, or boundary faces with subdiv::Boundary::None) and were left out");
    EXPECT_EQ(diag.parameters, Strings{"subdiv::Boundary::None"});
}

}  // namespace
}  // namespace meshtex
