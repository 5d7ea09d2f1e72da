// Deduplicated face-varying UV channels in corner order (projection_internal.h).
#include "projection_internal.h"

#include <bit>

namespace meshtex::uv::detail {

static constexpr uint32_t unassigned = UINT32_MAX;

UvChannelBuilder::UvChannelBuilder(size_t dense_keys, size_t corners) : keyed_(dense_keys, unassigned) {
    channel_.indices.resize(corners);
}

uint32_t UvChannelBuilder::add(Vec2 uv) {
    channel_.values.insert(channel_.values.end(), {uv.x, uv.y});
    return uint32_t(channel_.value_count() - 1);
}

void UvChannelBuilder::set_keyed(size_t corner, size_t key, Vec2 uv) {
    if (keyed_[key] == unassigned) keyed_[key] = add(uv);
    channel_.indices[corner] = keyed_[key];
}

void UvChannelBuilder::set_exact(size_t corner, Vec2 uv) {
    // +0.0 for -0.0, so values equal as numbers share one entry.
    std::pair<uint64_t, uint64_t> bits{std::bit_cast<uint64_t>(uv.x + 0.0), std::bit_cast<uint64_t>(uv.y + 0.0)};
    auto [it, added] = exact_.try_emplace(bits, 0);
    if (added) it->second = add(uv);
    channel_.indices[corner] = it->second;
}

}  // namespace meshtex::uv::detail
