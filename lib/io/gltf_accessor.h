// Internal to the io module: decoding glTF accessor components, and which
// component types each vertex attribute may have, in the core specification
// (3.7.2.1) and with KHR_mesh_quantization.
#pragma once

#include <string>
#include <string_view>

namespace meshtex::io::gltf {

// Bytes of one component of accessor.componentType `component_type`; 0 for
// a value the specification does not define.
int component_size(int component_type);

// The component at `p` (little-endian, component_size bytes) as a double.
// Normalized integers map as the specification says (3.11): unsigned c to
// c / MAX, signed c to max(c / MAX, -1); others convert as they are.
double component_value(const char* p, int component_type, bool normalized);

// Whether attribute `semantic` (POSITION, NORMAL, TANGENT, TEXCOORD_n) may
// have the component type: float in the core specification (and normalized
// unsigned byte or short for TEXCOORD_n), plus the integer types that
// KHR_mesh_quantization adds: any 8- or 16-bit integer, normalized or not,
// for POSITION and TEXCOORD_n; normalized signed byte or short for NORMAL
// and TANGENT.
bool attribute_type_allowed(std::string_view semantic, int component_type, bool normalized);

// "unsigned short", "normalized signed byte", "float": for messages.
std::string component_type_name(int component_type, bool normalized);

}  // namespace meshtex::io::gltf
