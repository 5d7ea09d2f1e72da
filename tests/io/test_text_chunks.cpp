// Cutting a text into pieces for parallel parsing (lib/io/text_chunks.h):
// pieces cover the text in order, and no cut splits "\r\n" or a line that a
// backslash continues.
#include "../../lib/io/text_chunks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace meshtex::io {
namespace {

using ::testing::ElementsAre;

std::vector<std::string> split(std::string_view text, size_t target) {
    std::vector<std::string> pieces;
    for (std::string_view piece : split_at_line_ends(text, target)) pieces.emplace_back(piece);
    return pieces;
}

TEST(TextChunks, CutsAfterTheFirstLineEndAtLeastTargetBytesIn) {
    EXPECT_THAT(split("ab\ncd\nef\ngh", 4), ElementsAre("ab\ncd\n", "ef\ngh"));
    EXPECT_THAT(split("ab\ncd\nef\n", 3), ElementsAre("ab\n", "cd\n", "ef\n"));
    EXPECT_THAT(split("ab\ncd\n", 100), ElementsAre("ab\ncd\n"));
    EXPECT_THAT(split("no line end", 2), ElementsAre("no line end"));
    EXPECT_TRUE(split_at_line_ends("", 4).empty());
}

TEST(TextChunks, NeverCutsInsideCrlf) {
    // The target falls between '\r' and '\n': the cut comes after both.
    EXPECT_THAT(split("abc\r\ndef\r\n", 4), ElementsAre("abc\r\n", "def\r\n"));
    EXPECT_THAT(split("abc\r\ndef\r\n", 5), ElementsAre("abc\r\n", "def\r\n"));
}

TEST(TextChunks, NeverCutsAContinuedLine) {
    EXPECT_THAT(split("a \\\nb\nc\n", 4), ElementsAre("a \\\nb\n", "c\n"));
    EXPECT_THAT(split("a \\\r\nb\r\nc\n", 5), ElementsAre("a \\\r\nb\r\n", "c\n"));
    // A backslash ending a comment joins nothing in OBJ, but a cut there
    // would need the parser's view of the line: no cut.
    EXPECT_THAT(split("# C:\\\nv\n", 2), ElementsAre("# C:\\\nv\n"));
    // Only a backslash right before the line end (or before "\r\n") continues.
    EXPECT_THAT(split("a\\ \nb\n", 2), ElementsAre("a\\ \n", "b\n"));
    EXPECT_THAT(split("a\\\r\r\nb\n", 2), ElementsAre("a\\\r\r\n", "b\n"));
}

}  // namespace
}  // namespace meshtex::io
