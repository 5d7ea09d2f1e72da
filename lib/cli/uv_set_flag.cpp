// --uv-set N: the UV set a program reads or writes, swapped in as the mesh's
// `uv` so the library needs no set parameter anywhere.
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace meshtex::cli {

CLI::Option* add_uv_set_flag(CLI::App& app, uint32_t& set, UvSetUse use) {
    const char* help = use == UvSetUse::Read
                           ? "UV set to read: 0 is the first (glTF TEXCOORD_0), 1 the second (a lightmap set), ..."
                           : "UV set to write: 0 replaces the first, 1 the second (a lightmap set, added after the "
                             "last when new), ...; the other sets are kept";
    return app.add_option("--uv-set", set, help)->capture_default_str()->check(CLI::Range(0u, 31u));
}

void select_uv_set(Mesh& mesh, uint32_t set, UvSetUse use, const std::string& file) {
    if (set == 0) return;
    const size_t count = uv_set_count(mesh);
    const size_t limit = use == UvSetUse::Write && count > 0 ? count + 1 : count;
    if (set >= limit) {
        std::string message = fmt::format("has {} UV set{}: --uv-set {} names none", count, count == 1 ? "" : "s", set);
        if (count == 0) message += use == UvSetUse::Write ? " (write set 0 first)" : "";
        else message += fmt::format(" (0 to {})", limit - 1);
        throw Error(ExitStatus::InvalidInput, file, message);
    }
    swap_uv_sets(mesh, set);
}

void restore_uv_sets(Mesh& mesh, uint32_t set) {
    if (set != 0 && set <= mesh.extra_uvs.size()) swap_uv_sets(mesh, set);
}

}  // namespace meshtex::cli
