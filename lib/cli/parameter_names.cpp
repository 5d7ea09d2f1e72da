// Program's names for library parameters (cli.h, bind_parameters): library
// messages name a parameter by its C++ name, a program shows its flag.
#include <meshtex/cli.h>

namespace meshtex::cli {

void Program::bind_parameters(std::initializer_list<std::pair<std::string_view, std::string_view>> bindings) {
    for (const auto& [parameter, name] : bindings) parameter_names_.insert_or_assign(std::string(parameter), name);
}

static bool identifier_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// One pass from the left, taking at each position the longest bound
// parameter that stands there whole, so a name is never replaced inside a
// longer one or inside text already substituted.
std::string Program::user_message(std::string_view message, const std::vector<std::string>& parameters) const {
    std::string out;
    size_t i = 0;
    while (i < message.size()) {
        const std::string* name = nullptr;
        size_t matched = 0;
        const bool starts_whole = i == 0 || !(identifier_char(message[i - 1]) || message[i - 1] == ':');
        for (const std::string& parameter : parameters) {
            if (!starts_whole || parameter.size() <= matched || !message.substr(i).starts_with(parameter)) continue;
            const size_t end = i + parameter.size();
            if (end < message.size() && identifier_char(message[end])) continue;
            auto bound = parameter_names_.find(parameter);
            if (bound == parameter_names_.end()) continue;
            name = &bound->second;
            matched = parameter.size();
        }
        if (name) {
            out += *name;
            i += matched;
        } else {
            out += message[i++];
        }
    }
    return out;
}

}  // namespace meshtex::cli
