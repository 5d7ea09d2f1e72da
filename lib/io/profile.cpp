// Profile curves for meshtex-revolve (io.h, "Profiles"): one "radius height"
// pair per line. A line is split by hand rather than by TextScanner because a
// comma is a separator here, and at most one may stand between the numbers.
#include <meshtex/io.h>

#include "text_scanner.h"

#include <cmath>
#include <string>

namespace meshtex {

namespace {

// The fields of one line with the commas around them, so the parser can
// tell "1 2", "1, 2" and "1,2" (valid) from "1,,2", ",1 2" and "1 2,".
struct LineFields {
    std::string_view numbers[2];
    int count = 0;              // numbers found (3 means "more than two")
    bool misplaced_comma = false;
};

}  // namespace

// Blanks as TextScanner's, so CRLF files read like LF files.
static constexpr std::string_view kBlanks = " \t\r\v\f";
static bool is_blank(char c) { return kBlanks.find(c) != std::string_view::npos; }

static LineFields split_fields(std::string_view line) {
    LineFields fields;
    int commas = 0;   // commas since the last number
    size_t pos = 0;
    while (true) {
        while (pos < line.size() && is_blank(line[pos])) ++pos;
        if (pos == line.size()) break;
        if (line[pos] == ',') {
            ++commas;
            ++pos;
            continue;
        }
        size_t start = pos;
        while (pos < line.size() && !is_blank(line[pos]) && line[pos] != ',') ++pos;
        // A comma may only stand between the two numbers, and only one.
        if (commas > (fields.count == 1 ? 1 : 0)) fields.misplaced_comma = true;
        if (fields.count < 2) fields.numbers[fields.count] = line.substr(start, pos - start);
        fields.count = std::min(fields.count + 1, 3);
        commas = 0;
    }
    if (commas > 0) fields.misplaced_comma = true;
    return fields;
}

static double parse_coordinate(std::string_view token, const std::string& name, const std::string& where) {
    double value = 0;
    if (!io::parse_number(token, value))
        throw Error(ExitStatus::InvalidInput, name, "cannot read " + io::quote_token(token) + " as a number", where);
    if (!std::isfinite(value))
        throw Error(ExitStatus::InvalidInput, name, "non-finite number " + io::quote_token(token), where);
    return value;
}

static Vec2 parse_point(std::string_view line, const std::string& name, const std::string& where) {
    LineFields fields = split_fields(line);
    if (fields.count != 2) {
        const char* found = fields.count == 0 ? "none" : fields.count == 1 ? "one" : "more";
        throw Error(ExitStatus::InvalidInput, name,
                    std::string("expected two numbers (radius height), found ") + found, where);
    }
    if (fields.misplaced_comma)
        throw Error(ExitStatus::InvalidInput, name, "expected 'radius height' with at most one comma between them",
                    where);
    return {parse_coordinate(fields.numbers[0], name, where), parse_coordinate(fields.numbers[1], name, where)};
}

std::vector<Vec2> read_profile(std::string_view text, const std::string& name) {
    text = io::without_bom(text);
    std::vector<Vec2> points;
    size_t line_number = 0;
    while (!text.empty()) {
        ++line_number;
        size_t eol = text.find('\n');
        std::string_view line = text.substr(0, eol);
        text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
        line = line.substr(0, line.find('#'));
        if (line.find_first_not_of(kBlanks) == std::string_view::npos) continue;
        points.push_back(parse_point(line, name, "line " + std::to_string(line_number)));
    }
    return points;
}

}  // namespace meshtex
