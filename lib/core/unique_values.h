// Internal to libmeshtex: building a face-varying channel from per-corner
// values, sharing one index between identical values. Used by the OpenMesh
// and CGAL views when they turn per-halfedge data back into a channel.
#pragma once

#include <meshtex/core.h>

#include <array>
#include <bit>
#include <map>

namespace meshtex {

// Maps a value's bits to its index in a channel's value array.
template <size_t N>
using ValueIndex = std::map<std::array<uint64_t, N>, uint32_t>;

// Appends a corner with `value` to `channel`: identical values (bit for bit,
// so -0 and 0 stay apart) share one index, in order of first use.
template <size_t N>
void append_corner_value(Channel& channel, ValueIndex<N>& index, const std::array<double, N>& value) {
    std::array<uint64_t, N> key;
    for (size_t i = 0; i < N; ++i) key[i] = std::bit_cast<uint64_t>(value[i]);
    auto [it, inserted] = index.try_emplace(key, uint32_t(index.size()));
    if (inserted) channel.values.insert(channel.values.end(), value.begin(), value.end());
    channel.indices.push_back(it->second);
}

}  // namespace meshtex
