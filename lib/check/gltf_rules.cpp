// The glTF rules on the document's structure and data, with the Khronos
// glTF-Validator's codes and pointers (its docs/ISSUES.md): indices that
// name nothing (UNRESOLVED_REFERENCE), accessor bounds that do not match the
// data (ACCESSOR_MIN_MISMATCH ... ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND), and
// textures bound to a UV set the primitive lacks
// (MESH_PRIMITIVE_TOO_FEW_TEXCOORDS). The mesh reader refuses some of these
// and tolerates the others; here every one is reported where it is.
#include "gltf_document.h"

#include <cmath>
#include <cstring>

namespace meshtex::check {

namespace {

// The texture slots of a core material (spec 5.19), as pointers below it.
constexpr const char* kTextureSlots[][2] = {{"pbrMetallicRoughness", "baseColorTexture"},
                                            {"pbrMetallicRoughness", "metallicRoughnessTexture"},
                                            {nullptr, "normalTexture"},
                                            {nullptr, "occlusionTexture"},
                                            {nullptr, "emissiveTexture"}};

// The textureInfo of slot `slot` in `material` with its pointer, or nullptr.
const Json* texture_info(const Json& material, const char* const slot[2], const std::string& where,
                         std::string& pointer) {
    const Json* owner = &material;
    pointer = where;
    if (slot[0]) {
        const auto it = material.find(slot[0]);
        if (it == material.end() || !it->is_object()) return nullptr;
        owner = &*it;
        pointer += std::string("/") + slot[0];
    }
    const auto it = owner->find(slot[1]);
    if (it == owner->end() || !it->is_object()) return nullptr;
    pointer += std::string("/") + slot[1];
    return &*it;
}

class References {
public:
    References(const Json& root, FindingSink& sink) : root_(root), sink_(sink), rule_(sink.rule("UNRESOLVED_REFERENCE")) {}

