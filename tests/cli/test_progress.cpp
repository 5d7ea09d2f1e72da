// The progress bar's line at given terminal widths, the --progress=json
// line, and what a Progress prints in each mode (standard error captured).
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <algorithm>

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace meshtex;

TEST(ProgressBarLine, HasStagePercentageAndEstimate) {
    const std::string line = cli::progress_bar_line("meshtex-subdivide", "subdivide", 42, 100, 4.2, 80);
    EXPECT_EQ(line, "meshtex-subdivide: subdivide [############                  ]  42% ETA 6s");
    EXPECT_LE(line.size(), 79u);
}

TEST(ProgressBarLine, FitsNarrowTerminals) {
    for (int width : {120, 80, 60, 40, 30, 20, 12}) {
        const std::string line = cli::progress_bar_line("meshtex-render", "render", 500, 1000, 10, width);
        EXPECT_LE(int(line.size()), std::max(width - 1, 10)) << width << ": " << line;
        EXPECT_NE(line.find(width >= 20 ? "50%" : "50"), std::string::npos) << width << ": " << line;
    }
    // The bar is dropped before the percentage.
    EXPECT_EQ(cli::progress_bar_line("meshtex-render", "render", 500, 1000, 10, 40),
              "meshtex-render: render  50% ETA 10s");
}

TEST(ProgressBarLine, EstimatesInMinutesAndHours) {
    EXPECT_NE(cli::progress_bar_line("p", "s", 1, 10, 20, 80).find("ETA 3m00s"), std::string::npos);
    EXPECT_NE(cli::progress_bar_line("p", "s", 1, 100, 100, 80).find("ETA 2h45m"), std::string::npos);
    EXPECT_EQ(cli::progress_bar_line("p", "s", 0, 100, 1, 80).find("ETA"), std::string::npos);   // nothing to go on
    EXPECT_EQ(cli::progress_bar_line("p", "s", 100, 100, 1, 80).find("ETA"), std::string::npos);
}

TEST(ProgressBarLine, UnknownTotalShowsTheCount) {
    EXPECT_EQ(cli::progress_bar_line("meshtex-info", "read", 65536, 0, 2, 80), "meshtex-info: read 65536 2s");
    EXPECT_EQ(cli::progress_bar_line("meshtex-convert", "encode", 0, 0, 3, 80), "meshtex-convert: encode 3s");
}

TEST(ProgressJsonLine, HasTheDocumentedFields) {
    EXPECT_EQ(cli::progress_json_line("meshtex-bake", "bake", "", 1, 4, 0.5),
              "{\"program\": \"meshtex-bake\", \"stage\": \"bake\", \"done\": 1, \"total\": 4, \"fraction\": 0.2500, "
              "\"elapsed_seconds\": 0.500}\n");
    EXPECT_EQ(cli::progress_json_line("p", "read", "a \"b\".obj", 0, 0, 0),
              "{\"program\": \"p\", \"stage\": \"read\", \"file\": \"a \\\"b\\\".obj\", \"done\": 0, \"total\": 0, "
              "\"fraction\": 0.0000, \"elapsed_seconds\": 0.000}\n");
}

TEST(ProgressCounter, ReportsMonotoneBoundedAndFinal) {
    std::vector<std::pair<size_t, size_t>> calls;
    ProgressSink sink = [&](size_t done, size_t total) { calls.emplace_back(done, total); };
    set_thread_count(2);
    {
        ProgressCounter counter(sink, 1000000);
        parallel_for(1000000, 100, [](size_t, size_t) {}, counter);
    }
    set_thread_count(0);
    ASSERT_FALSE(calls.empty());
    EXPECT_LE(calls.size(), 1002u);   // a thousandth at a time, plus the start and the end
    EXPECT_EQ(calls.front().first, 0u);
    EXPECT_EQ(calls.back(), std::make_pair(size_t(1000000), size_t(1000000)));
    for (size_t i = 1; i < calls.size(); ++i) EXPECT_GT(calls[i].first, calls[i - 1].first);
    ProgressCounter silent(ProgressSink{}, 10);   // no sink: nothing to call
    silent.add(5);
}

// Runs `body` inside a Program with `args`, standard error in a file; returns what it printed.
static std::string stderr_of(std::vector<std::string> args, const std::function<void(cli::Program&)>& body) {
    char path[] = "/tmp/meshtex-test-progress-XXXXXX";
    const int fd = ::mkstemp(path);
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    ::dup2(fd, STDERR_FILENO);
    cli::Program program("meshtex-test", "test");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    program.run(int(argv.size()), argv.data(), [&] {
        body(program);
        return 0;
    });
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    ::close(fd);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    ::unlink(path);
    return text.str();
}

