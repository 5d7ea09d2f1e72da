// Old flag spellings kept for one release: rewritten to the new ones before
// CLI11 parses the command line, each with a warning giving the new form.
#include <meshtex/cli.h>

#include <fmt/format.h>

namespace meshtex::cli {

void Program::add_deprecated_spelling(DeprecatedSpelling spelling) { deprecated_.push_back(std::move(spelling)); }

std::vector<std::string> Program::rewrite_deprecated(int argc, char** argv) {
    std::vector<std::string> out;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i == 0 || arg == "--") {
            out.push_back(arg);
            if (arg == "--")
                for (++i; i < argc; ++i) out.emplace_back(argv[i]);
            continue;
        }
        const DeprecatedSpelling* old = nullptr;
        for (const DeprecatedSpelling& d : deprecated_)
            if (arg == d.old_flag || arg.starts_with(d.old_flag + "=")) old = &d;
        if (!old) {
            out.push_back(arg);
            continue;
        }
        const bool renamed = old->old_flag != old->new_flag;
        std::optional<std::string> value;
        if (arg.size() > old->old_flag.size()) {
            if (!renamed) {   // already the new form
                out.push_back(arg);
                continue;
            }
            value = arg.substr(old->old_flag.size() + 1);
        } else if (i + 1 < argc && (!old->takes || old->takes(argv[i + 1]))) {
            value = argv[++i];
        }
        if (!value) {
            out.push_back(renamed ? old->new_flag : arg);
            if (renamed) deprecation_warnings_.push_back(fmt::format("{} is deprecated: use {}", arg, old->new_flag));
            continue;
        }
        const std::string rewritten = old->rewrite ? old->rewrite(*value) : *value;
        std::string spelling = old->new_flag;
        spelling += '=';
        spelling += rewritten;
        out.push_back(spelling);
        deprecation_warnings_.push_back(
            fmt::format("'{} {}' is deprecated: use {} (read as such)", old->old_flag, *value, spelling));
    }
    return out;
}

}  // namespace meshtex::cli
