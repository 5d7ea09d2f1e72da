// DisjointSets: the sets are the components of the joins, and every root is
// its set's smallest index whatever the order of the joins.
#include <meshtex/disjoint_sets.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace meshtex {
namespace {

std::vector<uint32_t> roots(DisjointSets& sets) {
    std::vector<uint32_t> r(sets.size());
    for (uint32_t i = 0; i < r.size(); ++i) r[i] = sets.find(i);
    return r;
}

TEST(DisjointSets, StartsAsSingletons) {
    DisjointSets sets(4);
    EXPECT_EQ(roots(sets), (std::vector<uint32_t>{0, 1, 2, 3}));
}

TEST(DisjointSets, RootIsTheSmallestIndexForEveryJoinOrder) {
    // Components {0, 3, 5}, {1, 6}, {2}, {4, 7} from five joins.
    std::vector<std::pair<uint32_t, uint32_t>> joins{{5, 3}, {3, 0}, {6, 1}, {7, 4}, {0, 5}};
    const std::vector<uint32_t> expected{0, 1, 2, 0, 4, 0, 1, 4};
    std::sort(joins.begin(), joins.end());
    do {
        for (bool swapped : {false, true}) {
            DisjointSets sets(8);
            for (auto [a, b] : joins) swapped ? sets.join(b, a) : sets.join(a, b);
            EXPECT_EQ(roots(sets), expected);
        }
    } while (std::next_permutation(joins.begin(), joins.end()));
}

TEST(DisjointSets, JoiningOneSetTwiceChangesNothing) {
    DisjointSets sets(3);
    sets.join(2, 1);
    sets.join(1, 2);
    sets.join(2, 2);
    EXPECT_EQ(roots(sets), (std::vector<uint32_t>{0, 1, 1}));
}

TEST(DisjointSets, LongChainFindsItsRoot) {
    const uint32_t n = 100000;
    DisjointSets sets(n);
    for (uint32_t i = n - 1; i > 0; --i) sets.join(i, i - 1);
    for (uint32_t i = 0; i < n; i += 997) EXPECT_EQ(sets.find(i), 0u);
}

}  // namespace
}  // namespace meshtex
