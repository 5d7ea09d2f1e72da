// What a fuzz target is: one reader of io.h called on arbitrary bytes. Each
// tests/fuzz/fuzz_<reader>.cpp defines read_input for its reader and the
// libFuzzer entry point over it; the same file links either with libFuzzer
// (MESHTEX_FUZZ=ON, clang) or with fuzz_driver.cpp, our portable
// mutation driver (docs/fuzzing.md).
//
// The contract under test (io.h): a reader either returns a mesh that
// satisfies find_mesh_defect(), or throws Error(InvalidInput) or
// Error(Unsupported) with a one-line message. Anything else is a finding:
// another exception, another exit status, a broken mesh, a crash, a
// sanitizer report, an input that takes too long.
#pragma once

#include <meshtex/core.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace meshtex::fuzz {

// Defined by each target: reads `bytes` with the target's reader. Returns
// true when the reader accepted them, false when it rejected them with a
// documented error; everything else escapes (an exception) or aborts.
bool read_input(std::string_view bytes);

// A contract breach the target noticed itself (not an exception a reader
// threw): the driver and libFuzzer report it as a finding.
struct Finding : std::logic_error {
    using std::logic_error::logic_error;
};

// Runs `read`; true if it returned, false if it threw one of the errors a
// reader documents. Other Error statuses, messages of more than one line
// (the programs print them as one diagnostic line) and other exceptions
// escape.
template <class Read>
bool accepted(Read&& read) {
    try {
        read();
        return true;
    } catch (const Error& e) {
        if (e.status() != ExitStatus::InvalidInput && e.status() != ExitStatus::Unsupported)
            throw Finding("Error with exit status " + std::to_string(int(e.status())) + ": " + e.what());
        if (std::string_view(e.what()).find('\n') != std::string_view::npos ||
            e.where().find('\n') != std::string::npos)
            throw Finding(std::string("Error message of more than one line: ") + e.what());
        return false;
    }
}

// A read mesh must hold what io.h promises.
inline void expect_valid(const Mesh& mesh) {
    if (std::string defect = find_mesh_defect(mesh); !defect.empty())
        throw Finding("the reader returned a broken mesh: " + defect);
}

// libFuzzer's view of read_input: a Finding or any other exception
// escaping here aborts, which libFuzzer reports as a crash with its input.
inline int run_input(const uint8_t* data, size_t size) {
    read_input(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}

}  // namespace meshtex::fuzz
