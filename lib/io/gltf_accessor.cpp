// glTF accessor components: sizes, values and the attribute type table of
// the core specification (3.7.2.1) and KHR_mesh_quantization (the table in
// its README, "Extending Mesh Attributes").
#include "gltf_accessor.h"

#include "gltf_format.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace meshtex::io::gltf {

int component_size(int component_type) {
    switch (component_type) {
        case kByte:
        case kUnsignedByte: return 1;
        case kShort:
        case kUnsignedShort: return 2;
        case kUnsignedInt:
        case kFloat: return 4;
        default: return 0;
    }
}

double component_value(const char* p, int component_type, bool normalized) {
    auto load = [p](auto value) {
        std::memcpy(&value, p, sizeof value);  // glTF is little-endian, as every host we build for
        return value;
    };
    switch (component_type) {
        case kByte: return normalized ? std::max(load(int8_t()) / 127.0, -1.0) : load(int8_t());
        case kUnsignedByte: return normalized ? load(uint8_t()) / 255.0 : load(uint8_t());
        case kShort: return normalized ? std::max(load(int16_t()) / 32767.0, -1.0) : load(int16_t());
        case kUnsignedShort: return normalized ? load(uint16_t()) / 65535.0 : load(uint16_t());
        case kUnsignedInt: return load(uint32_t());
        default: return load(float());
    }
}

bool attribute_type_allowed(std::string_view semantic, int component_type, bool normalized) {
    if (component_type == kFloat) return !normalized;
    const bool small_integer = component_type == kByte || component_type == kUnsignedByte || component_type == kShort ||
                               component_type == kUnsignedShort;
    if (semantic == "POSITION" || semantic.starts_with("TEXCOORD_")) return small_integer;
    if (semantic == "NORMAL" || semantic == "TANGENT")
        return normalized && (component_type == kByte || component_type == kShort);
    return false;
}

std::string component_type_name(int component_type, bool normalized) {
    const char* name = "unknown";
    switch (component_type) {
        case kByte: name = "signed byte"; break;
        case kUnsignedByte: name = "unsigned byte"; break;
        case kShort: name = "signed short"; break;
        case kUnsignedShort: name = "unsigned short"; break;
        case kUnsignedInt: name = "unsigned int"; break;
        case kFloat: name = "float"; break;
    }
    return normalized ? std::string("normalized ") + name : name;
}

}  // namespace meshtex::io::gltf
