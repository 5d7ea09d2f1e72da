// meshtex-check's settings: config files in JSON and TOML, and how ignore,
// only, override and max-issues change the report and whether it fails;
// the report writers' shapes.
#include <meshtex/check.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace meshtex;
using namespace meshtex::testing;
using check::Severity;

namespace {

// A bow tie without UVs or normals: MESH_NON_MANIFOLD_VERTEX (warning),
// UV_MISSING (warning), NORMAL_MISSING (info); with --closed also six
// MESH_BOUNDARY_EDGE errors.
Mesh bow_tie() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    m.add_face({0, 1, 2});
    m.add_face({0, 3, 4});
    return m;
}

check::FileReport run(const check::Settings& s) { return check::check_mesh(bow_tie(), {}, "tie.obj", s); }

check::Settings from(const std::string& text, const std::string& name) {
    check::Settings s;
    check::read_config(text, name, s);
    return s;
}

size_t listed(const check::FileReport& r, const std::string& code) {
    return size_t(std::count_if(r.findings.begin(), r.findings.end(), [&](auto& f) { return f.code == code; }));
}

}  // namespace

TEST(CheckConfig, DefaultsFindWarningsButDoNotFail) {
    const check::FileReport r = run({});
    EXPECT_EQ(r.count(Severity::Error), 0u);
    EXPECT_EQ(r.count(Severity::Warning), 2u);
    EXPECT_EQ(r.count(Severity::Info), 1u);
    EXPECT_FALSE(r.fails(Severity::Error));
    EXPECT_TRUE(r.fails(Severity::Warning));
}

TEST(CheckConfig, JsonAndTomlSayTheSame) {
    const check::Settings json = from(R"({"ignore": ["UV_MISSING"], "override": {"NORMAL_MISSING": "error"},
        "max-issues": 7, "fail-on": "warning", "thresholds": {"closed": true, "texel-density": [1, 2], "resolution": 512}})",
                                      "c.json");
    const check::Settings toml = from("ignore = ['UV_MISSING']\nmax-issues = 7\nfail-on = 'warning'\n"
                                      "[override]\nNORMAL_MISSING = 'error'\n"
                                      "[thresholds]\nclosed = true\ntexel-density = [1, 2.0]\nresolution = 512\n",
                                      "c.toml");
    for (const check::Settings* s : {&json, &toml}) {
        EXPECT_EQ(s->ignore, std::set<std::string>{"UV_MISSING"});
        EXPECT_EQ(s->overrides.at("NORMAL_MISSING"), Severity::Error);
        EXPECT_EQ(s->max_issues, 7u);
        EXPECT_EQ(s->fail_on, Severity::Warning);
        EXPECT_TRUE(s->thresholds.closed);
        EXPECT_EQ(s->thresholds.density_min, 1);
        EXPECT_EQ(s->thresholds.density_max, 2);
        EXPECT_EQ(s->thresholds.resolution, 512);
    }
}

TEST(CheckConfig, IgnoreOnlyOverrideAndMaxIssuesChangeTheReport) {
    check::Settings ignore = from(R"({"ignore": ["MESH_NON_MANIFOLD_VERTEX", "UV_MISSING"]})", "c.json");
    EXPECT_EQ(run(ignore).count(Severity::Warning), 0u);
    EXPECT_FALSE(run(ignore).fails(Severity::Warning));   // nothing left to fail on

    check::Settings only = from(R"({"only": ["NORMAL_MISSING"]})", "c.json");
    ASSERT_EQ(run(only).findings.size(), 1u);
    EXPECT_EQ(run(only).findings[0].code, "NORMAL_MISSING");

    check::Settings override = from(R"({"override": {"UV_MISSING": "error"}})", "c.json");
    EXPECT_EQ(run(override).count(Severity::Error), 1u);
    EXPECT_TRUE(run(override).fails(Severity::Error));   // the run now fails

    // max-issues caps the list, not the counts, so it never hides a failure.
    check::Settings capped = from(R"({"max-issues": 2, "thresholds": {"closed": true}})", "c.json");
    const check::FileReport r = run(capped);
    EXPECT_EQ(r.findings.size(), 2u);
    EXPECT_TRUE(r.truncated);
    EXPECT_EQ(r.count(Severity::Error), 6u);
    EXPECT_TRUE(r.fails(Severity::Error));
    EXPECT_EQ(listed(r, "MESH_BOUNDARY_EDGE"), 2u);   // the first found are kept
}

