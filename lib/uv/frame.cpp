// The one frame every cylindrical quantity is measured in (uv.h, "Frames").
#include <meshtex/uv.h>

namespace meshtex::uv {

// The world axis least aligned with `axis`; the first of x, y, z on a tie,
// so the usual axes get the usual seams (y -> x, z -> x, x -> y).
static Vec3 least_aligned_world_axis(Vec3 axis) {
    const Vec3 world[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(dot(world[i], axis)) < std::abs(dot(world[best], axis))) best = i;
    return world[best];
}

Frame make_frame(Vec3 axis, std::optional<Vec3> seam) {
    double axis_length = length(axis);
    if (!(axis_length > 0) || !std::isfinite(axis_length))
        throw Error(ExitStatus::Usage, "", "the axis must be a finite non-zero vector");
    Frame frame;
    frame.axis = axis * (1.0 / axis_length);
    Vec3 s = seam ? *seam : least_aligned_world_axis(frame.axis);
    // Gram-Schmidt: keep only the part of the seam direction across the axis.
    Vec3 across = s - frame.axis * dot(s, frame.axis);
    double across_length = length(across);
    if (!(across_length > 1e-9 * length(s)) || !std::isfinite(across_length))
        throw Error(ExitStatus::Usage, "", "the seam direction must not be parallel to the axis");
    frame.seam = normalized(across);
    frame.side = cross(frame.axis, frame.seam);
    return frame;
}

}  // namespace meshtex::uv
