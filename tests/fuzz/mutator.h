// The portable driver's mutations (fuzz_driver.cpp): the ones that find
// reader bugs in practice, as AFL's deterministic and havoc stages and
// libFuzzer's default mutators apply them to a valid file: bit flips, byte
// sets, interesting integers and numbers written over the data, truncation,
// chunks duplicated, removed or spliced in from another seed. Unlike
// libFuzzer's they are seeded and independent of earlier runs: input i of a
// run depends only on (corpus, run seed, i), so any finding replays alone.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace meshtex::fuzz {

struct MutatedInput {
    std::string bytes;
    size_t seed_index;                  // the corpus entry it started from
    std::vector<std::string> steps;     // what was done, for the finding's report
};

// Input `iteration` of a run seeded with `run_seed`: corpus entry
// iteration % corpus.size(), mutated 1 to 4 times, at most 1 MiB or twice
// the seed. Precondition: corpus not empty.
MutatedInput mutated_input(std::span<const std::string> corpus, uint64_t run_seed, uint64_t iteration);

}  // namespace meshtex::fuzz
