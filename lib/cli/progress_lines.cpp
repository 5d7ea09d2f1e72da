// What a progress update looks like: the terminal bar and the JSON line
// (meshtex(7), --progress). Pure functions, so tests pin them without a
// terminal.
#include <meshtex/cli.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::cli {

// "45s", "3m05s", "2h07m".
static std::string duration_text(double seconds) {
    const long s = std::lround(std::max(seconds, 0.0));
    if (s < 60) return fmt::format("{}s", s);
    if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
    return fmt::format("{}h{:02}m", s / 3600, s % 3600 / 60);
}

std::string progress_bar_line(std::string_view program, std::string_view stage, size_t done, size_t total,
                              double elapsed_seconds, int width) {
    const size_t room = size_t(std::max(width - 1, 10));
    std::string head = fmt::format("{}: {}", program, stage);
    if (total == 0) {   // unknown total: a count (once there is one), no bar, no estimate
        std::string line = done ? fmt::format("{} {} {}", head, done, duration_text(elapsed_seconds))
                                : fmt::format("{} {}", head, duration_text(elapsed_seconds));
        return line.substr(0, room);
    }
    const double fraction = std::min(1.0, double(done) / double(total));
    std::string tail = fmt::format(" {:3d}%", int(fraction * 100));
    if (fraction >= 0.01 && fraction < 1) tail += " ETA " + duration_text(elapsed_seconds * (1 - fraction) / fraction);
    // The bar takes what the words leave, 10 to 30 columns; narrower
    // terminals lose the bar, then the end of the stage's name.
    const size_t words = head.size() + tail.size() + 3;
    const size_t bar = room > words ? std::min<size_t>(30, room - words) : 0;
    if (bar >= 10) {
        const size_t filled = size_t(fraction * double(bar));
        return fmt::format("{} [{}{}]{}", head, std::string(filled, '#'), std::string(bar - filled, ' '), tail);
    }
    if (head.size() + tail.size() > room) head.resize(room > tail.size() ? room - tail.size() : 0);
    return (head + tail).substr(0, room);
}

static std::string json_string(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            out += fmt::format("\\u{:04x}", int(c));
            continue;
        }
        out += c;
    }
    return out + '"';
}

std::string progress_json_line(std::string_view program, std::string_view stage, std::string_view file, size_t done,
                               size_t total, double elapsed_seconds) {
    const double fraction = total ? std::min(1.0, double(done) / double(total)) : 0.0;
    std::string line = fmt::format("{{\"program\": {}, \"stage\": {}", json_string(program), json_string(stage));
    if (!file.empty()) line += fmt::format(", \"file\": {}", json_string(file));
    line += fmt::format(", \"done\": {}, \"total\": {}, \"fraction\": {:.4f}, \"elapsed_seconds\": {:.3f}}}\n", done,
                        total, fraction, elapsed_seconds);
    return line;
}

}  // namespace meshtex::cli
