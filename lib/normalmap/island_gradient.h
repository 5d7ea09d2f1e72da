// Internal: the height gradient of mesh mode, whose stencils never read
// across a UV island's boundary: where a tap falls outside the texel's own
// island (or the image), the stencil falls back to a lower-order or
// one-sided one inside it.
#pragma once

#include <meshtex/normalmap.h>
#include <meshtex/raster.h>

#include <string>
#include <vector>

namespace meshtex::normalmap {

struct HeightField {
    int width = 0, height = 0;
    std::vector<float> h;   // the height channel, row-major
    float at(int x, int y) const { return h[size_t(y) * size_t(width) + size_t(x)]; }
};

// The height channel, checked: Error(InvalidInput, name) for an empty image
// or a non-finite height (naming the texel), Error(Usage) for a channel it
// lacks.
HeightField height_field(const Image& image, const ImageOptions& options, const std::string& name);

class IslandGradient {
public:
    // Islands: triangles joined by edges whose two UV values they share.
    IslandGradient(const HeightField& field, const raster::TexelCoverage& coverage, const Mesh& triangles,
                   const ImageOptions& options);

    // (dh/dx, dh/drow) in data units per texel at a covered texel.
    Vec2 at(int x, int y) const;

private:
    bool same_island(int x, int y, uint32_t island) const;
    double along(int x, int y, int dx, int dy, uint32_t island) const;   // one derivative, (dx, dy) its axis

    const HeightField& field_;
    const raster::TexelCoverage& coverage_;
    Filter filter_;
    std::vector<uint32_t> island_of_triangle_;
};

}  // namespace meshtex::normalmap
