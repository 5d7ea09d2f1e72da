// A run over files: expand_assets' order and filtering, check_files' fan-out
// (reports in path order whatever the thread count, every read through the
// caller, read errors as findings) and the run's exit status.
#include <meshtex/check.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

using namespace meshtex;
namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::string> kFiles = {
    {"cube.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"},
    {"tie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n"},
    {"broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n"},
};

std::string read_known(const std::string& path) {
    auto it = kFiles.find(path);
    if (it == kFiles.end()) throw Error(ExitStatus::InvalidInput, path, "no such file");
    return it->second;
}

}  // namespace

TEST(CheckFiles, ReportsInPathOrderForAnyThreadCount) {
    const std::vector<std::string> paths = {"tie.obj", "missing.png", "cube.obj", "broken.obj", "tie.obj"};
    check::Settings settings;
    std::vector<std::string> outputs;
    for (int threads : {1, 2, 4}) {
        set_thread_count(threads);
        std::vector<std::string> read;
        const auto reports = check::check_files(paths, settings, nullptr, [&](const std::string& path) {
            read.push_back(path);   // the lock makes this safe
            return read_known(path);
        });
        ASSERT_EQ(reports.size(), paths.size());
        for (size_t i = 0; i < paths.size(); ++i) EXPECT_EQ(reports[i].file, paths[i]);
        EXPECT_EQ(read.size(), paths.size());
        EXPECT_EQ(reports[1].findings.at(0).code, "IMAGE_UNREADABLE");
        EXPECT_EQ(reports[3].findings.at(0).code, "MESH_UNREADABLE");
        EXPECT_EQ(reports[3].unreadable_status, int(ExitStatus::InvalidInput));
        EXPECT_EQ(check::exit_status(reports, settings), int(ExitStatus::InvalidInput));
        outputs.push_back(check::json_report(reports, settings, "test"));
    }
    set_thread_count(0);
    EXPECT_EQ(outputs[0], outputs[1]);
    EXPECT_EQ(outputs[0], outputs[2]);
}

TEST(CheckFiles, ExitStatusAndTotals) {
    check::Settings settings;
    auto reports = check::check_files({"cube.obj", "tie.obj"}, settings, nullptr, read_known);
    EXPECT_EQ(check::exit_status(reports, settings), 0);   // warnings only
    settings.fail_on = check::Severity::Warning;
    EXPECT_EQ(check::exit_status(reports, settings), int(ExitStatus::ProblemsFound));
    const check::SeverityCounts total = check::total_counts(reports);
    EXPECT_EQ(total[check::Severity::Warning], reports[0].count(check::Severity::Warning) +
                                                   reports[1].count(check::Severity::Warning));
    EXPECT_EQ(total.total(), reports[0].counts.total() + reports[1].counts.total());
}

TEST(CheckFiles, ExpandAssetsSortsDirectoriesAndKeepsMeshesAndImages) {
    const fs::path dir = fs::path(::testing::TempDir()) / "meshtex-expand-assets";
    fs::remove_all(dir);
    fs::create_directories(dir / "sub");
    for (const char* name : {"b.obj", "a.png", "notes.txt", "sub/c.ply"}) std::ofstream(dir / name) << "x";
    EXPECT_EQ(check::expand_assets({"z.obj", dir.string()}, true),
              (std::vector<std::string>{"z.obj", (dir / "a.png").string(), (dir / "b.obj").string(),
                                        (dir / "sub/c.ply").string()}));
    try {
        check::expand_assets({dir.string()}, false);
        FAIL() << "a directory without recursive";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
    }
    fs::remove_all(dir);
}
