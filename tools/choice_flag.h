// A flag that takes one of a few names and stores what the name stands for
// (an enum, an axis). The table is written once: the check, the default
// shown by --help and the conversion all come from it.
#pragma once

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace meshtex {

// `value` keeps its current value unless the flag is given; --help shows
// that value's name as the default.
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& value, std::map<std::string, T> choices,
                        const std::string& help) {
    std::vector<std::string> names;
    std::string current;
    for (const auto& [name, meaning] : choices) {
        names.push_back(name);
        if (meaning == value) current = name;
    }
    auto store = [&value, choices](const std::string& name) { value = choices.at(name); };
    return app.add_option_function<std::string>(flag, store, help)->check(CLI::IsMember(names))->default_str(current);
}

}  // namespace meshtex
