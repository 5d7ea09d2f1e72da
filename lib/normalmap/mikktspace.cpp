// MikkTSpace tangent frames, our own implementation of the published method
// (Mikkelsen 2008; the rules of the reference implementation, mikktspace.c,
// which is what bakers and engines agree on): per triangle, the UV
// derivative directions and their magnitudes; per vertex, triangles grouped
// by shared edges and UV orientation; per group, the angle-weighted mean of
// the triangles' tangents projected onto the vertex normal. Vertices are
// the welded (position, normal, UV) triples of the corners.
#include <meshtex/normalmap.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace meshtex::normalmap {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

bool not_zero(double v) { return std::abs(v) > 1e-20; }   // the reference's FLT_MIN test, in double

Vec3 normalised_or_same(Vec3 v) {
    double l = length(v);
    return not_zero(l) ? v * (1 / l) : v;
}

Vec3 project(Vec3 v, Vec3 n) { return v - n * dot(n, v); }

struct Corner {
    Vec3 position, normal;
    Vec2 uv;
};

struct Triangle {
    uint32_t vertex[3];             // welded vertex ids
    uint32_t neighbour[3] = {kNone, kNone, kNone};   // across edge (i, i+1)
    uint32_t group[3] = {kNone, kNone, kNone};
    Vec3 os, ot;                    // unit UV derivative directions (sign-corrected)
    double mag_s = 0, mag_t = 0;
    bool preserves_orientation = false;
    bool group_with_any = true;     // no usable UV derivatives: joins its neighbours' orientation
    bool degenerate = false;        // two corners weld to one vertex
};

struct Group {
    uint32_t vertex;
    bool preserves_orientation;
    std::vector<uint32_t> faces;
};

class Generator {
public:
    Generator(const Mesh& mesh) : mesh_(mesh) {}

    Channel run() {
        weld();
        describe_triangles();
        find_neighbours();
        build_groups();
        return tangent_spaces();
    }

private:
    Corner corner(size_t c) const {
        const double* n = mesh_.normal.value(mesh_.normal.indices[c]);
        const double* t = mesh_.uv.value(mesh_.uv.indices[c]);
        return {mesh_.positions[mesh_.face_vertices[c]], {n[0], n[1], n[2]}, {t[0], t[1]}};
    }

    // Corners with equal position, normal and UV are one vertex.
    void weld() {
        std::map<std::tuple<double, double, double, double, double, double, double, double>, uint32_t> ids;
        vertex_of_corner_.resize(mesh_.corner_count());
        for (size_t c = 0; c < mesh_.corner_count(); ++c) {
            Corner k = corner(c);
            auto key = std::make_tuple(k.position.x, k.position.y, k.position.z, k.normal.x, k.normal.y, k.normal.z,
                                       k.uv.x, k.uv.y);
            auto [it, added] = ids.emplace(key, uint32_t(vertices_.size()));
            if (added) vertices_.push_back(k);
            vertex_of_corner_[c] = it->second;
        }
    }

    void describe_triangles() {
        triangles_.resize(mesh_.face_count());
        for (size_t f = 0; f < triangles_.size(); ++f) {
            Triangle& t = triangles_[f];
            for (int i = 0; i < 3; ++i) t.vertex[i] = vertex_of_corner_[3 * f + size_t(i)];
            t.degenerate = t.vertex[0] == t.vertex[1] || t.vertex[1] == t.vertex[2] || t.vertex[0] == t.vertex[2];
            if (t.degenerate) continue;
            const Corner &a = vertices_[t.vertex[0]], &b = vertices_[t.vertex[1]], &c = vertices_[t.vertex[2]];
            Vec3 d1 = b.position - a.position, d2 = c.position - a.position;
            Vec2 t21 = b.uv - a.uv, t31 = c.uv - a.uv;
            double signed_area = t21.x * t31.y - t21.y * t31.x;
            Vec3 os = d1 * t31.y - d2 * t21.y, ot = d1 * -t31.x + d2 * t21.x;
            t.preserves_orientation = signed_area > 0;
            if (not_zero(signed_area)) {
                double area = std::abs(signed_area), len_s = length(os), len_t = length(ot);
                double sign = t.preserves_orientation ? 1 : -1;
                if (not_zero(len_s)) os = os * (sign / len_s);
                if (not_zero(len_t)) ot = ot * (sign / len_t);
                t.mag_s = len_s / area;
                t.mag_t = len_t / area;
                if (not_zero(t.mag_s) && not_zero(t.mag_t)) t.group_with_any = false;
            }
            t.os = os;
            t.ot = ot;
        }
    }

    // A triangle's neighbour across edge (a, b) is the one running (b, a).
    void find_neighbours() {
        std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, int>>> edges;
        for (uint32_t f = 0; f < triangles_.size(); ++f) {
            if (triangles_[f].degenerate) continue;
            for (int i = 0; i < 3; ++i)
                edges[{triangles_[f].vertex[i], triangles_[f].vertex[(i + 1) % 3]}].push_back({f, i});
        }
        for (uint32_t f = 0; f < triangles_.size(); ++f) {
            Triangle& t = triangles_[f];
            if (t.degenerate) continue;
            for (int i = 0; i < 3; ++i) {
                if (t.neighbour[i] != kNone) continue;
                auto opposite = edges.find({t.vertex[(i + 1) % 3], t.vertex[i]});
                if (opposite == edges.end()) continue;
                for (auto [g, j] : opposite->second)
                    if (triangles_[g].neighbour[j] == kNone && g != f) {
                        t.neighbour[i] = g;
                        triangles_[g].neighbour[j] = f;
                        break;
                    }
            }
        }
    }