    // Property `key` of `object`, at `where`, must index top-level `array`.
    void property(const Json& object, const char* key, const char* array, const std::string& where) {
        if (!object.is_object()) return;
        const auto it = object.find(key);
        if (it != object.end()) value(*it, array, where + "/" + key);
    }
    // Each element of array property `key` must index top-level `array`.
    void each(const Json& object, const char* key, const char* array, const std::string& where) {
        if (!object.is_object()) return;
        const auto it = object.find(key);
        if (it == object.end() || !it->is_array()) return;
        for (size_t i = 0; i < it->size(); ++i) value((*it)[i], array, fmt::format("{}/{}/{}", where, key, i));
    }
    // Calls fn(element, "/name/i") for each element of top-level `name`.
    template <class Fn>
    void for_each(const char* name, Fn fn) {
        if (const Json* list = gltf_array(root_, name))
            for (size_t i = 0; i < list->size(); ++i)
                if ((*list)[i].is_object()) fn((*list)[i], fmt::format("/{}/{}", name, i));
    }

private:
    // Indices of another type are the validator's TYPE_MISMATCH or
    // INVALID_INDEX, which are not these rules.
    void value(const Json& index, const char* array, const std::string& pointer) {
        if (index.is_number_unsigned() && !gltf_resolves(root_, array, index))
            sink_.add_json(rule_, pointer, fmt::arg("index", index.get<uint64_t>()), fmt::arg("array", array));
    }
    const Json& root_;
    FindingSink& sink_;
    int rule_;
};

void material_references(References& refs, const Json& material, const std::string& where) {
    for (const auto& slot : kTextureSlots) {
        std::string pointer;
        if (const Json* info = texture_info(material, slot, where, pointer))
            refs.property(*info, "index", "textures", pointer);
    }
}

void mesh_references(References& refs, const Json& mesh, const std::string& where) {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array()) return;
    for (size_t p = 0; p < primitives->size(); ++p) {
        const Json& primitive = (*primitives)[p];
        if (!primitive.is_object()) continue;
        const std::string at = fmt::format("{}/primitives/{}", where, p);
        if (const auto attributes = primitive.find("attributes"); attributes != primitive.end() && attributes->is_object())
            for (const auto& [name, index] : attributes->items())
                refs.property(*attributes, name.c_str(), "accessors", at + "/attributes");   // names have no '/' or '~'
        refs.property(primitive, "indices", "accessors", at);
        refs.property(primitive, "material", "materials", at);
    }
}

// ---------------------------------------------------------------------------
// Accessor bounds (spec 3.6.2.5: min and max are exact; float components are
// compared after rounding the declared value to float32, as the validator does)

int components_of(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    return 0;   // matrices: column padding for small types; not checked
}

int component_bytes(uint64_t type) {
    switch (type) {
        case 5120: case 5121: return 1;
        case 5122: case 5123: return 2;
        case 5125: case 5126: return 4;
    }
    return 0;
}

double component(const char* p, uint64_t type) {
    switch (type) {
        case 5120: return double(int8_t(*p));
        case 5121: return double(uint8_t(*p));
    }
    int16_t s;
    uint16_t us;
    uint32_t u;
    float f;
    switch (type) {
        case 5122: std::memcpy(&s, p, 2); return s;
        case 5123: std::memcpy(&us, p, 2); return us;
        case 5125: std::memcpy(&u, p, 4); return u;
        default: std::memcpy(&f, p, 4); return f;
    }
}

// An accessor's elements located in its buffer, or nothing when the data is
// not available or does not fit (which other validator codes cover).
struct AccessorData {
    std::string_view bytes;   // empty: no buffer view, all zeros
    uint64_t count = 0, stride = 0, type = 0;
    int components = 0;
};

std::optional<AccessorData> locate(const GltfDocument& doc, const Json& accessor) {
    AccessorData a;
    const auto type = accessor.find("type");
    if (type == accessor.end() || !type->is_string()) return std::nullopt;
    a.components = components_of(type->get<std::string>());
    const std::optional<uint64_t> component_type = gltf_uint(accessor, "componentType"), count = gltf_uint(accessor, "count");
    if (!a.components || !component_type || !component_bytes(*component_type) || !count) return std::nullopt;
    // Sparse and normalized accessors are left out: their bounds need the
    // sparse substitution and the normalization rule, untested against the
    // validator here.
    const auto normalized = accessor.find("normalized");
    if (accessor.contains("sparse") || (normalized != accessor.end() && *normalized != false)) return std::nullopt;
    a.type = *component_type, a.count = *count;
    if (a.count == 0) return std::nullopt;
    const uint64_t element = uint64_t(a.components) * component_bytes(a.type);
    if (!accessor.contains("bufferView")) return a;
    const std::optional<uint64_t> view_index = gltf_uint(accessor, "bufferView");
    if (!view_index || !gltf_resolves(doc.root, "bufferViews", accessor["bufferView"])) return std::nullopt;
    const Json& view = doc.root["bufferViews"][*view_index];
    const std::optional<uint64_t> buffer = gltf_uint(view, "buffer"), length = gltf_uint(view, "byteLength");
    if (!buffer || *buffer >= doc.buffers.size() || !doc.buffers[*buffer] || !length) return std::nullopt;
    const std::string_view bytes = *doc.buffers[*buffer];
    const uint64_t view_offset = gltf_uint(view, "byteOffset").value_or(0);
    const uint64_t offset = gltf_uint(accessor, "byteOffset").value_or(0);
    a.stride = gltf_uint(view, "byteStride").value_or(element);
    if (view_offset > bytes.size() || *length > bytes.size() - view_offset || a.count == 0 || a.stride < element)
        return std::nullopt;
    if (offset > *length || (a.count - 1) * a.stride + element > *length - offset) return std::nullopt;
    a.bytes = std::string_view(bytes).substr(view_offset + offset, *length - offset);
    return a;
}

// The declared bound of component k as the data's type holds it, or NaN.
double declared(const Json& bounds, int k, uint64_t type) {
    const Json& value = bounds[size_t(k)];
    if (!value.is_number()) return NAN;
    return type == 5126 ? double(float(value.get<double>())) : value.get<double>();
}

// A component's figures over an accessor's elements (NaN skipped): its
// extremes, and how many elements lie below and above the declared bounds.
struct ComponentFigures {
    double min = HUGE_VAL, max = -HUGE_VAL;
    uint64_t below = 0, above = 0;
};
using AccessorFigures = std::vector<ComponentFigures>;

// Every component's figures in one pass over the elements, in parallel
// chunks combined in order (extremes and counts do not depend on the
// chunking). `lower` and `upper` hold a declared bound per component, NaN
// where there is none.
AccessorFigures accessor_figures(const AccessorData& a, const std::vector<double>& lower,
                                 const std::vector<double>& upper) {
    const AccessorFigures none(size_t(a.components));
    auto chunk = [&](size_t begin, size_t end) {
        AccessorFigures figures = none;
        for (size_t e = begin; e < end; ++e)
            for (int k = 0; k < a.components; ++k) {
                const double v = a.bytes.empty() ? 0
                                 : component(a.bytes.data() + e * a.stride + k * component_bytes(a.type), a.type);
                if (std::isnan(v)) continue;
                ComponentFigures& f = figures[size_t(k)];
                f.min = std::min(f.min, v), f.max = std::max(f.max, v);
                f.below += v < lower[size_t(k)], f.above += v > upper[size_t(k)];
            }
        return figures;
    };
    auto combine = [](AccessorFigures total, const AccessorFigures& part) {
        for (size_t k = 0; k < total.size(); ++k) {
            total[k].min = std::min(total[k].min, part[k].min), total[k].max = std::max(total[k].max, part[k].max);
            total[k].below += part[k].below, total[k].above += part[k].above;
        }
        return total;
    };
    return parallel_reduce(size_t(a.count), size_t(1) << 16, none, chunk, combine);
}

void accessor_bounds(const GltfDocument& doc, const Json& accessor, const std::string& where, FindingSink& sink) {
    const std::optional<AccessorData> a = locate(doc, accessor);
    if (!a) return;
    struct Side {
        const char* key;
        const char* mismatch;
        const char* out_of_bound;
        bool lower;
    };
    const Side sides[] = {{"min", "ACCESSOR_MIN_MISMATCH", "ACCESSOR_ELEMENT_OUT_OF_MIN_BOUND", true},
                          {"max", "ACCESSOR_MAX_MISMATCH", "ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", false}};
    // The declared bounds, NaN for a side that is not an array of one per
    // component or a component whose bound is not a number.
    std::vector<double> bounds[2];
    bool any = false;
    for (int s = 0; s < 2; ++s) {
        bounds[s].assign(size_t(a->components), NAN);
        const auto declared_side = accessor.find(sides[s].key);
        if (declared_side == accessor.end() || !declared_side->is_array() ||
            declared_side->size() != size_t(a->components))
            continue;
        for (int k = 0; k < a->components; ++k) bounds[s][size_t(k)] = declared(*declared_side, k, a->type);
        any = true;
    }
    if (!any) return;
    const AccessorFigures figures = accessor_figures(*a, bounds[0], bounds[1]);
    for (int s = 0; s < 2; ++s)
        for (int k = 0; k < a->components; ++k) {
            const double bound = bounds[s][size_t(k)];
            if (std::isnan(bound)) continue;
            const ComponentFigures& f = figures[size_t(k)];
            const double actual = sides[s].lower ? f.min : f.max;
            const uint64_t outside = sides[s].lower ? f.below : f.above;
            const std::string pointer = fmt::format("{}/{}/{}", where, sides[s].key, k);
            if (actual != bound)
                sink.add_json(sink.rule(sides[s].mismatch), pointer, fmt::arg("declared", bound),
                              fmt::arg("actual", actual), fmt::arg("component", k));
            if (outside)
                sink.add_json(sink.rule(sides[s].out_of_bound), pointer, fmt::arg("count", outside),
                              fmt::arg("declared", bound), fmt::arg("component", k));
        }
}

}  // namespace

