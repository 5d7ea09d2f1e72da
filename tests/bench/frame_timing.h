// Timing helpers the in-process render benchmarks share
// (render_frames.cpp, render_llvmpipe.cpp): both sides timed the same way.
#pragma once

#include <algorithm>
#include <ctime>
#include <vector>

namespace meshtex::bench {

// CPU seconds of the whole process (every thread).
inline double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The median of `v` (0 for none).
inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace meshtex::bench
