// Collecting the findings of one file: rules resolved once to table
// indices, counts kept for every finding, messages formatted only for the
// findings that will be listed (a mesh of a million degenerate faces must
// not format a million strings). Internal to the check module.
#pragma once

#include <meshtex/check.h>

#include <fmt/format.h>

#include <cstdint>
#include <string>

namespace meshtex::check {

// A JSON pointer into the data model (check.h), formatted when listed.
struct Pointer {
    enum Kind : uint8_t { File, Vertex, Face, Corner, Edge, Uv, Normal, Tangent, Texel, MaterialNormal } kind = File;
    uint32_t a = 0, b = 0;
    static Pointer vertex(uint32_t v) { return {Vertex, v, 0}; }
    static Pointer face(uint32_t f) { return {Face, f, 0}; }
    static Pointer corner(uint32_t f, uint32_t k) { return {Corner, f, k}; }
    static Pointer edge(uint32_t f, uint32_t k) { return {Edge, f, k}; }
    static Pointer uv(uint32_t i) { return {Uv, i, 0}; }
    static Pointer normal(uint32_t i) { return {Normal, i, 0}; }
    static Pointer tangent(uint32_t i) { return {Tangent, i, 0}; }
    static Pointer texel(int x, int y) { return {Texel, uint32_t(x), uint32_t(y)}; }
    static Pointer material_normal(uint32_t m) { return {MaterialNormal, m, 0}; }
};
std::string to_string(Pointer pointer);

class FindingSink {
public:
    FindingSink(FileReport& report, const Settings& settings);
    // Adds this sink's counts by code to the report's code_counts.
    ~FindingSink();
    FindingSink(const FindingSink&) = delete;
    FindingSink& operator=(const FindingSink&) = delete;

    // The table index of `code` (which must exist), for add().
    int rule(const char* code) const;
    // Whether the rule is reported at all: not ignored, and kept by `only`.
    bool enabled(int rule) const { return enabled_[rule]; }

    // One finding of `rule` at `pointer`, with the named fields of the rule's
    // message template (fmt::arg("face", f), ...).
    template <class... Args>
    void add(int rule, Pointer pointer, const Args&... args) {
        if (!enabled_[rule]) return;
        ++report_.counts[severity_[rule]];
        ++by_rule_[rule];
        if (listing_full()) {
            report_.truncated = true;
            return;
        }
        report_.findings.push_back({rules()[rule].code, severity_[rule],
                                    fmt::format(fmt::runtime(rules()[rule].message), args...),
                                    to_string(pointer)});
    }
    // One finding of `rule` at a JSON pointer into the file itself (the glTF
    // rules: "/accessors/0/max/1"), with the named fields of its message.
    template <class... Args>
    void add_json(int rule, std::string pointer, const Args&... args) {
        if (!enabled_[rule]) return;
        add_message(rule, fmt::format(fmt::runtime(rules()[rule].message), args...), std::move(pointer));
    }
    // A finding whose message is given whole (reader errors and warnings),
    // naming `parameters` (Error::parameters).
    void add_message(int rule, std::string message, std::string pointer, std::vector<std::string> parameters = {});

    // Adds the findings and counts of a report another sink filled (with
    // the same settings), as if they had been added here after everything
    // so far: listed while the list has room, counted in every case.
    void merge(FileReport&& part);

    // Sorts the listed findings by rule, keeping each rule's element order.
    void finish();

private:
    bool listing_full() const {
        return settings_.max_issues && report_.findings.size() >= settings_.max_issues;
    }
    FileReport& report_;
    const Settings& settings_;
    std::vector<uint8_t> enabled_;
    std::vector<Severity> severity_;
    std::vector<size_t> by_rule_;   // findings per rule index, listed or not
};

}  // namespace meshtex::check
