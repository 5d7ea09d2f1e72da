// Mesh invariants, triangulation and bounds.
#include <meshtex/core.h>

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex {

void Mesh::add_face(std::initializer_list<uint32_t> vertices) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(uint32_t(face_vertices.size()));
}

bool Mesh::is_triangle_mesh() const {
    for (size_t f = 0; f < face_count(); ++f)
        if (face_size(f) != 3) return false;
    return true;
}

static std::string find_channel_defect(const Mesh& mesh, const Channel& channel, const char* name) {
    if (!channel.present()) return {};
    if (channel.indices.size() != mesh.corner_count())
        return fmt::format("{} has {} corner indices for {} corners", name, channel.indices.size(),
                           mesh.corner_count());
    if (channel.dimension <= 0 || channel.values.size() % channel.dimension != 0)
        return fmt::format("{} values are not a multiple of dimension {}", name, channel.dimension);
    size_t count = channel.value_count();
    for (size_t c = 0; c < channel.indices.size(); ++c)
        if (channel.indices[c] >= count)
            return fmt::format("{} index {} out of range at corner {}", name, channel.indices[c], c);
    for (size_t i = 0; i < channel.values.size(); ++i)
        if (!std::isfinite(channel.values[i]))
            return fmt::format("non-finite {} value {}", name, i / channel.dimension);
    return {};
}

std::string find_mesh_defect(const Mesh& mesh) {
    if (mesh.face_offsets.empty() || mesh.face_offsets[0] != 0) return "face offsets do not start at 0";
    if (mesh.face_offsets.back() != mesh.face_vertices.size()) return "face offsets do not end at the corner count";
    for (size_t f = 0; f < mesh.face_count(); ++f)
        if (mesh.face_offsets[f + 1] < mesh.face_offsets[f] + 3)
            return fmt::format("face {} has fewer than 3 corners", f);
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return fmt::format("non-finite position at vertex {}", i);
    }
    for (size_t c = 0; c < mesh.face_vertices.size(); ++c)
        if (mesh.face_vertices[c] >= mesh.positions.size())
            return fmt::format("vertex index {} out of range at corner {}", mesh.face_vertices[c], c);
    for (auto [channel, name] : {std::pair{&mesh.uv, "uv"}, {&mesh.normal, "normal"}, {&mesh.tangent, "tangent"}})
        if (auto defect = find_channel_defect(mesh, *channel, name); !defect.empty()) return defect;
    if (!mesh.extra_uvs.empty() && !mesh.uv.present()) return "extra UV sets without UV set 0";
    for (size_t n = 1; n <= mesh.extra_uvs.size(); ++n) {
        const Channel& set = mesh.extra_uvs[n - 1];
        const std::string name = fmt::format("UV set {}", n);
        if (set.dimension != 2 || !set.present()) return name + " is not a present 2-D channel";
        if (auto defect = find_channel_defect(mesh, set, name.c_str()); !defect.empty()) return defect;
    }
    for (const auto& crease : mesh.creases)
        if (crease.v0 >= mesh.positions.size() || crease.v1 >= mesh.positions.size() || !(crease.sharpness >= 0))
            return fmt::format("invalid crease {} {}", crease.v0, crease.v1);
    for (const auto& corner : mesh.corners)
        if (corner.vertex >= mesh.positions.size() || !(corner.sharpness >= 0))
            return fmt::format("invalid vertex corner {}", corner.vertex);
    if (!mesh.face_material.empty() && mesh.face_material.size() != mesh.face_count())
        return fmt::format("{} face material indices for {} faces", mesh.face_material.size(), mesh.face_count());
    for (size_t f = 0; f < mesh.face_material.size(); ++f)
        if (mesh.face_material[f] >= mesh.materials.size())
            return fmt::format("material index {} out of range at face {} ({} materials)", mesh.face_material[f], f,
                               mesh.materials.size());
    return {};
}

std::vector<Channel*> corner_channels(Mesh& mesh) {
    std::vector<Channel*> channels{&mesh.uv, &mesh.normal, &mesh.tangent};
    for (Channel& set : mesh.extra_uvs) channels.push_back(&set);
    return channels;
}

std::vector<const Channel*> corner_channels(const Mesh& mesh) {
    std::vector<const Channel*> channels{&mesh.uv, &mesh.normal, &mesh.tangent};
    for (const Channel& set : mesh.extra_uvs) channels.push_back(&set);
    return channels;
}

