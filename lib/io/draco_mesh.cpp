// Vertex arrays: splitting a mesh at its seams into per-vertex attributes
// (glTF, Draco points) and reading decoded Draco meshes; welding them back
// is vertex_weld.cpp.
#include "draco_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>

namespace meshtex::io {

static constexpr uint32_t kNone = UINT32_MAX;

// Vertices per task of first_corners: a fixed split, so the tasks do not
// depend on the thread count (nor does the result, on the split). Every
// task reads all corners, so tasks are few: a million-triangle mesh has 4.
static constexpr size_t kVerticesPerTask = size_t(1) << 17;
// Corners per chunk of the parallel loops over corners and points.
static constexpr size_t kCornerGrain = size_t(1) << 16;

// Whether corners a and b, at one vertex, carry the same value of every channel.
static bool same_point(const std::vector<const Channel*>& channels, size_t a, size_t b) {
    for (const Channel* channel : channels)
        if (channel->present() && channel->indices[a] != channel->indices[b]) return false;
    return true;
}

// For every corner, the first corner of its point (itself when it is the
// first). The points of each vertex are chained: most vertices have one (no
// seam), so a corner finds its point in a comparison or two, without
// hashing. Each task owns a range of vertices and runs over all corners in
// order, taking those at its vertices; the first corner of a point is the
// same whichever task finds it.
//
// Both arrays are left unwritten until the tasks write them (`next` only at
// first corners, the only ones it is read at), so no thread zeroes them first.
static std::unique_ptr<uint32_t[]> first_corners(const Mesh& mesh, const std::vector<const Channel*>& channels) {
    const size_t corners = mesh.corner_count(), vertices = mesh.vertex_count();
    auto first = std::make_unique_for_overwrite<uint32_t[]>(corners);
    auto next = std::make_unique_for_overwrite<uint32_t[]>(corners);   // a vertex's chain of points, by first corner
    parallel_for((vertices + kVerticesPerTask - 1) / kVerticesPerTask, 1, [&](size_t begin, size_t end) {
        for (size_t task = begin; task < end; ++task) {
            const size_t lo = task * kVerticesPerTask, n = std::min(vertices, lo + kVerticesPerTask) - lo;
            std::vector<uint32_t> head(n, kNone);
            for (size_t c = 0; c < corners; ++c) {
                const size_t v = mesh.face_vertices[c] - lo;   // wraps below lo: skipped too
                if (v >= n) continue;
                uint32_t p = head[v];
                while (p != kNone && !same_point(channels, p, c)) p = next[p];
                if (p == kNone) {
                    p = uint32_t(c);
                    next[c] = head[v];
                    head[v] = p;
                }
                first[c] = p;
            }
        }
    });
    return first;
}

CornerPoints find_corner_points(const Mesh& mesh) {
    const std::vector<const Channel*> channels = corner_channels(mesh);
    const std::unique_ptr<uint32_t[]> first = first_corners(mesh, channels);
    const size_t corners = mesh.corner_count(), chunks = (corners + kCornerGrain - 1) / kCornerGrain;
    // Points are numbered in order of first use: a point's number counts
    // the first corners before its own, summed per chunk, then in order.
    std::vector<uint32_t> numbered_before(chunks + 1, 0);
    parallel_for(chunks, 1, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k)
            for (size_t c = k * kCornerGrain; c < std::min(corners, (k + 1) * kCornerGrain); ++c)
                numbered_before[k + 1] += first[c] == c;
    });
    for (size_t k = 0; k < chunks; ++k) numbered_before[k + 1] += numbered_before[k];
    CornerPoints result;
    result.width = 1 + channels.size();
    result.point_of_corner.resize(corners);
    result.tuples.resize(size_t(numbered_before[chunks]) * result.width);
    parallel_for(chunks, 1, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            uint32_t p = numbered_before[k];
            for (size_t c = k * kCornerGrain; c < std::min(corners, (k + 1) * kCornerGrain); ++c) {
                if (first[c] != c) continue;
                uint32_t* tuple = &result.tuples[size_t(p) * result.width];
                tuple[0] = mesh.face_vertices[c];
                for (size_t i = 0; i < channels.size(); ++i)
                    tuple[i + 1] = channels[i]->present() ? channels[i]->indices[c] : 0;
                result.point_of_corner[c] = p++;
            }
        }
    });
    // Every other corner takes its point from the first corner, numbered above.
    parallel_for(corners, kCornerGrain, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c)
            if (first[c] != c) result.point_of_corner[c] = result.point_of_corner[first[c]];
    });
    return result;
}

// The `slot` value of every point's tuple from `channel`, in point order.
static void gather_channel(const Channel& channel, const CornerPoints& points, size_t slot, std::vector<double>& out) {
    if (!channel.present()) return;
    const size_t dim = size_t(channel.dimension);
    out.resize(points.point_count() * dim);
    parallel_for(points.point_count(), kCornerGrain, [&](size_t begin, size_t end) {
        for (size_t p = begin; p < end; ++p) std::copy_n(channel.value(points.index(p, slot)), dim, &out[p * dim]);
    });
}

VertexArrays split_vertices(const Mesh& mesh) {
    const CornerPoints points = find_corner_points(mesh);
    VertexArrays out;
    out.positions.resize(points.point_count() * 3);
    parallel_for(points.point_count(), kCornerGrain, [&](size_t begin, size_t end) {
        for (size_t p = begin; p < end; ++p) {
            const Vec3& position = mesh.positions[points.index(p, 0)];
            double* out_position = &out.positions[3 * p];
            out_position[0] = position.x, out_position[1] = position.y, out_position[2] = position.z;
        }
    });
    gather_channel(mesh.uv, points, 1, out.uvs);
    gather_channel(mesh.normal, points, 2, out.normals);
    gather_channel(mesh.tangent, points, 3, out.tangents);
    out.extra_uvs.resize(mesh.extra_uvs.size());
    for (size_t n = 0; n < mesh.extra_uvs.size(); ++n) gather_channel(mesh.extra_uvs[n], points, 4 + n, out.extra_uvs[n]);
    out.triangles.assign(points.point_of_corner.begin(), points.point_of_corner.end());
    return out;
}

// Marks from many threads store the same value: relaxed atomic stores.
size_t count_isolated_vertices(const Mesh& mesh) {
    std::vector<uint8_t> used(mesh.vertex_count(), 0);
    parallel_for(mesh.corner_count(), kCornerGrain, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c)
            std::atomic_ref<uint8_t>(used[mesh.face_vertices[c]]).store(1, std::memory_order_relaxed);
    });
    return size_t(std::count(used.begin(), used.end(), uint8_t(0)));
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
