// Draco's file header and the counts that open its connectivity, checked
// before libdraco sees the data: what can be told wrong from the first
// bytes and the data's size is told so in our words, without a process.
//
// Layout (Draco bitstream specification, "Draco header" and the sequential
// and edgebreaker connectivity headers of bitstream 2.2): "DRACO", major and
// minor version, encoder type, encoder method, then from 1.3 a 16-bit flags
// field whose only defined bit marks metadata. Deeper checks would mean
// reimplementing the decoder; the decode budget (draco_decode.cpp) bounds
// what these cannot see.
#include "draco_decode.h"

#include <draco/compression/config/compression_shared.h>
#include <fmt/format.h>

#include <optional>

namespace meshtex::io {

namespace {

constexpr uint16_t kMetadataFlag = 0x8000;  // METADATA_FLAG_MASK

// Reads the header's integers in order; nullopt past the end.
struct HeaderReader {
    std::string_view bytes;
    size_t at = 0;

    std::optional<uint64_t> byte() {
        if (at >= bytes.size()) return std::nullopt;
        return uint8_t(bytes[at++]);
    }
    std::optional<uint64_t> uint16() {
        if (at + 2 > bytes.size()) return std::nullopt;
        const uint64_t value = uint8_t(bytes[at]) | uint64_t(uint8_t(bytes[at + 1])) << 8;
        at += 2;
        return value;
    }
    // Draco's varint: 7 bits a byte, least significant first.
    std::optional<uint64_t> varint() {
        uint64_t value = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            const std::optional<uint64_t> next = byte();
            if (!next) return std::nullopt;
            value |= (*next & 0x7f) << shift;
            if (!(*next & 0x80)) return value;
        }
        return std::nullopt;
    }
    size_t left() const { return bytes.size() - at; }
};

struct Checker {
    const MeshReadOptions& options;
    const std::string& where;

    [[noreturn]] void fail_with(const std::string& what) const { fail(options, "Draco: " + what, where); }
    uint64_t need(std::optional<uint64_t> value, const char* field) const {
        if (!value) fail_with(fmt::format("the data ends inside its header ({})", field));
        return *value;
    }
    void at_most(uint64_t count, const char* name, uint64_t bound, const char* why) const {
        if (count > bound) fail_with(fmt::format("{} {} cannot fit: {}", name, count, why));
    }
};

// Sequential connectivity, bitstream 2.2: face and point counts, then the
// index coding. Raw indices take at least a byte each.
void check_sequential(HeaderReader& in, const Checker& check) {
    const uint64_t faces = check.need(in.varint(), "face count");
    check.need(in.varint(), "point count");
    const uint64_t method = check.need(in.byte(), "index coding");
    if (method > 1) check.fail_with(fmt::format("unknown sequential index coding {}", method));
    if (method == 1)
        check.at_most(faces, "face count", in.left() / 3,
                      fmt::format("uncompressed indices take at least 3 bytes a face, {} are left", in.left()).c_str());
}

// Edgebreaker connectivity, bitstream 2.2: traversal, vertex and face
// counts, attribute data count, symbol and split symbol counts. The
// standard traversal stores each symbol in 1 or 3 raw bits.
void check_edgebreaker(HeaderReader& in, const Checker& check) {
    const uint64_t traversal = check.need(in.byte(), "traversal");
    if (traversal > 2) check.fail_with(fmt::format("unknown edgebreaker traversal {}", traversal));
    check.need(in.varint(), "vertex count");
    const uint64_t faces = check.need(in.varint(), "face count");
    check.need(in.byte(), "attribute data count");
    const uint64_t symbols = check.need(in.varint(), "symbol count");
    const uint64_t splits = check.need(in.varint(), "split symbol count");
    check.at_most(symbols, "symbol count", faces, fmt::format("there are {} faces", faces).c_str());
    check.at_most(splits, "split symbol count", symbols, fmt::format("there are {} symbols", symbols).c_str());
    if (traversal == 0)
        check.at_most(symbols, "symbol count", 8 * uint64_t(in.left()),
                      fmt::format("each takes at least a bit, {} bytes are left", in.left()).c_str());
}

}  // namespace

void check_draco_header(std::string_view bytes, const MeshReadOptions& options, const std::string& where) {
    const Checker check{options, where};
    if (!bytes.starts_with("DRACO")) check.fail_with("not Draco data (no \"DRACO\" magic)");
    HeaderReader in{bytes, 5};
    const uint64_t major = check.need(in.byte(), "major version"), minor = check.need(in.byte(), "minor version");
    const uint64_t type = check.need(in.byte(), "encoder type");
    const uint64_t method = check.need(in.byte(), "encoder method");
    if (type == uint64_t(draco::POINT_CLOUD)) check.fail_with("the data is a point cloud, not a triangle mesh");
    if (type != uint64_t(draco::TRIANGULAR_MESH)) check.fail_with(fmt::format("unknown encoder type {}", type));
    const uint64_t newest_major = draco::kDracoMeshBitstreamVersionMajor;
    const uint64_t newest_minor = draco::kDracoMeshBitstreamVersionMinor;
    if (major < 1 || major > newest_major || (major == newest_major && minor > newest_minor))
        check.fail_with(fmt::format("bitstream version {}.{} is not one this decoder reads (1.0 to {}.{})", major,
                                    minor, newest_major, newest_minor));
    if (method != uint64_t(draco::MESH_SEQUENTIAL_ENCODING) && method != uint64_t(draco::MESH_EDGEBREAKER_ENCODING))
        check.fail_with(fmt::format("unknown mesh encoding method {}", method));
    if (major == 1 && minor < 3) return;  // no flags, older connectivity layouts
    const uint64_t flags = check.need(in.uint16(), "flags");
    if (flags & ~uint64_t(kMetadataFlag)) check.fail_with(fmt::format("unknown header flags {:#06x}", flags));
    // Metadata precedes the connectivity and is not parsed here; the
    // connectivity headers checked are those of bitstream 2.2.
    if ((flags & kMetadataFlag) || major != 2 || minor != 2) return;
    if (method == uint64_t(draco::MESH_SEQUENTIAL_ENCODING))
        check_sequential(in, check);
    else
        check_edgebreaker(in, check);
}

}  // namespace meshtex::io
