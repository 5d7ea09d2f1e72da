// Vertex arrays: splitting a mesh at its seams into per-vertex attributes
// (glTF, Draco points) and reading decoded Draco meshes; welding them back
// is vertex_weld.cpp.
#include "draco_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

namespace meshtex::io {

static constexpr uint32_t kNone = UINT32_MAX;

CornerPoints find_corner_points(const Mesh& mesh) {
    const std::vector<const Channel*> channels = corner_channels(mesh);
    CornerPoints result;
    result.width = 1 + channels.size();
    result.point_of_corner.resize(mesh.corner_count());
    result.tuples.reserve((mesh.vertex_count() + mesh.vertex_count() / 4) * result.width);
    // The points of each vertex are chained: most vertices have one (no
    // seam), so a corner finds its point in a comparison or two, without
    // hashing, and points are numbered in order of first use.
    std::vector<uint32_t> first_point(mesh.vertex_count(), kNone), next_point;
    next_point.reserve(result.tuples.capacity() / result.width);
    std::vector<uint32_t> tuple(result.width);
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        const uint32_t v = mesh.face_vertices[c];
        tuple[0] = v;
        for (size_t k = 0; k < channels.size(); ++k) tuple[k + 1] = channels[k]->present() ? channels[k]->indices[c] : 0;
        uint32_t p = first_point[v];
        while (p != kNone && !std::equal(tuple.begin(), tuple.end(), result.tuples.begin() + p * result.width))
            p = next_point[p];
        if (p == kNone) {
            p = uint32_t(result.point_count());
            result.tuples.insert(result.tuples.end(), tuple.begin(), tuple.end());
            next_point.push_back(first_point[v]);
            first_point[v] = p;
        }
        result.point_of_corner[c] = p;
    }
    return result;
}

// Appends the `slot` value of every point's tuple from `channel`.
static void gather_channel(const Channel& channel, const CornerPoints& points, size_t slot, std::vector<double>& out) {
    if (!channel.present()) return;
    out.reserve(points.point_count() * channel.dimension);
    for (size_t p = 0; p < points.point_count(); ++p) {
        const double* v = channel.value(points.index(p, slot));
        out.insert(out.end(), v, v + channel.dimension);
    }
}

VertexArrays split_vertices(const Mesh& mesh) {
    CornerPoints points = find_corner_points(mesh);
    VertexArrays out;
    out.positions.reserve(points.point_count() * 3);
    for (size_t p = 0; p < points.point_count(); ++p) {
        const Vec3& position = mesh.positions[points.index(p, 0)];
        out.positions.insert(out.positions.end(), {position.x, position.y, position.z});
    }
    gather_channel(mesh.uv, points, 1, out.uvs);
    gather_channel(mesh.normal, points, 2, out.normals);
    gather_channel(mesh.tangent, points, 3, out.tangents);
    out.extra_uvs.resize(mesh.extra_uvs.size());
    for (size_t n = 0; n < mesh.extra_uvs.size(); ++n) gather_channel(mesh.extra_uvs[n], points, 4 + n, out.extra_uvs[n]);
    out.triangles = std::move(points.point_of_corner);
    return out;
}

size_t count_isolated_vertices(const Mesh& mesh) {
    std::vector<bool> used(mesh.vertex_count(), false);
    for (uint32_t v : mesh.face_vertices) used[v] = true;
    return size_t(std::count(used.begin(), used.end(), false));
}

// Reads `dim` components of `attribute` for every point of `mesh` into
// `out`, after checking the attribute's storage and mapping cover them.
static void read_draco_attribute(const draco::Mesh& mesh, const draco::PointAttribute* attribute, int dim,
                                 const char* name, std::vector<double>& out, const MeshReadOptions& options,
                                 const std::string& where) {
    if (!attribute) return;
    const size_t points = mesh.num_points();
    if (attribute->num_components() < dim)
        fail(options,
             fmt::format("Draco {} attribute has {} components, {} expected", name, int(attribute->num_components()),
                         dim),
             where);
    const int64_t element = int64_t(draco::DataTypeLength(attribute->data_type())) * attribute->num_components();
    const draco::DataBuffer* buffer = attribute->buffer();
    if (!buffer || element <= 0 || attribute->byte_stride() < element || attribute->byte_offset() < 0 ||
        attribute->byte_offset() + attribute->byte_stride() * int64_t(attribute->size()) > int64_t(buffer->data_size()))
        fail(options, fmt::format("Draco {} attribute storage is inconsistent", name), where);
    if (!attribute->is_mapping_identity() && attribute->indices_map_size() < points)
        fail(options,
             fmt::format("Draco {} attribute maps {} of {} points", name, attribute->indices_map_size(), points),
             where);
    out.resize(points * dim);
    for (size_t p = 0; p < points; ++p) {
        draco::AttributeValueIndex value = attribute->mapped_index(draco::PointIndex(uint32_t(p)));
        if (value.value() >= attribute->size())
            fail(options,
                 fmt::format("Draco {} value index {} out of range ({} values) at point {}", name, value.value(),
                             attribute->size(), p),
                 where);
        if (!attribute->ConvertValue<double>(value, int8_t(dim), out.data() + p * dim))
            fail(options, fmt::format("Draco {} value {} cannot be converted", name, value.value()), where);
    }
}

VertexArrays vertex_arrays_from_draco(const draco::Mesh& mesh, const DracoAttributes& attributes,
                                      const MeshReadOptions& options, const std::string& where) {
    if (!attributes.position) fail(options, "Draco mesh has no POSITION attribute", where);
    VertexArrays out;
    read_draco_attribute(mesh, attributes.position, 3, "POSITION", out.positions, options, where);
    read_draco_attribute(mesh, attributes.uv, 2, "TEX_COORD", out.uvs, options, where);
    read_draco_attribute(mesh, attributes.normal, 3, "NORMAL", out.normals, options, where);
    read_draco_attribute(mesh, attributes.tangent, 4, kDracoTangentName, out.tangents, options, where);
    if (attributes.uv)
        for (const draco::PointAttribute* set : attributes.extra_uvs)
            read_draco_attribute(mesh, set, 2, "TEX_COORD", out.extra_uvs.emplace_back(), options, where);
    const uint32_t points = mesh.num_points();
    out.triangles.resize(size_t(mesh.num_faces()) * 3);
    for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
        const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
        for (int k = 0; k < 3; ++k) {
            if (face[k].value() >= points)
                fail(options, fmt::format("Draco face {} refers to point {} of {}", f, face[k].value(), points), where);
            out.triangles[size_t(f) * 3 + k] = face[k].value();
        }
    }
    return out;
}

}  // namespace meshtex::io
