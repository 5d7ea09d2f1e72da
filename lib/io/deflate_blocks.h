// Where the blocks of a raw deflate stream (RFC 1951) lie, found by
// decoding its Huffman codes without producing output: what zlib_bands
// needs to reopen a band libdeflate has closed. Internal to the io module.
#pragma once

#include <cstddef>
#include <cstdint>

namespace meshtex::io {

struct DeflateEnds {
    size_t final_header_bit = 0;   // bit offset of the final block's header
    size_t end_bit = 0;            // bit offset just past its end-of-block code
};

// Walks `size` bytes of a valid raw deflate stream (precondition: as
// libdeflate wrote it; damaged data is not diagnosed) and returns where its
// final block starts and ends. Cost: one table lookup per symbol and a
// table build per block, a fraction of a real inflate.
DeflateEnds deflate_ends(const uint8_t* data, size_t size);

}  // namespace meshtex::io
