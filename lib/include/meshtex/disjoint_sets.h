// meshtex core: union-find over the indices 0 .. n-1, for the connected
// components the library counts and labels (mesh components and fans in the
// statistics and the checks, UV charts, normal-map islands).
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace meshtex {

// Disjoint sets with path halving. Joining two sets makes the smaller of
// their roots the root of both, so every root is the smallest index of its
// set: roots, and any numbering taken from them in index order, do not
// depend on the order of the joins. (No union by rank, which would lose
// that; with path halving alone, find and join cost amortised O(log n),
// Tarjan and van Leeuwen 1984.) Memory: one uint32_t per element.
class DisjointSets {
public:
    // count singleton sets {0}, {1}, ... {count - 1}; count < 2^32.
    explicit DisjointSets(size_t count) : parent_(count) {
        std::iota(parent_.begin(), parent_.end(), uint32_t(0));
    }

    // The root of x's set (its smallest index); x < size(). Halves the path
    // from x on the way, hence not const.
    uint32_t find(uint32_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
        return x;
    }

    // Merges the sets of a and b (no-op when they are one set); a, b < size().
    void join(uint32_t a, uint32_t b) {
        a = find(a), b = find(b);
        if (a < b) parent_[b] = a;
        else if (b < a) parent_[a] = b;
    }

    size_t size() const { return parent_.size(); }

private:
    std::vector<uint32_t> parent_;
};

}  // namespace meshtex
