// KHR_draco_mesh_compression output: the vertex arrays become a Draco mesh
// with one point per glTF vertex (identity point mapping), encoded as .drc
// files are; the accessors carry count, type and, for POSITION, the bounds
// the extension requires, and no bufferView.
#include "gltf_draco_writer.h"

#include "gltf_format.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

namespace meshtex::io::gltf {

using ordered_json = nlohmann::ordered_json;
using draco::GeometryAttribute;

// Adds `values` (dim floats per point) as an attribute; returns its unique id.
static uint32_t add_attribute(draco::Mesh& mesh, GeometryAttribute::Type type, int dim,
                              const std::vector<double>& values) {
    GeometryAttribute layout;
    layout.Init(type, nullptr, uint8_t(dim), draco::DT_FLOAT32, false, int64_t(sizeof(float)) * dim, 0);
    const int id = mesh.AddAttribute(layout, true, mesh.num_points());
    draco::PointAttribute* attribute = mesh.attribute(id);
    float value[4];
    for (uint32_t p = 0; p < mesh.num_points(); ++p) {
        for (int k = 0; k < dim; ++k) {
            value[k] = float(values[size_t(p) * dim + k]);
            if (!std::isfinite(value[k]))
                throw Error(
                    ExitStatus::Unsupported, "",
                    fmt::format("Draco stores float32: value {} ({}) is out of range", p, values[size_t(p) * dim + k]));
        }
        attribute->SetAttributeValue(draco::AttributeValueIndex(p), value);
    }
    return attribute->unique_id();
}

static size_t add_accessor(ordered_json& accessors, int component_type, size_t count, const char* type) {
    accessors.push_back({{"componentType", component_type}, {"count", count}, {"type", type}});
    return accessors.size() - 1;
}

ordered_json add_draco_primitive(ordered_json& accessors, ordered_json& buffer_views, std::string& bin,
                                 const VertexArrays& v, const DracoOptions& options) {
    draco::Mesh mesh;
    mesh.set_num_points(uint32_t(v.vertex_count()));
    ordered_json ids;
    ids["POSITION"] = add_attribute(mesh, GeometryAttribute::POSITION, 3, v.positions);
    if (!v.normals.empty()) ids["NORMAL"] = add_attribute(mesh, GeometryAttribute::NORMAL, 3, v.normals);
    if (!v.tangents.empty()) ids["TANGENT"] = add_attribute(mesh, GeometryAttribute::GENERIC, 4, v.tangents);
    if (!v.uvs.empty()) ids["TEXCOORD_0"] = add_attribute(mesh, GeometryAttribute::TEX_COORD, 2, v.uvs);
    for (size_t n = 1; n <= v.extra_uvs.size(); ++n)
        ids[texcoord_name(n)] = add_attribute(mesh, GeometryAttribute::TEX_COORD, 2, v.extra_uvs[n - 1]);
    mesh.SetNumFaces(v.triangles.size() / 3);
    for (size_t f = 0; f < v.triangles.size() / 3; ++f) {
        const uint32_t* t = &v.triangles[f * 3];
        mesh.SetFace(draco::FaceIndex(uint32_t(f)),
                     {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
    }
    size_t points = 0;
    const std::string bytes = encode_draco(mesh, options, &points);
    const size_t offset = bin.size();
    bin += bytes;
    bin.resize((bin.size() + 3) / 4 * 4, '\0');
    buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});

    ordered_json attributes;
    const size_t position = add_accessor(accessors, kFloat, points, "VEC3");
    std::vector<double> min(3, HUGE_VAL), max(3, -HUGE_VAL);  // of the float32 inputs; Draco's grid stays inside
    for (size_t i = 0; i < v.positions.size(); ++i) {
        min[i % 3] = std::min(min[i % 3], double(float(v.positions[i])));
        max[i % 3] = std::max(max[i % 3], double(float(v.positions[i])));
    }
    accessors[position]["min"] = min;
    accessors[position]["max"] = max;
    attributes["POSITION"] = position;
    if (ids.contains("NORMAL")) attributes["NORMAL"] = add_accessor(accessors, kFloat, points, "VEC3");
    if (ids.contains("TANGENT")) attributes["TANGENT"] = add_accessor(accessors, kFloat, points, "VEC4");
    for (size_t n = 0; ids.contains(texcoord_name(n)); ++n)
        attributes[texcoord_name(n)] = add_accessor(accessors, kFloat, points, "VEC2");
    const size_t indices =
        add_accessor(accessors, points <= 65535 ? kUnsignedShort : kUnsignedInt, v.triangles.size(), "SCALAR");
    return {{"attributes", attributes},
            {"indices", indices},
            {"mode", 4},
            {"extensions",
             {{"KHR_draco_mesh_compression", {{"bufferView", buffer_views.size() - 1}, {"attributes", ids}}}}}};
}

void finish_draco_document(ordered_json& doc) {
    // Added to what the materials use (KHR_materials_emissive_strength).
    doc["extensionsUsed"].push_back("KHR_draco_mesh_compression");
    doc["extensionsRequired"].push_back("KHR_draco_mesh_compression");
}

}  // namespace meshtex::io::gltf
