// Bands of one zlib stream (zlib_bands.h): libdeflate compresses, zlib's
// inflate with Z_BLOCK finds where the last block starts (the technique of
// zlib's examples/gzjoin.c), and the final bit is cleared there.
#include "zlib_bands.h"

#include <libdeflate.h>
#include <zlib.h>

#include <cassert>
#include <memory>
#include <new>

namespace meshtex::io {

namespace {

struct BandEnds {
    size_t last_header_bit = 0;   // bit offset of the final block's header
    int padding_bits = 0;         // unused bits in the last byte
};

// Inflates raw deflate data only to learn its block boundaries: inflate
// returns at each block's end with data_type holding 128, plus 64 after the
// final block, plus the unused bits of the last byte it took (zlib.h,
// Z_BLOCK).
BandEnds band_ends(const std::string& deflated) {
    z_stream z{};
    [[maybe_unused]] int status = inflateInit2(&z, -15);
    assert(status == Z_OK);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(deflated.data()));
    z.avail_in = uInt(deflated.size());
    auto sink = std::make_unique<Bytef[]>(1 << 16);
    BandEnds ends;
    size_t boundary = 0;
    for (;;) {
        z.next_out = sink.get();
        z.avail_out = 1 << 16;
        status = inflate(&z, Z_BLOCK);
        if (status == Z_STREAM_END) break;
        assert(status == Z_OK);
        // At a block's end: before the next header, or (64) after the
        // final block, whose padding the next call would discard.
        if (!(z.data_type & 128)) continue;
        if (z.data_type & 64)
            ends.padding_bits = z.data_type & 7;
        else
            boundary = size_t(z.total_in) * 8 - size_t(z.data_type & 7);
    }
    ends.last_header_bit = boundary;
    assert(z.total_in == deflated.size());
    inflateEnd(&z);
    return ends;
}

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
    const BandEnds ends = band_ends(out);
    out[ends.last_header_bit / 8] &= char(~(1u << (ends.last_header_bit % 8)));
    // An empty stored block: three zero header bits (not final, stored),
    // zeros to the byte boundary, then LEN 0 and NLEN 0xffff.
    out.back() &= char((1u << (8 - ends.padding_bits)) - 1);
    if (ends.padding_bits < 3) out.push_back('\0');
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
