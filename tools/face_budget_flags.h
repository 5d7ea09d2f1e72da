// The face budget of a --tolerance refinement, --max-faces and --best-effort,
// shared by the programs that refine to a tolerance (meshtex-subdivide,
// meshtex-displace) so both spell and explain them the same way.
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>

namespace meshtex {

inline void add_face_budget_flags(CLI::App& app, size_t& max_faces, bool& best_effort) {
    app.add_option("--max-faces", max_faces,
                   "With --tolerance: the most output faces; when the tolerance needs more, the output is the finest "
                   "within the budget, with a warning and exit status 1 (unless --best-effort)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_flag("--best-effort", best_effort,
                 "With --tolerance: exit 0 when a limit (--max-faces) stops the refinement before the tolerance "
                 "is met (the warning stays)");
}

}  // namespace meshtex
