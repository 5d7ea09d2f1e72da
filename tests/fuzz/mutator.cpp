#include "mutator.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <string_view>

namespace meshtex::fuzz {

namespace {

// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", 2014): a generator whose output is specified bit for bit, so
// runs replay on every platform and standard library, which
// std::uniform_int_distribution does not promise.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform enough in [0, n) for n far below 2^64. Precondition: n > 0.
    size_t below(size_t n) { return size_t(next() % n); }

private:
    uint64_t state_;
};

// Values at the edges of the integer types headers store counts and
// offsets in.
constexpr std::array<uint64_t, 12> kInterestingIntegers{
    0, 1, 2, 0x7f, 0x80, 0xff, 0x7fff, 0xffff, 0x7fffffff, 0x80000000, 0xffffffff, ~0ull};
constexpr std::array<uint8_t, 12> kInterestingBytes{0, 1, 0x7f, 0x80, 0xff, '0', '9', '-', '.', ' ', '\n', 'e'};
// The same edges as text formats write them: counts, indices and floats.
constexpr std::array<std::string_view, 12> kInterestingNumbers{
    "-1", "0", "4294967295", "4294967296", "-2147483649", "99999999999999999999",
    "1e308", "1e309", "-nan", "inf", "0x10", "1e-320"};

struct Mutation {
    const char* name;
    void (*apply)(std::string& bytes, Random& random, std::span<const std::string> corpus);
};

size_t position(const std::string& bytes, Random& random) { return random.below(bytes.size() + 1); }

// A chunk length of up to 1/4 of the input, mostly short.
size_t chunk_length(size_t size, Random& random) {
    const size_t limit = std::max<size_t>(1, size / 4);
    return 1 + random.below(random.below(2) ? std::min<size_t>(limit, 8) : limit);
}

constexpr Mutation kMutations[] = {
    {"flip bit", [](std::string& b, Random& r, std::span<const std::string>) {
         if (!b.empty()) b[r.below(b.size())] ^= char(1u << r.below(8));
     }},
    {"set byte", [](std::string& b, Random& r, std::span<const std::string>) {
         if (b.empty()) return;
         const size_t at = r.below(b.size());
         b[at] = char(r.below(2) ? kInterestingBytes[r.below(kInterestingBytes.size())] : uint8_t(r.next()));
     }},
    {"set integer", [](std::string& b, Random& r, std::span<const std::string>) {
         const size_t width = size_t(1) << r.below(4);   // 1, 2, 4 or 8 bytes
         if (b.size() < width) return;
         const size_t at = r.below(b.size() - width + 1);
         const uint64_t value = kInterestingIntegers[r.below(kInterestingIntegers.size())];
         const bool big_endian = r.below(2);
         for (size_t k = 0; k < width; ++k)
             b[at + k] = char(value >> (8 * (big_endian ? width - 1 - k : k)));
     }},
    {"write number", [](std::string& b, Random& r, std::span<const std::string>) {
         const std::string_view number = kInterestingNumbers[r.below(kInterestingNumbers.size())];
         const size_t at = position(b, r);
         const size_t replaced = std::min(b.size() - at, r.below(number.size() + 1));
         b.replace(at, replaced, number);
     }},
    {"truncate", [](std::string& b, Random& r, std::span<const std::string>) { b.resize(r.below(b.size() + 1)); }},
    {"duplicate chunk", [](std::string& b, Random& r, std::span<const std::string>) {
         if (b.empty()) return;
         const size_t from = r.below(b.size()), length = std::min(chunk_length(b.size(), r), b.size() - from);
         b.insert(position(b, r), b.substr(from, length));
     }},
    {"remove chunk", [](std::string& b, Random& r, std::span<const std::string>) {
         if (b.empty()) return;
         const size_t from = r.below(b.size());
         b.erase(from, chunk_length(b.size(), r));
     }},
    {"splice other seed", [](std::string& b, Random& r, std::span<const std::string> corpus) {
         const std::string& other = corpus[r.below(corpus.size())];
         if (other.empty()) return;
         const size_t from = r.below(other.size()), length = std::min(chunk_length(other.size(), r), other.size() - from);
         b.insert(position(b, r), other.substr(from, length));
     }},
};

}  // namespace

MutatedInput mutated_input(std::span<const std::string> corpus, uint64_t run_seed, uint64_t iteration) {
    assert(!corpus.empty());
    Random random(run_seed * 0x100000001b3ull ^ iteration);
    random.next();   // decorrelates neighbouring iterations' first draws
    MutatedInput input{corpus[iteration % corpus.size()], iteration % corpus.size(), {}};
    const size_t limit = std::max<size_t>(size_t(1) << 20, 2 * input.bytes.size());
    for (size_t n = 1 + random.below(4); n > 0; --n) {
        const Mutation& mutation = kMutations[random.below(std::size(kMutations))];
        mutation.apply(input.bytes, random, corpus);
        if (input.bytes.size() > limit) input.bytes.resize(limit);
        input.steps.push_back(mutation.name);
    }
    return input;
}

}  // namespace meshtex::fuzz