    int corner_of(const Triangle& t, uint32_t vertex) const {
        for (int i = 0; i < 3; ++i)
            if (t.vertex[i] == vertex) return i;
        return -1;
    }

    // Grows group g through face f, as the reference's AssignRecur.
    void assign(uint32_t f, uint32_t g) {
        Triangle& t = triangles_[f];
        int i = corner_of(t, groups_[g].vertex);
        if (i < 0 || t.group[i] == g || t.group[i] != kNone) return;
        if (t.group_with_any && t.group[0] == kNone && t.group[1] == kNone && t.group[2] == kNone)
            t.preserves_orientation = groups_[g].preserves_orientation;   // the first group decides
        if (t.preserves_orientation != groups_[g].preserves_orientation) return;
        groups_[g].faces.push_back(f);
        t.group[i] = g;
        uint32_t left = t.neighbour[i], right = t.neighbour[(i + 2) % 3];
        if (left != kNone) assign(left, g);
        if (right != kNone) assign(right, g);
    }

    void build_groups() {
        for (uint32_t f = 0; f < triangles_.size(); ++f) {
            Triangle& t = triangles_[f];
            if (t.degenerate || t.group_with_any) continue;
            for (int i = 0; i < 3; ++i) {
                if (t.group[i] != kNone) continue;
                uint32_t g = uint32_t(groups_.size());
                groups_.push_back({t.vertex[i], t.preserves_orientation, {f}});
                t.group[i] = g;
                uint32_t left = t.neighbour[i], right = t.neighbour[(i + 2) % 3];
                if (left != kNone) assign(left, g);
                if (right != kNone) assign(right, g);
            }
        }
    }

    // The angle-weighted mean tangent of a group (the reference's
    // EvalTspace; its angular threshold is 180 degrees, one subgroup).
    Vec3 group_tangent(const Group& g) const {
        Vec3 sum;
        for (uint32_t f : g.faces) {
            const Triangle& t = triangles_[f];
            if (t.group_with_any) continue;
            int i = corner_of(t, g.vertex);
            Vec3 n = vertices_[t.vertex[i]].normal;
            Vec3 os = normalised_or_same(project(t.os, n));
            Vec3 p0 = vertices_[t.vertex[(i + 2) % 3]].position, p1 = vertices_[t.vertex[i]].position,
                 p2 = vertices_[t.vertex[(i + 1) % 3]].position;
            Vec3 v1 = normalised_or_same(project(p0 - p1, n)), v2 = normalised_or_same(project(p2 - p1, n));
            double angle = std::acos(std::clamp(dot(v1, v2), -1.0, 1.0));
            sum = sum + os * angle;
        }
        return normalised_or_same(sum);
    }

    Channel tangent_spaces() {
        // The reference's default for corners no group reaches.
        std::vector<Vec3> tangent(mesh_.corner_count(), Vec3{1, 0, 0});
        std::vector<double> sign(mesh_.corner_count(), 1.0);
        for (const Group& g : groups_) {
            Vec3 t = group_tangent(g);
            for (uint32_t f : g.faces) {
                int i = corner_of(triangles_[f], g.vertex);
                tangent[3 * f + size_t(i)] = t;
                sign[3 * f + size_t(i)] = g.preserves_orientation ? 1 : -1;
            }
        }
        // Degenerate triangles take the frame of a sound corner of the same vertex.
        std::vector<size_t> sound_corner(vertices_.size(), SIZE_MAX);
        for (size_t f = 0; f < triangles_.size(); ++f)
            if (!triangles_[f].degenerate)
                for (int i = 0; i < 3; ++i)
                    if (sound_corner[triangles_[f].vertex[i]] == SIZE_MAX) sound_corner[triangles_[f].vertex[i]] = 3 * f + size_t(i);
        for (size_t f = 0; f < triangles_.size(); ++f)
            if (triangles_[f].degenerate)
                for (int i = 0; i < 3; ++i) {
                    size_t from = sound_corner[triangles_[f].vertex[i]];
                    if (from == SIZE_MAX) continue;
                    tangent[3 * f + size_t(i)] = tangent[from];
                    sign[3 * f + size_t(i)] = sign[from];
                }
        Channel out{4, {}, {}};
        std::map<std::tuple<double, double, double, double>, uint32_t> unique;
        for (size_t c = 0; c < mesh_.corner_count(); ++c) {
            auto key = std::make_tuple(tangent[c].x, tangent[c].y, tangent[c].z, sign[c]);
            auto [it, added] = unique.emplace(key, uint32_t(out.value_count()));
            if (added) out.values.insert(out.values.end(), {tangent[c].x, tangent[c].y, tangent[c].z, sign[c]});
            out.indices.push_back(it->second);
        }
        return out;
    }

    const Mesh& mesh_;
    std::vector<uint32_t> vertex_of_corner_;
    std::vector<Corner> vertices_;
    std::vector<Triangle> triangles_;
    std::vector<Group> groups_;
};

}  // namespace

Channel mikktspace_tangents(const Mesh& mesh, const std::string& name) {
    if (!mesh.is_triangle_mesh())
        throw Error(ExitStatus::InvalidInput, name, "tangents need a triangle mesh (triangulate first)");
    if (!mesh.uv.present()) throw Error(ExitStatus::InvalidInput, name, "tangents need UVs");
    if (!mesh.normal.present()) throw Error(ExitStatus::InvalidInput, name, "tangents need normals");
    return Generator(mesh).run();
}

}  // namespace meshtex::normalmap