TEST(Progress, JsonLinesEndAtOne) {
    const std::string text = stderr_of({"meshtex-test", "--progress=json"}, [](cli::Program& program) {
        cli::Progress progress(program, "work", 10);
        for (int i = 0; i < 10; ++i) progress.advance();
    });
    EXPECT_EQ(text.rfind("{\"program\": \"meshtex-test\", \"stage\": \"work\", \"done\": 0, \"total\": 10", 0), 0u)
        << text;
    EXPECT_NE(text.find("\"done\": 10, \"total\": 10, \"fraction\": 1.0000"), std::string::npos) << text;
}

TEST(Progress, NothingWhenNotATerminal) {
    // Standard error is a file here: no bar without --progress.
    EXPECT_EQ(stderr_of({"meshtex-test"}, [](cli::Program& program) {
                  cli::Progress progress(program, "work", 10);
                  progress.set(10);
              }),
              "");
}

TEST(Progress, WarningsClearTheBarAndRedrawIt) {
    const std::string text = stderr_of({"meshtex-test", "--progress"}, [](cli::Program& program) {
        cli::Progress progress(program, "work", 10);
        std::this_thread::sleep_for(std::chrono::milliseconds(600));   // bars wait half a second
        progress.set(5);
        program.warning("a.obj", "something was dropped");
        progress.set(6);
    });
    const size_t warning = text.find("meshtex-test: warning: a.obj: something was dropped\n");
    ASSERT_NE(warning, std::string::npos) << text;
    // The bar's line was cleared right before the warning, so the warning starts a clean line.
    EXPECT_GE(warning, 4u);
    EXPECT_EQ(text.substr(warning - 4, 4), "\r\033[K") << text;
    EXPECT_NE(text.find("[###############               ]  50%"), std::string::npos) << text;
    // Every line that holds a warning holds nothing else.
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.find("warning:") == std::string::npos) continue;
        const size_t last_cr = line.rfind('\r');
        const std::string shown = last_cr == std::string::npos ? line : line.substr(last_cr + 1);
        EXPECT_EQ(shown.rfind("\033[K", 0) == 0 ? shown.substr(3) : shown,
                  "meshtex-test: warning: a.obj: something was dropped");
    }
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K");   // cleared at the end
}

TEST(Progress, BarShowsTheTimeOfWorkThatCountsNothing) {
    // A library call that reports nothing for 1.3 s: the bar appears after
    // half a second and its time moves on, then it is cleared.
    const std::string text = stderr_of({"meshtex-test", "--progress"}, [](cli::Program& program) {
        cli::Progress progress(program, "encode");
        std::this_thread::sleep_for(std::chrono::milliseconds(1300));
    });
    EXPECT_NE(text.find("\rmeshtex-test: encode 1s\033[K"), std::string::npos) << text;
    // Redrawn about ten times a second from 0.5 s on, with nothing counted.
    const size_t draws = size_t(std::count(text.begin(), text.end(), '\r')) - 1;   // the last clears
    EXPECT_GE(draws, 2u) << text;   // (fewer than eight on a loaded machine)
    EXPECT_LE(draws, 12u) << text;
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K");
}

TEST(Progress, FlagTakesItsValueOnlyAfterEquals) {
    std::vector<std::string> inputs;
    auto parse = [&](std::vector<std::string> args) {
        cli::Program program("meshtex-test", "test");
        inputs.clear();
        program.app().add_option("INPUT", inputs);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        cli::ProgressMode mode = cli::ProgressMode::Off;
        const int status = program.run(int(argv.size()), argv.data(), [&] {
            mode = program.progress_mode();
            return 0;
        });
        return std::make_pair(status, mode);
    };
    EXPECT_EQ(parse({"meshtex-test", "--progress", "json"}), std::make_pair(0, cli::ProgressMode::Bar));
    EXPECT_EQ(inputs, std::vector<std::string>{"json"});   // a file named json, not the mode
    EXPECT_EQ(parse({"meshtex-test", "--progress=json"}), std::make_pair(0, cli::ProgressMode::Json));
    EXPECT_EQ(parse({"meshtex-test", "--progress=bar"}), std::make_pair(0, cli::ProgressMode::Bar));
    EXPECT_EQ(parse({"meshtex-test", "--progress=loud"}).first, 2);
}
