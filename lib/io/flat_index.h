// Internal to the io module: an insert-only hash index from small fixed-size
// keys (bit patterns of attribute values, tuples of value indices) to dense
// indices in order of first insertion. Open addressing with linear probing
// over a power-of-two table of 32-bit slots: no node allocations, so welding
// millions of vertices costs a fraction of std::unordered_map's time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace meshtex::io {

template <class Word, size_t N>
class FlatIndex {
public:
    using Key = std::array<Word, N>;

    // `expected`: roughly how many distinct keys will be inserted (the table
    // grows past it if needed).
    explicit FlatIndex(size_t expected) {
        keys_.reserve(expected);
        resize(expected);
    }

    // The index of `key`, inserting it as the next index if it is new;
    // `second` is true when it was inserted.
    std::pair<uint32_t, bool> insert(const Key& key) {
        if (2 * (keys_.size() + 1) > slots_.size()) resize(2 * slots_.size());
        for (size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
            uint32_t slot = slots_[i];
            if (slot == kEmpty) {
                slots_[i] = uint32_t(keys_.size());
                keys_.push_back(key);
                return {slots_[i], true};
            }
            if (keys_[slot] == key) return {slot, false};
        }
    }

    // Distinct keys in order of first insertion.
    const std::vector<Key>& keys() const { return keys_; }

    // splitmix64's finaliser folded over the words. The table uses its low
    // bits, so a caller may shard keys by the high ones.
    static size_t hash(const Key& key) {
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (Word w : key) {
            h ^= uint64_t(w);
            h *= 0xBF58476D1CE4E5B9ull;
            h ^= h >> 31;
        }
        h *= 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 29));
    }

private:
    static constexpr uint32_t kEmpty = UINT32_MAX;

    void resize(size_t capacity) {
        size_t size = 16;
        while (size < 2 * capacity) size <<= 1;
        slots_.assign(size, kEmpty);
        mask_ = size - 1;
        for (uint32_t k = 0; k < keys_.size(); ++k) {
            size_t i = hash(keys_[k]) & mask_;
            while (slots_[i] != kEmpty) i = (i + 1) & mask_;
            slots_[i] = k;
        }
    }

    std::vector<uint32_t> slots_;
    std::vector<Key> keys_;
    size_t mask_ = 0;
};

}  // namespace meshtex::io
