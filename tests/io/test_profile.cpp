// Profile reader (io.h, read_profile): the accepted forms, and one-line errors
// with a line number for everything else.
#include <meshtex/io.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <string>

namespace meshtex {
namespace {

std::vector<double> flat(const std::vector<Vec2>& points) {
    std::vector<double> out;
    for (Vec2 p : points) out.insert(out.end(), {p.x, p.y});
    return out;
}

// The error read_profile throws for `text`, as "what|where", or "no error".
std::string profile_error(std::string_view text) {
    try {
        read_profile(text, "vase.profile");
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "vase.profile");
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "error is not one line";
        return std::string(e.what()) + "|" + e.where();
    }
    return "no error";
}

TEST(ProfileReader, ReadsPairsSeparatedByBlanksOrOneComma) {
    auto points = read_profile("0 -1\n0.5\t-0.25\n1,0\n1 ,0.5\n1, 0.75\n 2 , 3 \n", "p");
    EXPECT_EQ(flat(points), (std::vector<double>{0, -1, 0.5, -0.25, 1, 0, 1, 0.5, 1, 0.75, 2, 3}));
}

TEST(ProfileReader, SkipsCommentsAndBlankLinesAndToleratesCrlfAndBom) {
    auto points = read_profile("\xEF\xBB\xBF# a vase\r\n\r\n  \t\r\n1 2 # rim\r\n# end\r\n3,4\r\n", "p");
    EXPECT_EQ(flat(points), (std::vector<double>{1, 2, 3, 4}));
}

TEST(ProfileReader, ReadsExactDoublesAndExponentsAndAPlusSign) {
    auto points = read_profile("0.1 1e-300\n+2.5E3 -0\n0.30000000000000004 1.7976931348623157e308", "p");
    ASSERT_EQ(points.size(), 3u);
    EXPECT_EQ(points[0].x, 0.1);
    EXPECT_EQ(points[0].y, 1e-300);
    EXPECT_EQ(points[1].x, 2500);
    EXPECT_TRUE(std::signbit(points[1].y));
    EXPECT_EQ(points[2].x, 0.30000000000000004);
    EXPECT_EQ(points[2].y, 1.7976931348623157e308);
}

TEST(ProfileReader, EmptyAndCommentOnlyTextGiveNoPoints) {
    EXPECT_TRUE(read_profile("", "p").empty());
    EXPECT_TRUE(read_profile("# nothing\n\n", "p").empty());
}

TEST(ProfileReader, RejectsWrongFieldCounts) {
    EXPECT_EQ(profile_error("1 2\n3\n"), "expected two numbers (radius height), found one|line 2");
    EXPECT_EQ(profile_error("1 2 3\n"), "expected two numbers (radius height), found more|line 1");
    EXPECT_EQ(profile_error("\n\n1 2\n4 5, 6\n"), "expected two numbers (radius height), found more|line 4");
}

TEST(ProfileReader, RejectsMisplacedCommas) {
    const std::string what = "expected 'radius height' with at most one comma between them|line 1";
    EXPECT_EQ(profile_error("1,,2\n"), what);
    EXPECT_EQ(profile_error(",1 2\n"), what);
    EXPECT_EQ(profile_error("1 2,\n"), what);
    EXPECT_EQ(profile_error(",\n"), "expected two numbers (radius height), found none|line 1");
    EXPECT_EQ(profile_error("1 , , 2\n"), what);
}

TEST(ProfileReader, RejectsUnparsableAndNonFiniteNumbers) {
    EXPECT_EQ(profile_error("1 2\n1 x\n"), "cannot read 'x' as a number|line 2");
    EXPECT_EQ(profile_error("1e 2\n"), "cannot read '1e' as a number|line 1");
    EXPECT_EQ(profile_error("1 2;\n"), "cannot read '2;' as a number|line 1");
    EXPECT_EQ(profile_error("1 1e999\n"), "cannot read '1e999' as a number|line 1");
    EXPECT_EQ(profile_error("inf 2\n"), "non-finite number 'inf'|line 1");
    EXPECT_EQ(profile_error("1 -nan\n"), "non-finite number '-nan'|line 1");
    EXPECT_EQ(profile_error("1 NaN\n"), "non-finite number 'NaN'|line 1");
}

TEST(ProfileReader, TruncatedTextReadsUpToTheCutOrFailsOnTheLastLine) {
    const std::string text = "0 -1\n0.5 -0.75\n1, 0.25\n";
    // A cut inside the last number still leaves a number ("0.2" of "0.25").
    EXPECT_EQ(flat(read_profile(text.substr(0, text.size() - 2), "p")),
              (std::vector<double>{0, -1, 0.5, -0.75, 1, 0.2}));
    EXPECT_EQ(flat(read_profile(text.substr(0, text.size() - 1), "p")),
              (std::vector<double>{0, -1, 0.5, -0.75, 1, 0.25}));
    // A cut after the comma leaves a radius without its height.
    EXPECT_EQ(profile_error(text.substr(0, text.find(',') + 1)), "expected two numbers (radius height), found one|line 3");
    EXPECT_EQ(profile_error("0 -1\n0.5"), "expected two numbers (radius height), found one|line 2");
    for (size_t cut = 0; cut <= text.size(); ++cut) {
        std::string result = profile_error(text.substr(0, cut));
        EXPECT_TRUE(result == "no error" || result.find("|line ") != std::string::npos) << cut << ": " << result;
    }
}

TEST(ProfileReader, GarbageBytesGiveAQuotedPrintableToken) {
    EXPECT_EQ(profile_error(std::string("1 2\n\x01\x02\xff 3\n", 10)), "cannot read '" + std::string(3, '?') + "' as a number|line 2");
    EXPECT_EQ(profile_error(std::string("1 \0 2\n", 6)), "expected two numbers (radius height), found more|line 1");
}

TEST(ProfileReader, BinaryDataFailsCleanly) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 200; ++trial) {
        std::string bytes(1 + random() % 300, '\0');
        for (char& c : bytes) c = char(random());
        std::string result = profile_error(bytes);
        EXPECT_TRUE(result == "no error" || result.find("|line ") != std::string::npos) << result;
        EXPECT_LT(result.size(), 200u);
    }
}

}  // namespace
}  // namespace meshtex
