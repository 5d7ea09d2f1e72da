// Union-find over 0..n-1 with path halving, the smaller index as the root,
// so roots do not depend on the order of the joins. Internal to check.
#pragma once

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace meshtex::check {

class DisjointSets {
public:
    explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    void join(uint32_t a, uint32_t b) {
        a = find(a), b = find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<uint32_t> parent_;
};

}  // namespace meshtex::check
