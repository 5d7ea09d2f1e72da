// Internal to the io module: EXT_meshopt_compression, the buffer view codec
// of meshoptimizer (zeux/meshoptimizer), through Debian's libmeshoptimizer.
// The reader decodes compressed buffer views with decode_meshopt; the writer
// compresses its quantised streams with the encode_ functions.
#pragma once

#include <meshtex/io.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::io::gltf {

// A compressed buffer view as the extension object describes it.
struct MeshoptView {
    std::string_view source;  // the compressed bytes (extension buffer, byteOffset, byteLength)
    uint64_t count = 0;       // elements
    uint64_t stride = 0;      // bytes per element
    std::string mode;         // "ATTRIBUTES", "TRIANGLES" or "INDICES"
    std::string filter;       // "NONE", "OCTAHEDRAL", "QUATERNION" or "EXPONENTIAL"
};

// The largest ratio of decoded to compressed bytes the codec can reach (the
// vertex codec's best case is 2 header bits per 16 bytes); a view that
// claims more is not meshopt data, so no allocation exceeds this multiple of
// the input.
inline constexpr uint64_t kMeshoptMaxRatio = 64;

// Decodes a view into count * stride bytes, the filter applied. Checks mode,
// filter and stride against the extension's rules before calling the codec
// (whose preconditions are asserts), and the decoded size against
// kMeshoptMaxRatio. Bad, truncated or trailing-garbage data is
// Error(InvalidInput) named for options.name at `where`; an unknown mode or
// filter is Error(Unsupported). O(count * stride).
std::string decode_meshopt(const MeshoptView& view, const MeshReadOptions& options, const std::string& where);

// meshopt_encodeVertexBuffer over `count` elements of `stride` bytes
// (stride a multiple of 4, at most 256). Deterministic.
std::string encode_meshopt_attributes(const void* data, size_t count, size_t stride);
// meshopt_encodeIndexBuffer over a triangle list (indices.size() a multiple
// of 3, every index below vertex_count). Deterministic.
std::string encode_meshopt_triangles(const std::vector<uint32_t>& indices, size_t vertex_count);
// meshopt_encodeIndexSequence over any index list, order kept exactly.
std::string encode_meshopt_sequence(const std::vector<uint32_t>& indices, size_t vertex_count);

}  // namespace meshtex::io::gltf
