// Pieces of a text cut at line ends (text_chunks.h).
#include "text_chunks.h"

#include <cassert>

namespace meshtex::io {

// Whether the line ending at text[eol] == '\n' ends in a backslash, which
// may join the next line to it (TextScanner): no piece may start there.
static bool ends_in_backslash(std::string_view text, size_t eol) {
    size_t p = eol;
    if (p > 0 && text[p - 1] == '\r') --p;
    return p > 0 && text[p - 1] == '\\';
}

// The end of the piece starting at `begin`: just after the first line end
// `target` or more bytes in that no backslash continues, or the end of text.
static size_t piece_end(std::string_view text, size_t begin, size_t target) {
    for (size_t from = begin + target - 1; from < text.size();) {
        const size_t eol = text.find('\n', from);
        if (eol == std::string_view::npos) break;
        if (!ends_in_backslash(text, eol)) return eol + 1;
        from = eol + 1;
    }
    return text.size();
}

std::vector<std::string_view> split_at_line_ends(std::string_view text, size_t target) {
    assert(target > 0);
    std::vector<std::string_view> pieces;
    for (size_t begin = 0; begin < text.size();) {
        const size_t end = piece_end(text, begin, target);
        pieces.push_back(text.substr(begin, end - begin));
        begin = end;
    }
    return pieces;
}

}  // namespace meshtex::io
