// OpenEXR headers read by hand, not through OpenEXR: the point is to look
// before OpenEXR does. The layout (OpenEXR's "File Layout" document): magic
// number, version and flags, then each part's attributes as (name, type
// name, int32 size, value) ending with an empty name, then each part's
// chunk offset table, 8 bytes per chunk.
#include "exr_header.h"

#include <meshtex/core.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace meshtex::io {

namespace {

[[noreturn]] void invalid(const std::string& name, const std::string& what) {
    throw Error(ExitStatus::InvalidInput, name, what);
}

int32_t int32_at(std::string_view bytes, size_t at) {
    uint32_t value = 0;
    for (int k = 3; k >= 0; --k) value = value << 8 | uint8_t(bytes[at + size_t(k)]);
    return int32_t(value);
}

// What a part's header claims about its pixels.
struct PartClaims {
    std::optional<std::string_view> data_window, channels, tiles;
    int compression = -1;
    bool deep = false;
};

// Scanlines per chunk of each compression (OpenEXR's ImfCompression.h
// order: none, RLE, ZIPS, ZIP, PIZ, PXR24, B44, B44A, DWAA, DWAB). An
// unknown one counts as the largest, so its chunk count is not overstated.
int lines_per_chunk(int compression) {
    constexpr int lines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    return compression >= 0 && compression < 10 ? lines[compression] : 256;
}

// The most raw bytes each compression makes of one stored byte (a chunk
// that would not shrink is stored raw, so never less than 1): RLE's runs
// of 128 in 2 bytes; deflate's 1032:1 for ZIP, ZIPS and PXR24 (whose 24-bit
// floats add 4/3) and as a bound on PIZ's Huffman runs (255 values in 9
// bits at least, about 450:1); B44's 4x4 blocks in 14 bytes, or 3 when
// flat (B44A); DWA's two bytes of DC and end-of-block code per 64 halves
// behind deflate (33024). 0: unknown, not checked.
double raw_bytes_per_byte(int compression) {
    constexpr double ratio[] = {1, 64, 1032, 1032, 1032, 1376, 32.0 / 14, 32.0 / 3, 33024, 33024};
    return compression >= 0 && compression < 10 ? ratio[compression] : 0;
}

// Bytes per pixel of a row over `channels`, or 0 when a channel is
// subsampled (its rows are not every row's).
int64_t pixel_bytes(std::string_view channels) {
    int64_t bytes = 0;
    size_t at = 0;
    while (at < channels.size() && channels[at] != '\0') {
        size_t end = channels.find('\0', at);
        if (end == std::string_view::npos || channels.size() - end < 17) return 0;
        if (int32_at(channels, end + 9) != 1 || int32_at(channels, end + 13) != 1) return 0;
        bytes += int32_at(channels, end + 1) == 1 ? 2 : 4;   // half, else uint or float
        at = end + 17;
    }
    return bytes;
}

// A single-part scanline file's chunks, from its offset table at `table`:
// each must lie inside the file, and its rows must be no more than its
// compression can make of its stored bytes. OpenEXR sizes its buffers by
// the rows before it reads a chunk's data.
void check_chunks(const PartClaims& part, std::string_view bytes, size_t table, int64_t chunks,
                  const std::string& name) {
    const int64_t row_bytes = pixel_bytes(*part.channels);
    const double ratio = raw_bytes_per_byte(part.compression);
    if (row_bytes == 0 || ratio == 0) return;
    const int64_t width = int64_t(int32_at(*part.data_window, 8)) - int32_at(*part.data_window, 0) + 1;
    const int64_t height = int64_t(int32_at(*part.data_window, 12)) - int32_at(*part.data_window, 4) + 1;
    const int64_t lines = lines_per_chunk(part.compression);
    for (int64_t i = 0; i < chunks; ++i) {
        uint64_t offset = 0;
        for (int k = 7; k >= 0; --k) offset = offset << 8 | uint8_t(bytes[table + 8 * size_t(i) + size_t(k)]);
        if (offset > bytes.size() || bytes.size() - offset < 8)
            invalid(name, fmt::format("EXR chunk {} lies past the end of the file", i));
        const int64_t stored = int32_at(bytes, size_t(offset) + 4);
        if (stored < 0 || uint64_t(stored) > bytes.size() - offset - 8)
            invalid(name, fmt::format("EXR chunk {} claims {} bytes, more than the file holds", i, stored));
        const int64_t rows = std::min(lines, height - i * lines);
        const double raw = double(width) * double(rows) * double(row_bytes);
        if (raw > std::max(1.0, double(stored)) * ratio)
            invalid(name, fmt::format("EXR chunk {} of {} x {} pixels cannot come from its {} stored bytes", i,
                                      width, rows, stored));
    }
}

// Samples in a width x height window over `channels` (a chlist value: name,
// int32 pixel type, 4 bytes of flags, int32 x and y sampling, per channel;
// an empty name ends it). The count of channels is returned too.
double samples_of(std::string_view channels, int64_t width, int64_t height, int& count) {
    double samples = 0;
    count = 0;
    size_t at = 0;
    while (at < channels.size() && channels[at] != '\0') {
        size_t end = channels.find('\0', at);
        if (end == std::string_view::npos || channels.size() - end < 17) break;
        int64_t x_sampling = std::max(1, int32_at(channels, end + 9));
        int64_t y_sampling = std::max(1, int32_at(channels, end + 13));
        samples += double((width + x_sampling - 1) / x_sampling) * double((height + y_sampling - 1) / y_sampling);
        ++count;
        at = end + 17;
    }
    return samples;
}

// The data-window checks of one part; its chunk count is added to `chunks`.
void check_part(const PartClaims& part, bool tiled, std::string_view bytes, const std::string& name,
                double& chunks) {
    if (part.deep || !part.data_window || part.data_window->size() != 16 || !part.channels) return;
    const int64_t width = int64_t(int32_at(*part.data_window, 8)) - int32_at(*part.data_window, 0) + 1;
    const int64_t height = int64_t(int32_at(*part.data_window, 12)) - int32_at(*part.data_window, 4) + 1;
    if (width <= 0 || height <= 0) return;   // OpenEXR names that
    int channel_count = 0;
    const double samples = samples_of(*part.channels, width, height, channel_count);
    if (samples > kExrSamplesPerByte * double(bytes.size()))
        invalid(name, fmt::format("EXR data window of {} x {} pixels x {} channels claims more samples than a "
                                  "file of {} bytes can hold",
                                  width, height, channel_count, bytes.size()));
    if (tiled && part.tiles && part.tiles->size() == 9) {
        const int64_t tile_x = std::max<int64_t>(1, uint32_t(int32_at(*part.tiles, 0)));
        const int64_t tile_y = std::max<int64_t>(1, uint32_t(int32_at(*part.tiles, 4)));
        // Level 0's tiles only: mipmap and ripmap levels add more.
        chunks += double((width + tile_x - 1) / tile_x) * double((height + tile_y - 1) / tile_y);
    } else if (!tiled) {
        const int64_t lines = lines_per_chunk(part.compression);
        chunks += double((height + lines - 1) / lines);
    }
}

}  // namespace

