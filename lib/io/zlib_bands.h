// One zlib stream (RFC 1950) made of bands deflated independently, as pigz
// does, so every core compresses a band of its own. libdeflate compresses
// whole buffers only and ends each with a final block; a band that is not
// the last has that block's BFINAL bit cleared and an empty stored block
// appended (the byte-aligned boundary of zlib's Z_SYNC_FLUSH), so the bands
// joined in order are one valid deflate stream (RFC 1951). The Adler-32 of
// the whole is combined from the bands'. Internal to the io module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace meshtex::io {

// libdeflate's levels: 0 stores, 1 is fastest, 12 smallest.
inline constexpr int kMaxDeflateLevel = 12;

// Deflates `size` bytes at `level` (0-12) into raw deflate data that ends
// with the final block when `last`, else byte-aligned and open for the next
// band. Cost: libdeflate's compression plus a walk over the result's
// Huffman codes to find its last block header (libdeflate does not report
// it).
std::string deflate_band(const uint8_t* data, size_t size, int level, bool last);

// The two-byte zlib header of a stream deflated at libdeflate `level`: a
// 32 KiB window and FLEVEL from the level (informative only).
std::string zlib_header(int level);

// Adler-32 of `size` bytes, starting from `adler` (1 for a new stream).
uint32_t adler32(uint32_t adler, const uint8_t* data, size_t size);

// The Adler-32 of A then B from adler(A), adler(B) and B's length.
uint32_t adler32_join(uint32_t first, uint32_t second, size_t second_size);

}  // namespace meshtex::io
