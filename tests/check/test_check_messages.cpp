// Settings errors name the Settings and Thresholds fields they are about, as
// a library caller knows them; findings made from reader errors keep the
// parameters those name.
#include <meshtex/check.h>

#include <gtest/gtest.h>

using namespace meshtex;

namespace {

using Strings = std::vector<std::string>;

std::pair<std::string, Strings> rejection(const check::Settings& settings) {
    try {
        check::validate_settings(settings);
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
        return {e.what(), e.parameters()};
    }
    return {};
}

}  // namespace

TEST(CheckMessages, UnknownRulesNameTheSettingAndTheRuleList) {
    check::Settings s;
    s.overrides["NO_SUCH_RULE"] = check::Severity::Hint;
    EXPECT_EQ(rejection(s), std::pair(std::string("unknown rule NO_SUCH_RULE in check::Settings::overrides (see "
                                                  "check::rules())"),
                                      Strings{"check::Settings::overrides", "check::rules()"}));
}

TEST(CheckMessages, ThresholdErrorsNameTheField) {
    check::Settings s;
    s.thresholds.tiny_component = 2;
    EXPECT_EQ(rejection(s), std::pair(std::string("check::Thresholds::tiny_component must be in [0, 1)"),
                                      Strings{"check::Thresholds::tiny_component"}));
    s = {};
    s.thresholds.density_min = 5, s.thresholds.density_max = 1;
    EXPECT_EQ(rejection(s), std::pair(std::string("check::Thresholds::{density_min,density_max} needs 0 <= MIN <= MAX"),
                                      Strings{"check::Thresholds::{density_min,density_max}"}));
}

TEST(CheckMessages, ConfigFileErrorsKeepTheParameters) {
    check::Settings s;
    try {
        check::read_config(R"({"thresholds": {"padding": 64, "orthogonality": 2}})", "c.json", s);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "c.json");
        EXPECT_STREQ(e.what(), "check::Thresholds::orthogonality must be in (0, 1)");
        EXPECT_EQ(e.parameters(), Strings{"check::Thresholds::orthogonality"});
    }
}

TEST(CheckMessages, UnreadableFindingsKeepTheParameters) {
    const Error error =
        Error(ExitStatus::Unsupported, "x.mesh", "unknown mesh format (use detect_mesh_format(declared))")
            .naming({"detect_mesh_format(declared)"});
    const check::FileReport r = check::unreadable_file("x.mesh", error, check::Subject::Mesh, {});
    ASSERT_EQ(r.findings.size(), 1u);
    EXPECT_EQ(r.findings[0].code, "MESH_UNREADABLE");
    EXPECT_EQ(r.findings[0].parameters, Strings{"detect_mesh_format(declared)"});
}
