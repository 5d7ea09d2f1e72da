// Internal to the io module: numbers of the glTF 2.0 specification shared by
// the reader and the writer.
#pragma once

#include <cstdint>
#include <string>

namespace meshtex::io::gltf {

// GLB container (glTF 2.0 spec, section 4.4).
constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

// accessor.componentType (section 5.1.3).
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125, kFloat = 5126;

// bufferView.target (section 5.11).
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The attribute semantic of UV set n: "TEXCOORD_n" (section 3.7.2.1).
inline std::string texcoord_name(size_t n) {
    std::string name = "TEXCOORD_";
    name += std::to_string(n);
    return name;
}

}  // namespace meshtex::io::gltf
