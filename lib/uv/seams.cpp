// Seams and poles of the sphere and cylinder projections
// (docs/uv-mapping.md, "Sphere and cylinder projections").
//
// u is an angle, so it jumps from 1 back to 0 where a face crosses the seam
// and is undefined on the axis. Each face is unwrapped on its own: its
// corners' u are made continuous along its boundary (Blender's
// uv_map_mirror idea: the corners on the small-u side get +1), so no UV face
// spans more than half the texture and every face keeps the UV winding of
// its neighbours; the positions stay where they are and a vertex on the
// seam simply gets one UV value per side. A corner on the axis takes the
// mean u of the face's other corners (Blender's FAN pole mode). Faces that
// no per-face unwrapping can keep within half a turn (the axis passes
// through them) are found here and split beforehand in pierce.cpp.
#include "projection_internal.h"

#include <algorithm>
#include <cmath>

namespace meshtex::uv::detail {

static bool u_undefined(const AngularVertices& vertices, uint32_t v) { return vertices.pole[v] & 1; }
static bool v_undefined(const AngularVertices& vertices, uint32_t v) { return vertices.pole[v] & 2; }

// The whole turns to add to b so that it follows a the short way round:
// b + turns - a in [-0.5, 0.5). Corners are unwrapped by whole turns only,
// so a corner that needs none keeps its vertex's u bit for bit, and the
// split test and the unwrapping agree even where a step is half a turn.
static int turns_after(double a, double b) { return -int(std::floor(b - a + 0.5)); }

uint32_t split_needed(const Mesh& mesh, const AngularVertices& vertices, size_t f) {
    const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
    // Walk the regular corners the short way from one to the next: the
    // turns gathered around the closed loop are the winding number about
    // the axis, and the unwrapped u's spread is what the face would span.
    uint32_t pole_corner = no_split, regular = 0;
    int turns = 0;
    double low = HUGE_VAL, high = -HUGE_VAL, first = 0, previous = 0;
    for (uint32_t c = begin; c < begin + n; ++c) {
        const uint32_t vertex = mesh.face_vertices[c];
        if (u_undefined(vertices, vertex)) {
            if (pole_corner == no_split) pole_corner = c - begin;
            continue;
        }
        const double u = vertices.uv[vertex].x;
        if (regular++ == 0) first = u;
        else turns += turns_after(previous, u);
        low = std::min(low, u + turns);
        high = std::max(high, u + turns);
        previous = u;
    }
    if (regular < 2) return no_split;
    const int winding = turns + turns_after(previous, first);
    const bool winds = pole_corner == no_split && regular >= 3 && winding != 0;
    // Half a turn within rounding is an edge through the axis: split too,
    // the fan then has two triangles with the pierce point on that edge.
    if (!winds && high - low < 0.5 - 1e-9) return no_split;
    return pole_corner == no_split ? split_at_pierce_point : pole_corner;
}

struct UnwrapCounts {
    size_t seam_faces = 0, pole_corners = 0;
};

// Writes face f's corner UVs; returns what it had to fix.
static UnwrapCounts unwrap_face(const Mesh& mesh, const AngularVertices& vertices, size_t f,
                                std::vector<Vec2>& corner_uv) {
    const uint32_t begin = mesh.face_begin(f), end = begin + mesh.face_size(f);
    // Visits the regular corners in order with the whole turns each needs
    // to follow the previous one.
    auto walk = [&](auto&& visit) {
        double previous = 0;
        int turns = 0;
        bool first = true;
        for (uint32_t c = begin; c < end; ++c) {
            const uint32_t vertex = mesh.face_vertices[c];
            if (u_undefined(vertices, vertex)) continue;
            const double u = vertices.uv[vertex].x;
            if (!first) turns += turns_after(previous, u);
            first = false;
            previous = u;
            visit(c, u, turns);
        }
    };
    // Unwrapping from the first corner may step below 0: lift the face by a
    // turn, so faces on the seam reach past u = 1 rather than below 0.
    double lowest = HUGE_VAL;
    walk([&](uint32_t, double u, int turns) { lowest = std::min(lowest, u + turns); });
    const int lift = lowest < 0 ? 1 : 0;
    UnwrapCounts counts;
    double sum_u = 0, sum_v = 0;
    size_t regular = 0, v_regular = 0;
    for (uint32_t c = begin; c < end; ++c) corner_uv[c] = vertices.uv[mesh.face_vertices[c]];
    walk([&](uint32_t c, double u, int turns) {
        corner_uv[c].x = u + (turns + lift);
        sum_u += corner_uv[c].x;
        ++regular;
        if (turns + lift != 0) counts.seam_faces = 1;
    });
    for (uint32_t c = begin; c < end; ++c)
        if (!v_undefined(vertices, mesh.face_vertices[c])) {
            sum_v += corner_uv[c].y;
            ++v_regular;
        }
    for (uint32_t c = begin; c < end; ++c) {
        const uint32_t vertex = mesh.face_vertices[c];
        if (!u_undefined(vertices, vertex)) continue;
        corner_uv[c].x = regular ? sum_u / double(regular) : 0.0;
        if (v_undefined(vertices, vertex) && v_regular) corner_uv[c].y = sum_v / double(v_regular);
        ++counts.pole_corners;
    }
    return counts;
}

void unwrap_faces(const Mesh& mesh, const AngularVertices& vertices, const std::vector<uint8_t>& mapped,
                  std::vector<Vec2>& corner_uv, ProjectionResult& result) {
    auto counts = parallel_reduce(
        mesh.face_count(), 4096, UnwrapCounts{},
        [&](size_t begin, size_t end) {
            UnwrapCounts chunk;
            for (size_t f = begin; f < end; ++f) {
                if (!mapped[f]) continue;
                UnwrapCounts face = unwrap_face(mesh, vertices, f, corner_uv);
                chunk.seam_faces += face.seam_faces;
                chunk.pole_corners += face.pole_corners;
            }
            return chunk;
        },
        [](UnwrapCounts a, UnwrapCounts b) {
            return UnwrapCounts{a.seam_faces + b.seam_faces, a.pole_corners + b.pole_corners};
        });
    result.seam_faces += counts.seam_faces;
    result.pole_corners += counts.pole_corners;
}

}  // namespace meshtex::uv::detail
