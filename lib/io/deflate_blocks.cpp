// A deflate block walker (deflate_blocks.h): RFC 1951's block headers and
// canonical Huffman codes, section 3.2, decoded through one flat lookup
// table per code, with the extra bits of lengths and distances skipped.
#include "deflate_blocks.h"

#include <array>
#include <cassert>
#include <cstring>
#include <vector>

namespace meshtex::io {

namespace {

// Reads bits least significant first at an absolute bit position; the
// stream is followed by at least 8 readable bytes (see deflate_ends).
struct Bits {
    const uint8_t* data;
    size_t pos = 0;
    uint64_t peek() const {
        uint64_t word;
        std::memcpy(&word, data + (pos >> 3), 8);
        return word >> (pos & 7);   // at least 57 valid bits
    }
    unsigned take(int n) {
        const unsigned v = unsigned(peek() & ((uint64_t(1) << n) - 1));
        pos += size_t(n);
        return v;
    }
};

// A canonical Huffman code as a table indexed by the next `bits` stream
// bits: symbol << 4 | code length.
struct Code {
    std::vector<uint16_t> table;
    int bits = 0;

    void build(const uint8_t* lengths, int count) {
        int max = 1;
        std::array<int, 16> per_length{};
        for (int s = 0; s < count; ++s) {
            ++per_length[lengths[s]];
            max = std::max<int>(max, lengths[s]);
        }
        per_length[0] = 0;
        std::array<unsigned, 16> next{};
        for (int len = 1, code = 0; len <= 15; ++len) next[len] = code = (code + per_length[len - 1]) << 1;
        bits = max;
        table.assign(size_t(1) << max, 0);
        for (int s = 0; s < count; ++s) {
            const int len = lengths[s];
            if (len == 0) continue;
            unsigned code = next[len]++, reversed = 0;
            for (int k = 0; k < len; ++k) reversed |= (code >> k & 1) << (len - 1 - k);
            for (size_t i = reversed; i < table.size(); i += size_t(1) << len) table[i] = uint16_t(s << 4 | len);
        }
    }

    int decode(Bits& in) const {
        const uint16_t entry = table[in.peek() & ((uint64_t(1) << bits) - 1)];
        assert((entry & 15) != 0);
        in.pos += entry & 15;
        return entry >> 4;
    }
};

int length_extra_bits(int symbol) { return symbol < 265 || symbol == 285 ? 0 : (symbol - 261) / 4; }
int distance_extra_bits(int symbol) { return symbol < 4 ? 0 : symbol / 2 - 1; }

void read_dynamic_codes(Bits& in, Code& literals, Code& distances) {
    static constexpr uint8_t kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    const int nlit = int(in.take(5)) + 257, ndist = int(in.take(5)) + 1, nclen = int(in.take(4)) + 4;
    uint8_t clen[19] = {};
    for (int i = 0; i < nclen; ++i) clen[kOrder[i]] = uint8_t(in.take(3));
    Code lengths_code;
    lengths_code.build(clen, 19);
    uint8_t lengths[288 + 32] = {};
    for (int i = 0; i < nlit + ndist;) {
        const int symbol = lengths_code.decode(in);
        if (symbol < 16) {
            lengths[i++] = uint8_t(symbol);
            continue;
        }
        const uint8_t value = symbol == 16 ? lengths[i - 1] : 0;
        const int repeat = symbol == 16 ? 3 + int(in.take(2)) : symbol == 17 ? 3 + int(in.take(3)) : 11 + int(in.take(7));
        for (int k = 0; k < repeat; ++k) lengths[i++] = value;
    }
    literals.build(lengths, nlit);
    distances.build(lengths + nlit, ndist);
}

void fixed_codes(Code& literals, Code& distances) {
    uint8_t lengths[288 + 30];
    for (int s = 0; s < 288; ++s) lengths[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
    for (int s = 0; s < 30; ++s) lengths[288 + s] = 5;
    literals.build(lengths, 288);
    distances.build(lengths + 288, 30);
}

void skip_symbols(Bits& in, const Code& literals, const Code& distances) {
    for (;;) {
        const int symbol = literals.decode(in);
        if (symbol < 256) continue;
        if (symbol == 256) return;
        in.pos += size_t(length_extra_bits(symbol));
        in.pos += size_t(distance_extra_bits(distances.decode(in)));
    }
}

}  // namespace

DeflateEnds deflate_ends(const uint8_t* data, size_t size) {
    // Eight zero bytes past the end, so every peek stays inside the buffer.
    std::vector<uint8_t> padded(size + 8, 0);
    std::memcpy(padded.data(), data, size);
    Bits in{padded.data()};
    Code literals, distances, fixed_literals, fixed_distances;
    fixed_codes(fixed_literals, fixed_distances);
    DeflateEnds ends;
    for (bool final = false; !final;) {
        ends.final_header_bit = in.pos;
        final = in.take(1) != 0;
        const unsigned type = in.take(2);
        assert(type != 3);
        if (type == 0) {
            in.pos = (in.pos + 7) & ~size_t(7);
            const unsigned length = in.take(16);
            in.pos += 16 + 8 * size_t(length);
        } else if (type == 1) {
            skip_symbols(in, fixed_literals, fixed_distances);
        } else {
            read_dynamic_codes(in, literals, distances);
            skip_symbols(in, literals, distances);
        }
        assert(in.pos <= 8 * size);
    }
    ends.end_bit = in.pos;
    return ends;
}

}  // namespace meshtex::io
