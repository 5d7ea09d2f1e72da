// Internal to the io module: reading and writing the ASCII mesh formats (OBJ,
// OFF, ASCII PLY and STL). TextScanner is a forward-only scanner over text
// held in memory whose tokens are views into the text, so scanning allocates
// nothing; numbers go through std::from_chars, which ignores the locale and
// reads back exactly what std::to_chars (TextWriter) wrote.
#pragma once

#include <cctype>
#include <charconv>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace meshtex::io {

struct TextSyntax {
    char comment = 0;            // starts a comment that runs to the line end (0: none)
    bool continuation = false;   // a backslash right before a line end joins the next line
};

class TextScanner {
public:
    // `first_line`: the number of the text's first line, for a text that is
    // a piece of a file (text_chunks.h).
    explicit TextScanner(std::string_view text, TextSyntax syntax = {}, size_t first_line = 1)
        : begin_(text.data()), pos_(text.data()), end_(text.data() + text.size()), line_(first_line), syntax_(syntax) {}

    bool at_end() const { return pos_ == end_; }
    // 1-based number of the line the scanner is on, and the same as a location.
    size_t line() const { return line_; }
    std::string where() const { return "line " + std::to_string(line_); }
    size_t offset() const { return size_t(pos_ - begin_); }
    size_t remaining() const { return size_t(end_ - pos_); }

    // The next token on the current line: a run of characters up to a blank,
    // a line end or a continuation. Empty when only blanks or a comment are
    // left on the line.
    std::string_view token() {
        skip_blanks();
        const char* start = pos_;
        while (pos_ != end_) {
            char c = *pos_;
            if (c == '\n' || is_blank(c) || (c == '\\' && is_continuation(pos_))) break;
            ++pos_;
        }
        return {start, size_t(pos_ - start)};
    }

    // The rest of the current line's tokens joined by single spaces: names
    // and paths in OBJ and MTL may hold spaces.
    std::string rest_of_line() {
        std::string out;
        for (std::string_view t = token(); !t.empty(); t = token()) {
            if (!out.empty()) out += ' ';
            out += t;
        }
        return out;
    }

    // True when nothing but blanks or a comment is left on the current line.
    bool at_line_end() {
        skip_blanks();
        return pos_ == end_ || *pos_ == '\n';
    }

    // Skips the rest of the current line, continuations included, and moves to
    // the start of the next one (or to the end of the text).
    void next_line() {
        if (pos_ != end_ && *pos_ == '\n') {   // line end reached by token() or a comment
            ++pos_;
            ++line_;
            return;
        }
        while (pos_ != end_) {
            const char* eol = static_cast<const char*>(std::memchr(pos_, '\n', size_t(end_ - pos_)));
            if (!eol) {
                pos_ = end_;
                return;
            }
            bool continued = syntax_.continuation && ends_in_backslash(pos_, eol);
            pos_ = eol + 1;
            ++line_;
            if (!continued) return;
        }
    }

    // Moves to the end of the current line unless a backslash continues it
    // (TextSyntax::continuation), and says whether it moved. Only such a
    // backslash carries a statement over a line end, so a reader that only
    // counts statements may skip one this way, wherever its reading of the
    // statement would stop: the next statement starts on the next line.
    bool skip_line_unless_continued() {
        const char* eol = static_cast<const char*>(std::memchr(pos_, '\n', size_t(end_ - pos_)));
        if (!eol) eol = end_;
        if (syntax_.continuation && ends_in_backslash(pos_, eol)) return false;
        pos_ = eol;
        return true;
    }

    // Moves over blank and comment-only lines to the next token, for formats
    // whose values may spread over several lines. False at the end of the text.
    bool skip_empty_lines() {
        while (at_line_end()) {
            if (at_end()) return false;
            next_line();
        }
        return true;
    }

private:
    // Blanks are space, tab, \v, \f and \r (so CRLF files scan like LF files).
    static bool is_blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r' && c != '\n'); }

    // p points at a backslash: does it join this line to the next? A backslash
    // as the last character of the text joins nothing and is dropped.
    bool is_continuation(const char* p) const {
        if (!syntax_.continuation) return false;
        const char* q = p + 1;
        if (q != end_ && *q == '\r') ++q;
        return q == end_ || *q == '\n';
    }

    static bool ends_in_backslash(const char* from, const char* eol) {
        const char* p = eol;
        if (p != from && p[-1] == '\r') --p;
        return p != from && p[-1] == '\\';
    }

