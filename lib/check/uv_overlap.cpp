// UV_OVERLAP: every face's fan triangles scanned over one repeat-wrapped
// UV tile at the check resolution (meshtex/texel_scan.h's strict-inside
// rule, as the overlap metric), into a grid that keeps
// the first face to cover each texel centre. A face covering texels that
// earlier faces own overlaps them: it is reported once, with the number of
// such texels and the first face it met.
//
// Cost O(faces + covered texels), except that a row every texel of which
// was owned before the face began is counted per span, not per texel: a
// layout that stacks many faces on one region (every face of a box on the
// whole square) stays linear in the number of rows it touches.
#include "mesh_rules.h"

#include <meshtex/texel_scan.h>

#include <algorithm>

namespace meshtex::check {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

class OwnerGrid {
public:
    OwnerGrid(int resolution, size_t faces)
        : resolution_(uint32_t(resolution)), owner_(size_t(resolution) * resolution, kNone),
          owned_(resolution, 0), full_since_(resolution, kNone), overlaps_(faces, 0), first_other_(faces, kNone) {}

    void set_face(uint32_t face) { face_ = face; }
    void cover_span(int row, int first, int64_t length) {
        length = std::min<int64_t>(length, resolution_);   // a span wider than the tile covers each texel of the row
        uint32_t column = uint32_t(first);
        uint32_t* cells = owner_.data() + size_t(row) * resolution_;
        if (full_since_[row] < face_) {   // every texel owned by earlier faces
            overlap(cells[column], uint32_t(length));
            return;
        }
        for (int64_t k = 0; k < length; ++k) {
            uint32_t& cell = cells[column];
            if (cell == kNone) {
                cell = face_;
                if (++owned_[row] == resolution_) full_since_[row] = face_;
            } else if (cell != face_) {
                overlap(cell, 1);
            }
            if (++column == resolution_) column = 0;
        }
    }
    uint32_t overlaps(uint32_t face) const { return overlaps_[face]; }
    uint32_t first_other(uint32_t face) const { return first_other_[face]; }

private:
    void overlap(uint32_t other, uint32_t texels) {
        if (first_other_[face_] == kNone) first_other_[face_] = other;
        overlaps_[face_] += texels;
    }

    uint32_t resolution_, face_ = 0;
    std::vector<uint32_t> owner_;        // first face per texel
    std::vector<uint32_t> owned_;        // texels with an owner, per row
    std::vector<uint32_t> full_since_;   // the face that took a row's last texel
    std::vector<uint32_t> overlaps_;     // texels a face shares with earlier faces
    std::vector<uint32_t> first_other_;  // the first earlier face it met
};

}  // namespace

void check_uv_overlap(const MeshContext& m, FindingSink& sink) {
    const int rule = sink.rule("UV_OVERLAP");
    if (!sink.enabled(rule)) return;
    const Mesh& mesh = m.mesh;
    const int resolution = m.settings.thresholds.resolution;
    OwnerGrid grid(resolution, mesh.face_count());
    const TexelScan scan{resolution, resolution, EdgeRule::StrictInside, TexelWrap::Repeat};
    const double r = resolution;
    auto texel_point = [&](uint32_t corner) {
        const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
        return Vec2{uv[0] * r, uv[1] * r};
    };
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        grid.set_face(f);
        const uint32_t c0 = mesh.face_begin(f), size = mesh.face_size(f);
        for (uint32_t k = 1; k + 1 < size; ++k) {
            const Vec2 triangle[3] = {texel_point(c0), texel_point(c0 + k), texel_point(c0 + k + 1)};
            // A face repeating over more than 256 tiles (Unscannable) is
            // left to UV_SPANS_HALF_TEXTURE, which reports it.
            scan_texel_centres(triangle, scan, grid);
        }
    }
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        if (grid.overlaps(f))
            sink.add(rule, Pointer::face(f), fmt::arg("first", grid.first_other(f)), fmt::arg("face", f),
                     fmt::arg("texels", grid.overlaps(f)), fmt::arg("resolution", resolution));
}

}  // namespace meshtex::check
