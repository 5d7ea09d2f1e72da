// The temporary files of atomic output (output_files.cpp), tracked so that
// none outlives the process: removed when the run fails (Program), when a
// SIGINT, SIGTERM or SIGHUP ends it (a handler that unlinks them and then
// re-raises the signal, so the parent still sees death by that signal), and,
// for a run killed by SIGKILL, by the next run that writes the same output.
//
// A temporary's name carries its writer's process id,
// ".TARGET.tmp-PID-XXXXXX", which is what makes the sweep safe: a stale
// temporary is one whose writer no longer runs.
#pragma once

#include <string>

namespace meshtex::cli {

// Creates the temporary for `target` beside it (mkstemp, mode 0600 until the
// caller sets it), registered for removal on those signals before any byte
// is written. Returns the open descriptor and stores the name in `temp`;
// -1 with errno set on failure (nothing registered).
int create_temporary(const std::string& target, std::string& temp);

// Unregisters `temp` and renames it onto `target`, with the signals
// blocked so a signal cannot fall between the two. Returns rename()'s result.
int commit_temporary(const std::string& temp, const std::string& target);

// Unregisters and unlinks `temp`.
void remove_temporary(const std::string& temp);

// Removes the temporaries of `target` that earlier runs left behind: those
// named for it whose writer process no longer exists and which are older
// than this process (".TARGET.tmp-XXXXXX", the name before process ids were
// added, only by age). Another live run's temporaries are never touched.
// Returns how many were removed.
int sweep_stale_temporaries(const std::string& target);

}  // namespace meshtex::cli
