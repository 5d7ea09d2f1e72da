// Library messages name parameters by their C++ names; a Program shows the
// names it binds them to (its flags) and leaves the others as they are.
#include <meshtex/cli.h>

#include <gtest/gtest.h>

using namespace meshtex;

namespace {

int run(cli::Program& program, std::vector<std::string> args, const std::function<int()>& body) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return program.run(int(argv.size()), argv.data(), body);
}

// What `program` prints on standard error for a run whose body is `body`.
std::string stderr_of(cli::Program& program, const std::function<int()>& body) {
    testing::internal::CaptureStderr();
    run(program, {"meshtex-test"}, body);
    return testing::internal::GetCapturedStderr();
}

}  // namespace

TEST(ErrorParameters, NamingListsTheParametersOfTheMessage) {
    const Error plain(ExitStatus::Usage, "", "the tolerance must be a finite positive number");
    EXPECT_TRUE(plain.parameters().empty());
    Error e(ExitStatus::Usage, "", "uv::AtlasOptions::padding 9 is outside [0, uv::AtlasOptions::resolution / 8 = 2]");
    e.naming({"uv::AtlasOptions::padding"}).naming({"uv::AtlasOptions::resolution"});
    EXPECT_EQ(e.parameters(), (std::vector<std::string>{"uv::AtlasOptions::padding", "uv::AtlasOptions::resolution"}));
    EXPECT_STREQ(e.what(), "uv::AtlasOptions::padding 9 is outside [0, uv::AtlasOptions::resolution / 8 = 2]");
}

TEST(ErrorParameters, ThrownErrorsKeepTheirParameters) {
    try {
        throw Error(ExitStatus::Usage, "", "texture::parse_ramp(text) '0': empty").naming({"texture::parse_ramp(text)"});
    } catch (const Error& e) {
        EXPECT_EQ(e.parameters(), std::vector<std::string>{"texture::parse_ramp(text)"});
    }
}

TEST(ParameterNames, BoundParametersBecomeTheProgramsFlags) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"uv::AtlasOptions::resolution", "--resolution"}});
    EXPECT_EQ(program.user_message("uv::AtlasOptions::resolution 8 is outside [16, 16384]",
                                   {"uv::AtlasOptions::resolution"}),
              "--resolution 8 is outside [16, 16384]");
}

TEST(ParameterNames, UnboundParametersKeepTheLibrarysName) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"uv::AtlasOptions::resolution", "--resolution"}});
    EXPECT_EQ(program.user_message("uv::AtlasOptions::cone_degrees must be in (0, 90] degrees",
                                   {"uv::AtlasOptions::cone_degrees"}),
              "uv::AtlasOptions::cone_degrees must be in (0, 90] degrees");
}

TEST(ParameterNames, SeveralParametersInOneMessage) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"subdiv::SubdivideOptions::tolerance", "--tolerance"},
                             {"subdiv::SubdivideOptions::tolerance_relative", "--tolerance-relative"},
                             {"subdiv::SubdivideOptions::limit", "--limit"}});
    const std::vector<std::string> named{"subdiv::SubdivideOptions::tolerance",
                                         "subdiv::SubdivideOptions::tolerance_relative"};
    // tolerance is a prefix of tolerance_relative; each is replaced whole.
    EXPECT_EQ(program.user_message("subdiv::SubdivideOptions::tolerance_relative needs "
                                   "subdiv::SubdivideOptions::tolerance",
                                   named),
              "--tolerance-relative needs --tolerance");
    // Every occurrence, and only the listed parameters: limit is bound but not listed.
    EXPECT_EQ(program.user_message("subdiv::SubdivideOptions::tolerance and subdiv::SubdivideOptions::tolerance; "
                                   "subdiv::SubdivideOptions::limit",
                                   named),
              "--tolerance and --tolerance; subdiv::SubdivideOptions::limit");
}

TEST(ParameterNames, NamesMatchOnlyWhole) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"subdiv::SubdivideOptions::limit", "--limit"}, {"Boundary::None", "--boundary none"}});
    // A bound name inside a longer identifier, or after a longer qualification, is another name.
    EXPECT_EQ(program.user_message("subdiv::SubdivideOptions::limit_normals and subdiv::Boundary::None",
                                   {"subdiv::SubdivideOptions::limit", "Boundary::None"}),
              "subdiv::SubdivideOptions::limit_normals and subdiv::Boundary::None");
    EXPECT_EQ(program.user_message("(holes, or faces with Boundary::None)", {"Boundary::None"}),
              "(holes, or faces with --boundary none)");
}

TEST(ParameterNames, ProgramsBindTheirOwnNames) {
    // One library parameter, a different name in each program.
    cli::Program render("meshtex-render", "test"), other("meshtex-other", "test");
    render.bind_parameters({{"render::RenderOptions::{width,height}", "--size"}});
    other.bind_parameters({{"render::RenderOptions::{width,height}", "--resolution"}});
    const std::string message = "render::RenderOptions::{width,height} 0x0: width and height must be 1 to 16384";
    EXPECT_EQ(render.user_message(message, {"render::RenderOptions::{width,height}"}),
              "--size 0x0: width and height must be 1 to 16384");
    EXPECT_EQ(other.user_message(message, {"render::RenderOptions::{width,height}"}),
              "--resolution 0x0: width and height must be 1 to 16384");
}

TEST(ParameterNames, RunPrintsErrorsInTheProgramsNames) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"uv::AtlasOptions::resolution", "--resolution"}});
    EXPECT_EQ(stderr_of(program,
                        []() -> int {
                            throw Error(ExitStatus::Usage, "in.obj", "uv::AtlasOptions::resolution 8 is too small",
                                        "face 2")
                                .naming({"uv::AtlasOptions::resolution"});
                        }),
              "meshtex-test: error: in.obj: --resolution 8 is too small (face 2)\n");
}

TEST(ParameterNames, PrintShowsWarningsInTheProgramsNames) {
    cli::Program program("meshtex-test", "test");
    program.bind_parameters({{"subdiv::Boundary::None", "--boundary none"}});
    EXPECT_EQ(stderr_of(program,
                        [&] {
                            Diagnostics diag;
                            diag.warn("faces with subdiv::Boundary::None were left out", {"subdiv::Boundary::None"});
                            diag.warn("another warning: subdiv::Boundary::None");   // the list is per Diagnostics
                            program.print(diag, "in.obj");
                            return 0;
                        }),
              "meshtex-test: warning: in.obj: faces with --boundary none were left out\n"
              "meshtex-test: warning: in.obj: another warning: --boundary none\n");
}

TEST(ParameterNames, EveryProgramNamesTheInputFormatFlag) {
    cli::Program program("meshtex-test", "test");
    EXPECT_EQ(program.user_message("use detect_mesh_format(declared)", {"detect_mesh_format(declared)"}),
              "use --input-format");
}
