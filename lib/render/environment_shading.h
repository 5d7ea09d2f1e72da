// Internal: the preview's environment terms, reflection and refraction of
// the environment at a surface point and the environment as background,
// each looked up over the footprint of its sample.
#pragma once

#include "preview_scene.h"

namespace meshtex::render::detail {

// A shaded point and how it changes across one sample of the frame.
struct SurfacePoint {
    Vec3 p, dp_dx, dp_dy;   // world position and its screen derivatives
    Vec3 n, dn_dx, dn_dy;   // unit shading normal, facing the viewer, and its derivatives
};

// The colour after the environment term that options.environment_surface
// names (RenderOptions), given the lit colour. Preconditions:
// options.environment set, s.n unit. Cost: one or two filtered lookups and
// four evaluations of the direction either side of the sample.
Vec3 environment_term(const RenderOptions& options, const SurfacePoint& s, Vec3 eye, Vec3 lit);

// Fills every sample of `frame` (3 channels) with the environment's
// radiance along the camera's ray through the sample's centre, filtered over
// the sample. Parallel over rows; deterministic.
void fill_environment_background(raster::Framebuffer& frame, const Camera& camera,
                                 const texture::Environment& environment);

}  // namespace meshtex::render::detail