TEST(CheckConfig, ErrorsNameTheFileAndKey) {
    auto status_of = [](const std::string& text, const std::string& name) {
        try {
            from(text, name);
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), name);
            return std::pair{int(e.status()), std::string(e.what()) + " " + e.where()};
        }
        return std::pair{0, std::string()};
    };
    EXPECT_EQ(status_of(R"({"ignor": []})", "c.json").first, 2);
    EXPECT_NE(status_of(R"({"ignor": []})", "c.json").second.find("\"ignor\""), std::string::npos);
    EXPECT_EQ(status_of(R"({"only": ["NO_SUCH_RULE"]})", "c.json").first, 2);
    EXPECT_EQ(status_of(R"({"override": {"UV_MISSING": "fatal"}})", "c.json").first, 2);
    EXPECT_EQ(status_of(R"({"thresholds": {"resolution": 0}})", "c.json").first, 2);
    EXPECT_EQ(status_of(R"({"thresholds": {"max-stretch": "big"}})", "c.json").first, 2);
    EXPECT_EQ(status_of("{\"ignore\": [", "c.json").first, 3);
    const auto toml = status_of("ignore = [\n'UV_MISSING'\nmax-issues = ", "c.toml");
    EXPECT_EQ(toml.first, 3);
    EXPECT_NE(toml.second.find("line"), std::string::npos) << toml.second;
}

TEST(CheckReports, JsonHasTheValidatorShape) {
    check::Settings s;
    s.thresholds.closed = true;
    s.max_issues = 3;
    std::vector<check::FileReport> files = {run(s), check::check_mesh(octahedron(), {}, "oct.obj", s)};
    const auto doc = nlohmann::json::parse(check::json_report(files, s, "meshtex-check test"));
    ASSERT_EQ(doc["files"].size(), 2u);
    const auto& tie = doc["files"][0];
    EXPECT_EQ(tie["uri"], "tie.obj");
    EXPECT_EQ(tie["issues"]["numErrors"], 6);
    EXPECT_EQ(tie["issues"]["numWarnings"], 2);
    EXPECT_EQ(tie["issues"]["numInfos"], 1);
    EXPECT_EQ(tie["issues"]["truncated"], true);
    EXPECT_EQ(tie["issues"]["messages"].size(), 3u);
    EXPECT_EQ(tie["issues"]["messages"][0]["severity"], 0);   // rule order puts the boundary errors first
    EXPECT_EQ(tie["passed"], false);
    EXPECT_EQ(doc["files"][1]["passed"], true);
    EXPECT_EQ(doc["numErrors"], 6);
}

TEST(CheckReports, TextAndJunit) {
    check::Settings s;
    const std::string text = check::text_report({run(s)}, s);
    EXPECT_NE(text.find("tie.obj: 2 warnings, 1 info\n"), std::string::npos) << text;
    EXPECT_NE(text.find("  warning MESH_NON_MANIFOLD_VERTEX /vertices/0: vertex 0 joins 2 separate fans"), std::string::npos)
        << text;
    s.fail_on = Severity::Warning;
    const std::string junit = check::junit_report({run(s)}, s);
    EXPECT_NE(junit.find("<testcase classname=\"tie.obj\" name=\"MESH_NON_MANIFOLD_VERTEX\">\n      <failure"),
              std::string::npos)
        << junit;
    EXPECT_NE(junit.find("failures=\"2\""), std::string::npos) << junit;
}