void check_exr_header(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 8 || bytes.substr(0, 4) != std::string_view("\x76\x2f\x31\x01", 4)) return;
    const uint8_t flags = uint8_t(bytes[5]);   // version bits 8 to 15
    const bool single_tiled = flags & 0x02, deep = flags & 0x08, multipart = flags & 0x10;
    size_t at = 8;
    auto next_string = [&]() -> std::optional<std::string_view> {
        const size_t end = bytes.find('\0', at);
        if (end == std::string_view::npos) return std::nullopt;
        const std::string_view text = bytes.substr(at, end - at);
        at = end + 1;
        return text;
    };
    std::vector<PartClaims> parts(1);
    parts.back().deep = deep;
    while (at < bytes.size()) {
        const std::optional<std::string_view> attribute = next_string();
        if (!attribute) return;
        if (attribute->empty()) {   // end of a header; a multi-part file's list ends with an empty one
            if (!multipart || at >= bytes.size() || bytes[at] == '\0') {
                if (multipart) ++at;
                break;
            }
            parts.emplace_back();
            continue;
        }
        if (!next_string() || bytes.size() - at < 4) return;
        const int32_t size = int32_at(bytes, at);
        at += 4;
        if (size < 0 || size_t(size) > bytes.size() - at) {
            std::string printable(*attribute);
            for (char& c : printable) c = c >= ' ' && c <= '~' ? c : '?';
            invalid(name,
                    fmt::format("EXR header attribute '{}' claims {} bytes, more than the file holds", printable, size));
        }
        const std::string_view value = bytes.substr(at, size_t(size));
        PartClaims& part = parts.back();
        if (*attribute == "dataWindow") part.data_window = value;
        if (*attribute == "channels") part.channels = value;
        if (*attribute == "tiles") part.tiles = value;
        if (*attribute == "compression" && size == 1) part.compression = uint8_t(value[0]);
        if (*attribute == "type") part.deep = value.rfind("deep", 0) == 0;
        at += size_t(size);
    }
    double chunks = 0;
    for (const PartClaims& part : parts) check_part(part, multipart ? bool(part.tiles) : single_tiled, bytes, name, chunks);
    const size_t rest = bytes.size() - std::min(at, bytes.size());
    if (chunks * 8 > double(rest))
        invalid(name, fmt::format("EXR data window claims {:.0f} chunks, more than the {} bytes after the header "
                                  "hold offsets for",
                                  chunks, rest));
    const PartClaims& part = parts[0];
    if (!multipart && !single_tiled && !part.deep && part.data_window && part.data_window->size() == 16 &&
        part.channels && chunks > 0)
        check_chunks(part, bytes, at, int64_t(chunks), name);
}

}  // namespace meshtex::io