void check_gltf_references(const GltfDocument& doc, FindingSink& sink) {
    if (!sink.enabled(sink.rule("UNRESOLVED_REFERENCE"))) return;
    References refs(doc.root, sink);
    refs.property(doc.root, "scene", "scenes", "");
    refs.for_each("scenes", [&](const Json& scene, const std::string& at) { refs.each(scene, "nodes", "nodes", at); });
    refs.for_each("nodes", [&](const Json& node, const std::string& at) {
        refs.property(node, "mesh", "meshes", at);
        refs.property(node, "camera", "cameras", at);
        refs.property(node, "skin", "skins", at);
        refs.each(node, "children", "nodes", at);
    });
    refs.for_each("meshes", [&](const Json& mesh, const std::string& at) { mesh_references(refs, mesh, at); });
    refs.for_each("materials", [&](const Json& m, const std::string& at) { material_references(refs, m, at); });
    refs.for_each("textures", [&](const Json& texture, const std::string& at) {
        refs.property(texture, "source", "images", at);
        refs.property(texture, "sampler", "samplers", at);
    });
    refs.for_each("images", [&](const Json& image, const std::string& at) {
        refs.property(image, "bufferView", "bufferViews", at);
    });
    refs.for_each("accessors", [&](const Json& accessor, const std::string& at) {
        refs.property(accessor, "bufferView", "bufferViews", at);
    });
    refs.for_each("bufferViews", [&](const Json& view, const std::string& at) {
        refs.property(view, "buffer", "buffers", at);
    });
}

