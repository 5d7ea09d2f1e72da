// Fuzz target: meshtex-revolve's profile reader (read_profile), which
// promises finite points or Error(InvalidInput).
#include "fuzz_target.h"

#include <meshtex/io.h>

#include <cmath>

bool meshtex::fuzz::read_input(std::string_view bytes) {
    return accepted([&] {
        for (Vec2 point : read_profile(bytes, "fuzz.profile"))
            if (!std::isfinite(point.x) || !std::isfinite(point.y))
                throw Finding("read_profile returned a point that is not finite");
    });
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return meshtex::fuzz::run_input(data, size); }