    void skip_blanks() {
        while (pos_ != end_) {
            char c = *pos_;
            if (is_blank(c)) {
                ++pos_;
            } else if (c == syntax_.comment && c != 0) {
                // A comment ends at its line end even after a backslash, so a
                // Windows path in a comment does not swallow the next line.
                const void* eol = std::memchr(pos_, '\n', size_t(end_ - pos_));
                pos_ = eol ? static_cast<const char*>(eol) : end_;
                return;
            } else if (c == '\\' && is_continuation(pos_)) {
                pos_ += 1 + (pos_ + 1 != end_ && pos_[1] == '\r');
                if (pos_ != end_) {
                    ++pos_;
                    ++line_;
                }
            } else {
                return;
            }
        }
    }

    const char* begin_;
    const char* pos_;
    const char* end_;
    size_t line_;
    TextSyntax syntax_;
};

// Parses the whole of `token` as a number (integer or floating point, as T
// is); false if it is empty, malformed, out of range or followed by anything.
// A leading '+' is accepted, which std::from_chars alone does not. Floating
// point accepts "inf" and "nan": callers that need finite values check.
template <class T>
bool parse_number(std::string_view token, T& value) {
    const char* first = token.data();
    const char* last = first + token.size();
    if (first != last && *first == '+') {
        ++first;
        if (first != last && *first == '-') return false;
    }
    auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last && first != last;
}

// `token` quoted for an error message: at most 32 characters, anything but
// printable ASCII shown as '?', so binary garbage cannot break the message.
inline std::string quote_token(std::string_view token) {
    constexpr size_t kMax = 32;
    std::string out = "'";
    for (size_t i = 0; i < token.size() && i < kMax; ++i) {
        unsigned char c = static_cast<unsigned char>(token[i]);
        out += c >= 0x20 && c < 0x7f ? char(c) : '?';
    }
    out += token.size() > kMax ? "...'" : "'";
    return out;
}

// Builds a text file in one std::string. Pieces are staged in a small
// buffer and appended in blocks, since appending number by number costs a
// library call each and halves a writer's speed. Numbers are written by
// std::to_chars in the shortest form that reads back exactly.
class TextWriter {
public:
    explicit TextWriter(size_t reserve) { out_.reserve(reserve); }
    TextWriter(const TextWriter&) = delete;
    TextWriter& operator=(const TextWriter&) = delete;

    TextWriter& operator<<(char c) {
        room(1);
        *end_++ = c;
        return *this;
    }
    TextWriter& operator<<(std::string_view s) {
        if (s.size() > kCapacity / 2) {
            flush();
            out_.append(s);
            return *this;
        }
        room(s.size());
        std::memcpy(end_, s.data(), s.size());
        end_ += s.size();
        return *this;
    }
    TextWriter& operator<<(const char* s) { return *this << std::string_view(s); }
    template <class Number>
    TextWriter& operator<<(Number value) requires std::is_arithmetic_v<Number> {
        constexpr size_t kLongest = 32;   // a double takes at most 24 characters
        room(kLongest);
        end_ = std::to_chars(end_, end_ + kLongest, value).ptr;
        return *this;
    }

    std::string finish() {
        flush();
        return std::move(out_);
    }

private:
    static constexpr size_t kCapacity = 4096;

    void room(size_t n) {
        if (size_t(buffer_ + kCapacity - end_) < n) flush();
    }
    void flush() {
        out_.append(buffer_, end_);
        end_ = buffer_;
    }

    char buffer_[kCapacity];
    char* end_ = buffer_;
    std::string out_;
};

// The text without a leading UTF-8 byte order mark, which some Windows tools write.
inline std::string_view without_bom(std::string_view text) {
    constexpr std::string_view kBom = "\xEF\xBB\xBF";
    return text.substr(0, kBom.size()) == kBom ? text.substr(kBom.size()) : text;
}

// For the text formats' sniffers: the text after leading white space, and
// the first line that is neither blank nor a '#' comment.
inline std::string_view skip_space(std::string_view s) {
    size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return s.substr(i);
}

inline std::string_view first_statement(std::string_view s) {
    while (!s.empty()) {
        s = skip_space(s);
        size_t eol = s.find('\n');
        std::string_view line = s.substr(0, eol);
        if (!line.empty() && line[0] != '#') return line;
        if (eol == std::string_view::npos) break;
        s.remove_prefix(eol + 1);
    }
    return {};
}

}   // namespace meshtex::io
