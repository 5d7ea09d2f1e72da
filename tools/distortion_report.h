// The distortion figures of a UV layout as report/JSON fields, shared by the
// programs that make or inspect UVs (meshtex-info, meshtex-revolve,
// meshtex-uv) so every report names them the same way.
#pragma once

#include <meshtex/cli.h>
#include <meshtex/uv.h>

namespace meshtex {

inline void add_distortion(cli::JsonObject& json, const std::string& prefix, const uv::DistortionMetrics& m) {
    json.set(prefix + "/triangles", m.triangles);
    json.set(prefix + "/degenerate_uv_triangles", m.degenerate_uv);
    json.set(prefix + "/degenerate_3d_triangles", m.degenerate_3d);
    json.set(prefix + "/l2_stretch", m.l2_stretch);
    json.set(prefix + "/linf_stretch", m.linf_stretch);
    json.set(prefix + "/angle_distortion", m.angle_distortion);
    json.set(prefix + "/area_distortion", m.area_distortion);
    json.set(prefix + "/charts", m.charts);
    json.set(prefix + "/flipped_faces", m.flipped);
    json.set(prefix + "/spanning_faces", m.spanning);
    json.set(prefix + "/overlap_texels", m.overlap_texels);
    json.set(prefix + "/overlap_fraction", m.overlap_fraction);
    json.set(prefix + "/overlap_resolution", m.overlap_resolution);
    json.set(prefix + "/texel_density/min", m.density_min);
    json.set(prefix + "/texel_density/max", m.density_max);
    json.set(prefix + "/texel_density/spread", m.density_spread);
}

}  // namespace meshtex
