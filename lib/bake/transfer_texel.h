// Internal: one texel of a transfer bake. Its n x n samples on LOW's
// surface become rays, the rays' hits on HIGH become every map's values,
// and the texel is their mean over the samples that hit.
#pragma once

#include <meshtex/bake.h>

#include "surface_map.h"
#include "transfer_source.h"

#include <vector>

namespace meshtex::bake {

// LOW prepared for sampling: triangles with normals (and MikkTSpace tangents
// when a tangent-space map is baked), the cage's positions on the same
// triangles, and the texel-space surface map (charts extended past their
// edges).
struct TransferTarget {
    Mesh mesh;
    std::vector<Vec3> cage;   // empty: rays along the normal
    SurfaceMap map;
};

// Where each map's values sit in a texel's value array.
struct TransferLayout {
    std::vector<TransferRequest> maps;
    std::vector<int> offsets;   // first value of each map
    int values = 0;             // in all
    bool secondary = false;     // some map casts rays from the hits (Ao, Thickness)

    explicit TransferLayout(std::span<const TransferRequest> requested);
    static int channels(const TransferRequest& request);
    // Maps whose value comes from rays cast from the hit (many per sample).
    static bool is_secondary(TransferMap map) { return map == TransferMap::Ao || map == TransferMap::Thickness; }
};

struct TransferReach {
    double max_distance = 0, ao_distance = 0;
    int ao_rays = 0;
    normalmap::YAxis y = normalmap::YAxis::Up;
    normalmap::Bitangent bitangent = normalmap::Bitangent::PerPixel;
};

// Shades texels; one per thread (it keeps scratch buffers).
class TexelShader {
public:
    TexelShader(const TransferTarget& target, const TransferSource& source, const TransferLayout& layout,
                const TransferReach& reach, int width);

    struct Outcome {
        int samples = 0, hits = 0;
        size_t secondary_rays = 0;
        double refinement = 0;
    };
    // Texel (x, y) through LOW's triangle `id`, n x n samples; inside a chart
    // every sample finds its own triangle, a gutter texel's follow its
    // centre's continuation. Writes layout.values means to `out` (normals
    // unit, in [-1, 1]) when some sample hit; leaves it alone otherwise.
    // A gutter texel casts no secondary rays: its secondary maps' values
    // are left 0, for the caller to fill (is_secondary).
    Outcome shade(int x, int y, uint32_t id, int n, bool gutter, double* out);

private:
    struct Sample {
        Vec3 point, normal;
        uint32_t triangle;
        double b[3];
    };
    // `inside`: q belongs to a covered texel, whose samples stay on its chart.
    Sample sample_at(Vec2 q, const SurfaceMap::Continuation& c, bool inside) const;
    raycast::Hit nearest_hit(const Sample& s, size_t first_ray) const;
    void add_values(const Sample& s, const raycast::Hit& hit, uint64_t texel, uint32_t sample_id, bool gutter,
                    Outcome& outcome, double* sums);
    double ambient_occlusion(Vec3 point, Vec3 normal, Vec3 facet, uint64_t texel, uint32_t sample_id);
    double thickness(Vec3 point, Vec3 normal, Vec3 facet, uint64_t texel, uint32_t sample_id);

    const TransferTarget& target_;
    const TransferSource& source_;
    const TransferLayout& layout_;
    TransferReach reach_;
    int width_;
    std::vector<Sample> samples_;
    std::vector<raycast::Ray> rays_;
    std::vector<raycast::Hit> hits_;
    std::vector<raycast::Ray> secondary_;
    std::vector<uint8_t> blocked_;
    std::vector<raycast::Hit> secondary_hits_;
    std::vector<double> sums_;
};

}  // namespace meshtex::bake
