// Bands of one zlib stream (zlib_bands.h): libdeflate compresses, the block
// walker (deflate_blocks.h) finds where the last block starts, and the
// final bit is cleared there, as zlib's examples/gzjoin.c does with
// inflate's Z_BLOCK (a whole inflate, which costs several times the walk
// on noisy 16-bit data).
#include "zlib_bands.h"
#include "deflate_blocks.h"

#include <libdeflate.h>
#include <zlib.h>

#include <cassert>
#include <memory>
#include <new>

namespace meshtex::io {

namespace {

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::string deflate_band(const uint8_t* data, size_t size, int level, bool last) {
    assert(level >= 0 && level <= kMaxDeflateLevel);
    std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(libdeflate_alloc_compressor(level));
    if (!compressor) throw std::bad_alloc();
    std::string out(libdeflate_deflate_compress_bound(compressor.get(), size), '\0');
    const size_t n = libdeflate_deflate_compress(compressor.get(), data, size, out.data(), out.size());
    assert(n > 0);
    out.resize(n);
    if (last) return out;
    const DeflateEnds ends = deflate_ends(reinterpret_cast<const uint8_t*>(out.data()), out.size());
    const int padding_bits = int(8 * out.size() - ends.end_bit);
    assert(padding_bits >= 0 && padding_bits < 8);
    out[ends.final_header_bit / 8] &= char(~(1u << (ends.final_header_bit % 8)));
    // An empty stored block: three zero header bits (not final, stored),
    // zeros to the byte boundary, then LEN 0 and NLEN 0xffff.
    out.back() &= char((1u << (8 - padding_bits)) - 1);
    if (padding_bits < 3) out.push_back('\0');
    out.append("\0\0\xff\xff", 4);
    return out;
}

std::string zlib_header(int level) {
    // CMF 0x78: deflate with a 32 KiB window; FLG holds FLEVEL and the
    // check bits that make CMF * 256 + FLG a multiple of 31.
    const char flag = level <= 1 ? '\x01' : level <= 5 ? '\x5e' : level == 6 ? '\x9c' : '\xda';
    return std::string{'\x78', flag};
}

uint32_t adler32(uint32_t adler, const uint8_t* data, size_t size) { return libdeflate_adler32(adler, data, size); }

uint32_t adler32_join(uint32_t first, uint32_t second, size_t second_size) {
    return uint32_t(adler32_combine(first, second, z_off_t(second_size)));
}

}  // namespace meshtex::io
