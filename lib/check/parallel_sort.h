// A deterministic parallel sort over core's parallel loops. Internal to the
// check module.
#pragma once

#include <meshtex/core.h>

#include <algorithm>
#include <vector>

namespace meshtex::check {

// Sorts `values` by `less`: chunks of `grain` sorted at once, then merged
// pairwise (std::merge, stable) in rounds. The chunks and merges do not
// depend on the thread count, so neither does the order of equal elements.
// Cost O(n log n), with a last merge of n elements on one thread; n extra
// elements of memory.
template <class T, class Less>
void parallel_sort(std::vector<T>& values, Less less, size_t grain = size_t(1) << 16) {
    const size_t n = values.size();
    if (grain == 0) grain = 1;
    parallel_for(n, grain, [&](size_t b, size_t e) { std::sort(values.begin() + b, values.begin() + e, less); });
    if (n <= grain) return;
    std::vector<T> buffer(n);
    std::vector<T>*from = &values, *to = &buffer;
    for (size_t width = grain; width < n; width *= 2) {
        parallel_for((n + 2 * width - 1) / (2 * width), 1, [&](size_t b, size_t e) {
            for (size_t pair = b; pair < e; ++pair) {
                const size_t lo = pair * 2 * width, mid = std::min(n, lo + width), hi = std::min(n, lo + 2 * width);
                std::merge(from->begin() + lo, from->begin() + mid, from->begin() + mid, from->begin() + hi,
                           to->begin() + lo, less);
            }
        });
        std::swap(from, to);
    }
    if (from != &values) values = std::move(*from);
}

}  // namespace meshtex::check