void check_gltf_accessor_bounds(const GltfDocument& doc, FindingSink& sink) {
    if (const Json* accessors = gltf_array(doc.root, "accessors"))
        for (size_t i = 0; i < accessors->size(); ++i)
            if ((*accessors)[i].is_object()) accessor_bounds(doc, (*accessors)[i], fmt::format("/accessors/{}", i), sink);
}

void check_gltf_texcoords(const GltfDocument& doc, FindingSink& sink) {
    const int rule = sink.rule("MESH_PRIMITIVE_TOO_FEW_TEXCOORDS");
    const Json* meshes = gltf_array(doc.root, "meshes");
    if (!meshes || !sink.enabled(rule)) return;
    for (size_t m = 0; m < meshes->size(); ++m) {
        const Json& mesh = (*meshes)[m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
            const Json& primitive = mesh["primitives"][p];
            if (!primitive.is_object() || !primitive.contains("material") ||
                !gltf_resolves(doc.root, "materials", primitive["material"]))
                continue;
            const uint64_t material_index = primitive["material"].get<uint64_t>();
            const Json& material = doc.root["materials"][material_index];
            if (!material.is_object()) continue;
            const Json& attributes = primitive.value("attributes", Json::object());
            for (const auto& slot : kTextureSlots) {
                std::string binding;
                const Json* info = texture_info(material, slot, fmt::format("/materials/{}", material_index), binding);
                if (!info) continue;
                const std::optional<uint64_t> set = info->contains("texCoord") ? gltf_uint(*info, "texCoord") : 0;
                if (set && !(attributes.is_object() && attributes.contains(fmt::format("TEXCOORD_{}", *set))))
                    sink.add_json(rule, fmt::format("/meshes/{}/primitives/{}/material", m, p),
                                  fmt::arg("binding", binding), fmt::arg("set", *set));
            }
        }
    }
}

}  // namespace meshtex::check
