// Internal: the height gradient of mesh mode, whose stencils never read
// across a UV island's boundary: where a tap falls outside the texel's own
// island (or the image), the stencil falls back to a lower-order or
// one-sided one inside it.
#pragma once

#include <meshtex/normalmap.h>
#include <meshtex/raster.h>

#include "height_plane.h"

#include <vector>

namespace meshtex::normalmap {

class IslandGradient {
public:
    // Islands: triangles joined by edges whose two UV values they share.
    IslandGradient(const HeightPlane& field, const raster::TexelCoverage& coverage, const Mesh& triangles,
                   const ImageOptions& options);

    // (dh/dx, dh/drow) in data units per texel at a covered texel.
    Vec2 at(int x, int y) const;

private:
    bool same_island(int x, int y, uint32_t island) const;
    double along(int x, int y, int dx, int dy, uint32_t island) const;   // one derivative, (dx, dy) its axis

    const HeightPlane& field_;
    const raster::TexelCoverage& coverage_;
    Filter filter_;
    std::vector<uint32_t> island_of_triangle_;
};

}  // namespace meshtex::normalmap
