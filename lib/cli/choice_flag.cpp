// Flags that take one of a table's names (cli.h, add_choice).
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>

#include <algorithm>

namespace meshtex::cli {

CLI::Option* add_choice_flag(CLI::App& app, const std::string& flag, std::vector<std::string> names,
                             const std::string& current, std::function<void(const std::string&)> store,
                             const std::string& help) {
    // Sorted and unique, as --help has always listed them.
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return app.add_option_function<std::string>(flag, std::move(store), help)
        ->check(CLI::IsMember(names))
        ->default_str(current);
}

}  // namespace meshtex::cli
