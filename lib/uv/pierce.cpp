// Faces the projection axis passes through (docs/uv-mapping.md, "Sphere
// and cylinder projections"), and their split at the pierce point.
// Around such a face u runs through a whole turn, so no assignment of u to
// its corners can be right. Splitting it into a fan around the point where
// the axis pierces it gives triangles that each span a small angle, with
// the pierce point as their pole corner.
#include "projection_internal.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

namespace meshtex::uv::detail {

Vec3 newell_normal(const Mesh& mesh, size_t f) {
    // The sum of the fan's cross products relative to the first corner: the
    // same vector as Newell's formula, without its large sums of coordinates
    // that would cancel on a mesh far from the origin.
    const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
    const Vec3 origin = mesh.positions[mesh.face_vertices[begin]];
    Vec3 normal;
    for (uint32_t k = 1; k + 1 < n; ++k)
        normal = normal + cross(mesh.positions[mesh.face_vertices[begin + k]] - origin,
                                mesh.positions[mesh.face_vertices[begin + k + 1]] - origin);
    return normal;
}

// Where the axis (unit `axis` through `center`) crosses the inside of edge
// (va, vb), when it does within rounding, or nullopt. Both faces of the
// edge are split there, so the point is computed from the endpoints in
// vertex order: the same point bit for bit from either face, on the edge
// within rounding, so the fan triangle on that edge has no area and both
// fans close up along it. (The plane of a non-planar face meets the axis
// off the edge: its fan triangle there would be a sliver, folded back onto
// the neighbour's.)
static std::optional<Vec3> axis_on_edge(const Mesh& mesh, uint32_t va, uint32_t vb, Vec3 center, Vec3 axis) {
    if (va > vb) std::swap(va, vb);
    const Vec3 a = mesh.positions[va] - center, d = mesh.positions[vb] - mesh.positions[va];
    // Across the axis: in the plane normal to it the axis is the origin.
    const Vec3 a_across = a - axis * dot(a, axis), d_across = d - axis * dot(d, axis);
    const double dd = dot(d_across, d_across);
    if (!(dd > 0)) return std::nullopt;
    const double s = -dot(a_across, d_across) / dd;
    if (!(s > 0 && s < 1)) return std::nullopt;   // at an endpoint: the pole-corner case
    if (length(a_across + d_across * s) > 1e-9 * std::sqrt(dd)) return std::nullopt;
    return mesh.positions[va] + d * s;
}

// Where the axis line center + t * axis meets the face, and the edge it is
// on, if any.
struct PiercePoint {
    Vec3 point;
    std::optional<std::pair<uint32_t, uint32_t>> edge;   // (smaller, larger vertex): shared by the edge's faces
};

// The point on an edge the axis crosses (axis_on_edge), else where the axis
// meets the plane through the face's centroid with its Newell normal, or
// the centroid's foot on the axis when the face is (nearly) parallel to it.
static PiercePoint pierce_point(const Mesh& mesh, size_t f, Vec3 center, Vec3 axis) {
    const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
    for (uint32_t k = 0; k < n; ++k) {
        const uint32_t a = mesh.face_vertices[begin + k], b = mesh.face_vertices[begin + (k + 1) % n];
        if (auto p = axis_on_edge(mesh, a, b, center, axis)) return {*p, std::pair{std::min(a, b), std::max(a, b)}};
    }
    Vec3 centroid;
    for (uint32_t c = begin; c < begin + n; ++c) centroid = centroid + (mesh.positions[mesh.face_vertices[c]] - center);
    centroid = centroid * (1.0 / n);
    const Vec3 normal = newell_normal(mesh, f);
    const double along = dot(axis, normal);
    const double t = std::abs(along) > 1e-12 * length(normal) ? dot(centroid, normal) / along : dot(centroid, axis);
    return {center + axis * t, std::nullopt};
}

// The new corner's value in a face-varying channel: the mean of the face's
// values, with the direction part normalised (normals, tangents; a
// tangent's handedness sign is taken from the first corner).
static uint32_t append_mean_value(Channel& channel, const Mesh& mesh, size_t f) {
    const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
    const int dim = channel.dimension;
    std::vector<double> mean(dim, 0.0);
    for (uint32_t c = begin; c < begin + n; ++c)
        for (int i = 0; i < dim; ++i) mean[i] += channel.value(channel.indices[c])[i] / n;
    if (dim >= 3) {
        const double* first = channel.value(channel.indices[begin]);
        double len = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
        for (int i = 0; i < 3; ++i) mean[i] = len > 0 ? mean[i] / len : first[i];
        if (dim == 4) mean[3] = first[3];
    }
    channel.values.insert(channel.values.end(), mean.begin(), mean.end());
    return uint32_t(channel.value_count() - 1);
}

static bool no_area(Vec3 a, Vec3 b, Vec3 p) {
    Vec3 pa = a - p, pb = b - p;
    return length(cross(pa, pb)) <= 1e-12 * (dot(pa, pa) + dot(pb, pb));
}

size_t split_faces_at_axis(Mesh& mesh, const std::vector<uint32_t>& split, Vec3 center, Vec3 axis,
                           std::vector<uint8_t>& face_flags) {
    size_t count = 0, extra_faces = 0;   // a face of n corners becomes at most n triangles
    for (size_t f = 0; f < mesh.face_count(); ++f)
        if (split[f] != no_split) {
            ++count;
            extra_faces += mesh.face_size(f) - 1;
        }
    if (count == 0) return 0;
    std::vector<Channel*> channels;
    for (Channel* channel : corner_channels(mesh))
        if (channel->present()) channels.push_back(channel);

    std::vector<uint32_t> offsets{0}, vertices;
    std::vector<std::vector<uint32_t>> indices(channels.size());
    std::vector<uint8_t> flags;
    std::vector<uint32_t> materials;   // the split face's material for each of its parts
    const bool has_materials = !mesh.face_material.empty();
    offsets.reserve(mesh.face_offsets.size() + extra_faces);
    vertices.reserve(mesh.corner_count() + 3 * extra_faces + count);
    for (auto& channel_indices : indices) channel_indices.reserve(vertices.capacity());
    flags.reserve(offsets.capacity());
    auto copy_corner = [&](uint32_t c) {
        vertices.push_back(mesh.face_vertices[c]);
        for (size_t i = 0; i < channels.size(); ++i) indices[i].push_back(channels[i]->indices[c]);
    };
    auto end_face = [&](size_t f) {
        offsets.push_back(uint32_t(vertices.size()));
        flags.push_back(face_flags[f]);
        if (has_materials) materials.push_back(mesh.face_material[f]);
    };
    // Faces kept as they are are copied in runs: a million-face mesh with
    // two pierced faces costs a few block copies.
    size_t next = 0;   // the first face not yet copied
    auto copy_faces_until = [&](size_t last) {
        const uint32_t from = mesh.face_offsets[next], to = mesh.face_offsets[last];
        const uint32_t shift = uint32_t(vertices.size()) - from;   // modulo 2^32, added back below
        vertices.insert(vertices.end(), mesh.face_vertices.begin() + from, mesh.face_vertices.begin() + to);
        for (size_t i = 0; i < channels.size(); ++i)
            indices[i].insert(indices[i].end(), channels[i]->indices.begin() + from, channels[i]->indices.begin() + to);
        for (size_t f = next + 1; f <= last; ++f) offsets.push_back(mesh.face_offsets[f] + shift);
        flags.insert(flags.end(), face_flags.begin() + next, face_flags.begin() + last);
        if (has_materials)
            materials.insert(materials.end(), mesh.face_material.begin() + next, mesh.face_material.begin() + last);
    };
    auto position = [&](uint32_t c) { return mesh.positions[mesh.face_vertices[c]]; };
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_poles;   // edge -> its pierce point's vertex
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        if (split[f] == no_split) continue;
        copy_faces_until(f);
        next = f + 1;
        const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
        if (split[f] == split_at_pierce_point) {
            const PiercePoint pierce = pierce_point(mesh, f, center, axis);
            const Vec3 p = pierce.point;
            // A point on an edge is one vertex for both of the edge's faces.
            uint32_t pole = uint32_t(mesh.positions.size());
            if (!pierce.edge || edge_poles.try_emplace(*pierce.edge, pole).second) mesh.positions.push_back(p);
            else pole = edge_poles.at(*pierce.edge);
            std::vector<uint32_t> pole_indices;
            for (Channel* channel : channels) pole_indices.push_back(append_mean_value(*channel, mesh, f));
            for (uint32_t k = 0; k < n; ++k) {
                const uint32_t a = begin + k, b = begin + (k + 1) % n;
                if (no_area(position(a), position(b), p)) continue;
                copy_corner(a);
                copy_corner(b);
                vertices.push_back(pole);
                for (size_t i = 0; i < channels.size(); ++i) indices[i].push_back(pole_indices[i]);
                end_face(f);
            }
        } else {   // a fan from the pole corner
            const uint32_t pole = begin + split[f];
            for (uint32_t k = 1; k + 1 < n; ++k) {
                const uint32_t a = begin + (split[f] + k) % n, b = begin + (split[f] + k + 1) % n;
                if (no_area(position(a), position(b), position(pole))) continue;
                copy_corner(a);
                copy_corner(b);
                copy_corner(pole);
                end_face(f);
            }
        }
    }
    copy_faces_until(mesh.face_count());
    mesh.face_offsets = std::move(offsets);
    mesh.face_vertices = std::move(vertices);
    if (has_materials) mesh.face_material = std::move(materials);
    for (size_t i = 0; i < channels.size(); ++i) channels[i]->indices = std::move(indices[i]);
    face_flags = std::move(flags);
    return count;
}

}  // namespace meshtex::uv::detail