TEST(CheckRules, TableIsWellFormed) {
    std::set<std::string> seen;
    for (const check::Rule& r : check::rules()) {
        const std::string code = r.code;
        EXPECT_TRUE(seen.insert(code).second) << code;
        EXPECT_TRUE(std::all_of(code.begin(), code.end(), [](char c) { return std::isupper(c) || c == '_'; })) << code;
        EXPECT_EQ(check::find_rule(code), &r);
        EXPECT_GT(std::string(r.description).size(), 10u);
    }
    EXPECT_EQ(check::find_rule("NOPE"), nullptr);
}

TEST(CheckThresholds, TableIsWellFormedAndItsDefaultsAreAllowed) {
    std::set<std::string> keys;
    for (const check::ThresholdSpec& spec : check::threshold_specs()) {
        EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
        EXPECT_EQ(check::find_threshold(spec.key), &spec);
        EXPECT_GT(std::string(spec.help).size(), 10u) << spec.key;
        if (std::holds_alternative<int check::Thresholds::*>(spec.member)) {
            EXPECT_TRUE(std::isfinite(spec.allowed.hi)) << spec.key << ": the config reader needs integer bounds";
        }
    }
    EXPECT_EQ(check::find_threshold("nope"), nullptr);
    EXPECT_NO_THROW(check::validate_thresholds({}));
}

TEST(CheckThresholds, RangesSayWhatTheyAllow) {
    EXPECT_EQ((check::ThresholdRange{0, 1, false, true}.text()), "in [0, 1)");
    EXPECT_EQ((check::ThresholdRange{0, 1, true, true}.text()), "in (0, 1)");
    EXPECT_EQ((check::ThresholdRange{1, 16384}.text()), "in [1, 16384]");
    EXPECT_EQ(check::ThresholdRange{1}.text(), "at least 1");
    EXPECT_EQ((check::ThresholdRange{0, HUGE_VAL, true}.text()), "positive");
    EXPECT_TRUE((check::ThresholdRange{0, 1, false, true}.contains(0)));
    EXPECT_FALSE((check::ThresholdRange{0, 1, false, true}.contains(1)));
    EXPECT_FALSE(check::ThresholdRange{1}.contains(std::nan("")));
    check::Thresholds t;
    t.tiny_component = 1;
    try {
        check::validate_thresholds(t);
        FAIL() << "tiny-component 1 accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "check::Thresholds::tiny_component must be in [0, 1)");
        EXPECT_EQ(e.parameters(), std::vector<std::string>{"check::Thresholds::tiny_component"});
    }
}

TEST(CheckReports, TextGroupsACodeAndEndsWithASummaryByCode) {
    check::Settings s;
    s.thresholds.closed = true;   // the bow tie's six open edges
    auto boundary_edges = [](const check::FileReport& report) {
        for (const check::CodeCount& c : report.code_counts)
            if (c.code == "MESH_BOUNDARY_EDGE") return c.count;
        return size_t(0);
    };
    const check::FileReport r = run(s);
    EXPECT_EQ(boundary_edges(r), 6u);
    const std::string text = check::text_report({r, check::check_mesh(octahedron(), {}, "oct.obj", s)}, s, 2);
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("  error MESH_BOUNDARY_EDGE "), 2u) << text;
    EXPECT_NE(text.find("  ... and 4 more MESH_BOUNDARY_EDGE\n"), std::string::npos) << text;
    const size_t last = text.rfind('\n', text.size() - 2);
    const std::string summary = text.substr(last + 1);
    EXPECT_TRUE(summary.starts_with(std::to_string(r.code_counts.size()) + " codes: MESH_BOUNDARY_EDGE error x6, "))
        << summary;
    EXPECT_EQ(check::text_report({r}, s, 0).find("more MESH_BOUNDARY_EDGE"), std::string::npos);   // 0: all listed

    // Past max-issues the counts stay complete and the rest is counted.
    s.max_issues = 3;
    const check::FileReport capped = run(s);
    EXPECT_EQ(boundary_edges(capped), 6u);
    const std::string capped_text = check::text_report({capped}, s, 5);
    EXPECT_NE(capped_text.find("  ... and 3 more MESH_BOUNDARY_EDGE\n"), std::string::npos) << capped_text;
    EXPECT_NE(check::text_report({}, s).find("no findings\n"), std::string::npos);
}