size_t uv_set_count(const Mesh& mesh) {
    return mesh.uv.present() ? 1 + mesh.extra_uvs.size() : 0;
}

const Channel& uv_set(const Mesh& mesh, size_t n) {
    assert(n == 0 || n < uv_set_count(mesh));
    return n == 0 ? mesh.uv : mesh.extra_uvs[n - 1];
}

void swap_uv_sets(Mesh& mesh, size_t n) {
    assert(n <= uv_set_count(mesh));
    if (n == 0) return;
    if (n > mesh.extra_uvs.size()) mesh.extra_uvs.push_back(Channel{2, {}, {}});
    std::swap(mesh.uv, mesh.extra_uvs[n - 1]);
}

size_t triangulate(Mesh& mesh) {
    if (mesh.is_triangle_mesh()) return 0;
    size_t split = 0;
    Mesh out;
    out.face_offsets.reserve(mesh.corner_count());
    std::vector<uint32_t> corner_of;   // new corner -> old corner
    std::vector<uint32_t> face_material;
    corner_of.reserve(mesh.corner_count() * 3);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t b = mesh.face_begin(f), n = mesh.face_size(f);
        split += n > 3;
        for (uint32_t k = 1; k + 1 < n; ++k) {
            for (uint32_t c : {b, b + k, b + k + 1}) corner_of.push_back(c);
            out.face_offsets.push_back(uint32_t(corner_of.size()));
            if (!mesh.face_material.empty()) face_material.push_back(mesh.face_material[f]);
        }
    }
    auto remap = [&](const std::vector<uint32_t>& per_corner) {
        std::vector<uint32_t> result;
        if (per_corner.empty()) return result;
        result.reserve(corner_of.size());
        for (uint32_t c : corner_of) result.push_back(per_corner[c]);
        return result;
    };
    mesh.face_vertices = remap(mesh.face_vertices);
    for (Channel* channel : corner_channels(mesh)) channel->indices = remap(channel->indices);
    mesh.face_offsets = std::move(out.face_offsets);
    mesh.face_material = std::move(face_material);
    return split;
}

std::vector<Vec3> smooth_vertex_normals(const Mesh& mesh, const std::vector<Vec3>& positions) {
    std::vector<Vec3> normals(positions.size());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
        Vec3 origin = positions[mesh.face_vertices[begin]], area;
        for (uint32_t k = 1; k + 1 < size; ++k)
            area = area + cross(positions[mesh.face_vertices[begin + k]] - origin,
                                positions[mesh.face_vertices[begin + k + 1]] - origin);
        for (uint32_t c = begin; c < mesh.face_offsets[f + 1]; ++c)
            normals[mesh.face_vertices[c]] = normals[mesh.face_vertices[c]] + area;
    }
    for (Vec3& n : normals) n = normalized(n);
    return normals;
}

void set_smooth_normals(Mesh& mesh) {
    std::vector<Vec3> normals = smooth_vertex_normals(mesh, mesh.positions);
    mesh.normal.values.clear();
    mesh.normal.values.reserve(normals.size() * 3);
    for (Vec3 n : normals) mesh.normal.values.insert(mesh.normal.values.end(), {n.x, n.y, n.z});
    mesh.normal.indices = mesh.face_vertices;
}

Box3 bounding_box(const std::vector<Vec3>& points) {
    Box3 box;
    for (const Vec3& p : points) {
        box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
        box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
    }
    return box;
}

double diagonal_length(const Box3& box) {
    const Vec3 size = box.size();
    const double plain = length(size);
    if (std::isfinite(plain)) return plain;
    // libstdc++ 12's three-argument hypot returns NaN for an infinite
    // argument (it divides by the largest), so an overflowed side is +inf here.
    if (!std::isfinite(size.x) || !std::isfinite(size.y) || !std::isfinite(size.z)) return HUGE_VAL;
    return std::hypot(size.x, size.y, size.z);
}

double largest_coordinate(const std::vector<Vec3>& points) {
    double largest = 0;
    for (Vec3 p : points) largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return largest;
}

double power_of_two_unit(double magnitude) {
    return magnitude > 0 && std::isfinite(magnitude) ? std::ldexp(1.0, std::ilogb(magnitude)) : 1;
}

}  // namespace meshtex
