// The Program lifecycle: exit statuses, staged output committed only on
// success, depfiles, reports.
#include <meshtex/cli.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace meshtex;

namespace {

struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "meshtex-cli-XXXXXX").string();
        path = ::mkdtemp(pattern.data());
    }
    ~ScratchDir() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(cli::Program& program, std::vector<std::string> args, const std::function<int()>& body) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return program.run(int(argv.size()), argv.data(), body);
}

}  // namespace

TEST(Program, CommitsOutputOnlyOnSuccess) {
    ScratchDir dir;
    std::string target = dir / "out.txt";
    std::ofstream(target) << "old";
    cli::Program failing("meshtex-test", "test");
    int status = run(failing, {"meshtex-test", "-q"}, [&]() -> int {
        failing.write_file(target, "new");
        throw Error(ExitStatus::InvalidInput, "in.obj", "broken", "line 3");
    });
    EXPECT_EQ(status, 3);
    EXPECT_EQ(slurp(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1) << "temporary left behind";

    cli::Program succeeding("meshtex-test", "test");
    EXPECT_EQ(run(succeeding, {"meshtex-test"}, [&] {
                  succeeding.write_file(target, "new");
                  return 0;
              }),
              0);
    EXPECT_EQ(slurp(target), "new");
}

TEST(Program, StatusOfBodyIsReturned) {
    cli::Program program("meshtex-test", "test");
    EXPECT_EQ(run(program, {"meshtex-test"}, [] { return 1; }), 1);
}

TEST(Program, UsageErrorsExitTwo) {
    cli::Program program("meshtex-test", "test");
    bool ran = false;
    EXPECT_EQ(run(program, {"meshtex-test", "--no-such-flag"}, [&] { ran = true; return 0; }), 2);
    EXPECT_FALSE(ran);
}

TEST(Program, HelpAndVersionExitZeroWithoutRunning) {
    for (const char* flag : {"--help", "--version"}) {
        cli::Program program("meshtex-test", "test");
        bool ran = false;
        testing::internal::CaptureStdout();
        EXPECT_EQ(run(program, {"meshtex-test", flag}, [&] { ran = true; return 0; }), 0);
        std::string out = testing::internal::GetCapturedStdout();
        EXPECT_FALSE(ran);
        EXPECT_FALSE(out.empty());
    }
}

TEST(Program, InternalErrorsExitSeventy) {
    cli::Program program("meshtex-test", "test");
    EXPECT_EQ(run(program, {"meshtex-test", "-q"}, []() -> int { throw std::logic_error("bug"); }), 70);
}

TEST(Program, DepfileNamesOutputsAndInputs) {
    ScratchDir dir;
    std::string input = dir / "in put.obj", output = dir / "out.ply", depfile = dir / "out.d";
    std::ofstream(input) << "v 0 0 0\n";
    cli::Program program("meshtex-test", "test");
    ASSERT_EQ(run(program, {"meshtex-test", "--depfile", depfile}, [&] {
                  EXPECT_EQ(program.read_file(input), "v 0 0 0\n");
                  program.write_file(output, "x");
                  return 0;
              }),
              0);
    std::string escaped = input;
    escaped.replace(escaped.find(' '), 1, "\\ ");
    EXPECT_EQ(slurp(depfile), output + ": " + escaped + "\n\n" + escaped + ":\n");
}

TEST(Program, DepfileTargetNamesStandardOutput) {
    ScratchDir dir;
    std::string input = dir / "in.obj", depfile = dir / "info.d";
    std::ofstream(input) << "v 0 0 0\n";
    cli::Program program("meshtex-test", "test");
    ASSERT_EQ(run(program, {"meshtex-test", "-q", "--depfile", depfile, "--depfile-target", "info.txt"}, [&] {
                  program.read_file(input);
                  program.write_file("-", "");
                  return 0;
              }),
              0);
    EXPECT_EQ(slurp(depfile), "info.txt: " + input + "\n\n" + input + ":\n");
}

TEST(Program, DepfileWithoutTargetIsUsageError) {
    ScratchDir dir;
    std::string depfile = dir / "info.d";
    cli::Program program("meshtex-test", "test");
    EXPECT_EQ(run(program, {"meshtex-test", "-q", "--depfile", depfile}, [&] {
                  program.write_file("-", "");
                  return 0;
              }),
              2);
    EXPECT_FALSE(std::filesystem::exists(depfile));
}

TEST(DepfileText, EscapesForMakeAndAddsPhonyRules) {
    EXPECT_EQ(cli::depfile_text({"out dir/a.ply"}, {"my $x#1.obj", "-", "t.png", "my $x#1.obj"}),
              "out\\ dir/a.ply: my\\ $$x\\#1.obj t.png\n\nmy\\ $$x\\#1.obj:\n\nt.png:\n");
    EXPECT_EQ(cli::depfile_text({"a", "b"}, {}), "a b:\n");
}

TEST(Program, ReportHasStatusStagesAndFigures) {
    ScratchDir dir;
    std::string report = dir / "r.json";
    cli::Program program("meshtex-test", "test");
    ASSERT_EQ(run(program, {"meshtex-test", "--report", report, "--threads", "2"}, [&] {
                  cli::Stage stage(program, "work");
                  program.report().set("/error/max", 0.25);
                  return 0;
              }),
              0);
    std::string text = slurp(report);
    EXPECT_NE(text.find("\"tool\": \"meshtex-test\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"threads\": 2"), std::string::npos) << text;
    EXPECT_NE(text.find("\"max\": 0.25"), std::string::npos) << text;
    EXPECT_NE(text.find("\"wall_seconds\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"exit_status\": 0"), std::string::npos) << text;
}

TEST(Program, MissingInputIsInvalidInput) {
    cli::Program program("meshtex-test", "test");
    testing::internal::CaptureStderr();
    EXPECT_EQ(run(program, {"meshtex-test"}, [&] {
                  program.read_file("/no/such/file.obj");
                  return 0;
              }),
              3);
    std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "meshtex-test: error: /no/such/file.obj: cannot open: No such file or directory\n");
}

TEST(JsonObject, SummaryLinesFlattenEachSectionsFigures) {
    cli::JsonObject j;
    j.set("/tool", "meshtex-test");   // not a section: no line
    j.set("/atlas/charts", size_t(49));
    j.set("/atlas/stretch/l2", 1.0000000000000002);
    j.set("/atlas/kind", "lscm");
    j.set("/atlas/valid", true);
    j.set("/atlas/box", std::vector<double>{0.25, 1});
    j.set("/atlas/names", std::vector<std::string>{"a", "b"});   // names stay in the report file
    j.set("/counts/faces", size_t(12));
    EXPECT_EQ(j.summary_lines(), (std::vector<std::string>{
                                     "atlas: charts 49, stretch.l2 1, kind lscm, valid true, box 0.25,1",
                                     "counts: faces 12"}));
}

TEST(JsonObject, NonFiniteNumbersBecomeNull) {
    cli::JsonObject j;
    j.set("/a", std::nan(""));
    j.set("/b/c", 1.5);
    EXPECT_EQ(j.dump(), "{\n  \"a\": null,\n  \"b\": {\n    \"c\": 1.5\n  }\n}\n");
}
