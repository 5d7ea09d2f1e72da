// The deflate block walker (lib/io/deflate_blocks.cpp) against zlib's own
// reading of the same streams: inflate with Z_BLOCK stops at every block
// boundary and says which block is the last, for libdeflate's output at
// every level over stored, fixed and dynamic blocks.
#include "../../lib/io/deflate_blocks.h"

#include <gtest/gtest.h>
#include <libdeflate.h>
#include <zlib.h>

#include <cmath>
#include <string>
#include <vector>

namespace meshtex::io {
namespace {

// zlib's answer: the bit where the final block's header starts and the bit
// after its end-of-block code.
DeflateEnds zlib_ends(const std::string& deflated) {
    z_stream z{};
    EXPECT_EQ(inflateInit2(&z, -15), Z_OK);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(deflated.data()));
    z.avail_in = uInt(deflated.size());
    std::vector<Bytef> sink(1 << 16);
    DeflateEnds ends;
    for (;;) {
        z.next_out = sink.data();
        z.avail_out = uInt(sink.size());
        const int status = inflate(&z, Z_BLOCK);
        if (status == Z_STREAM_END) break;
        EXPECT_EQ(status, Z_OK);
        if (status != Z_OK) break;
        if (!(z.data_type & 128)) continue;
        const size_t bit = size_t(z.total_in) * 8 - size_t(z.data_type & 7);
        (z.data_type & 64 ? ends.end_bit : ends.final_header_bit) = bit;
    }
    inflateEnd(&z);
    return ends;
}

std::vector<std::string> contents() {
    uint32_t state = 7;
    std::string noise(300000, '\0'), smooth(300000, '\0'), words;
    for (char& c : noise) c = char((state = state * 1664525u + 1013904223u) >> 24);
    for (size_t i = 0; i < smooth.size(); ++i)
        smooth[i] = char(128 + 100 * std::sin(0.001 * double(i)) + ((state = state * 1664525u + 1013904223u) >> 30));
    for (int i = 0; i < 20000; ++i) words += "word" + std::to_string(i % 97) + " ";
    return {noise, smooth, std::string(100000, '\0'), words, "x", std::string(70000, 'a')};
}

TEST(DeflateBlocks, FinalBlockWhereZlibFindsItAtEveryLevel) {
    const std::vector<std::string> inputs = contents();
    for (int level = 0; level <= 12; ++level) {
        libdeflate_compressor* compressor = libdeflate_alloc_compressor(level);
        ASSERT_NE(compressor, nullptr);
        for (size_t k = 0; k < inputs.size(); ++k) {
            std::string out(libdeflate_deflate_compress_bound(compressor, inputs[k].size()), '\0');
            out.resize(libdeflate_deflate_compress(compressor, inputs[k].data(), inputs[k].size(), out.data(),
                                                   out.size()));
            const DeflateEnds expected = zlib_ends(out);
            const DeflateEnds got = deflate_ends(reinterpret_cast<const uint8_t*>(out.data()), out.size());
            EXPECT_EQ(got.final_header_bit, expected.final_header_bit) << "level " << level << ", input " << k;
            EXPECT_EQ(got.end_bit, expected.end_bit) << "level " << level << ", input " << k;
            EXPECT_EQ((got.end_bit + 7) / 8, out.size()) << "level " << level << ", input " << k;
        }
        libdeflate_free_compressor(compressor);
    }
}

}  // namespace
}  // namespace meshtex::io
