// A shadow map of the preview's directional light: depth drawn with the
// screen-space rasterizer from the light, looked up with a slope-scaled
// bias and a bilinear 3 x 3 percentage-closer filter (Reeves, Salesin and
// Cook 1987, "Rendering antialiased shadows with depth maps").
#include "shadow_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::render::detail {

ShadowMap::ShadowMap(const std::vector<Vec3>& positions, std::span<const uint32_t> indices, Vec3 light, int size)
    : light_(light), size_(size) {
    assert(!positions.empty() && size >= 1);
    const Box3 box = bounding_box(positions);
    centre_ = (box.min + box.max) * 0.5;
    radius_ = std::max(length(box.size()) * 0.5, 1e-30);
    // Any basis across the light; the helper axis is the world axis least
    // aligned with it, so the basis is well conditioned for every light.
    const Vec3 helper = std::abs(light.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    right_ = cross(helper, light);
    right_ = right_ * (1 / length(right_));
    up_ = cross(light, right_);

    std::vector<raster::ClipPosition> clip(positions.size());
    parallel_for(positions.size(), 4096, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            const Vec3 d = positions[v] - centre_;
            clip[v] = {dot(d, right_) / radius_, dot(d, up_) / radius_, -dot(d, light_) / radius_, 1};
        }
    });
    raster::Framebuffer frame(size, size, 1);
    raster::DrawOptions options;
    options.depth_test = raster::DepthTest::Less;
    options.cull_back_faces = false;   // a lone sheet casts its shadow whichever way it winds
    raster::draw(frame, clip, indices, options, [](const raster::Fragment&, float*) {});
    depth_ = std::move(frame.depth);
}

float ShadowMap::depth_at(int x, int y) const {
    x = std::clamp(x, 0, size_ - 1);
    y = std::clamp(y, 0, size_ - 1);
    return depth_[size_t(y) * size_t(size_) + size_t(x)];
}

double ShadowMap::lit(Vec3 p, Vec3 n) const {
    const Vec3 d = p - centre_;
    // Texel coordinates with texel centres at integers (the draw's pixel
    // centres lie at + 0.5, y down).
    const double fx = (dot(d, right_) / radius_ + 1) * 0.5 * size_ - 0.5;
    const double fy = (1 - dot(d, up_) / radius_) * 0.5 * size_ - 0.5;
    const double depth = -dot(d, light_) / radius_;
    // Beyond the map's square nothing was drawn: lit (a receiver such as the
    // ground plane reaches there; the clamped edge texels would smear).
    if (!(fx > -2 && fy > -2 && fx < size_ + 1 && fy < size_ + 1)) return 1;
    // The filter reads texels up to 2 * sqrt(2) texels from p, where a plane
    // tilted by theta from the light lies tan(theta) texels of depth deeper
    // per texel: 3 tan(theta) covers them, 1 more the rounding of curved
    // surfaces between texel centres.
    const double cos_t = std::clamp(std::abs(dot(n, light_)), 0.0, 1.0);
    const double tan_t = cos_t > 0 ? std::min(10.0, std::sqrt(1 - cos_t * cos_t) / cos_t) : 10.0;
    const double texel = 2.0 / size_;   // one texel in the depth's units (both scaled by 1 / radius)
    const double biased = depth - texel * (1 + 3 * tan_t);
    const double x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
    const double wx[4] = {1 - ax, 1, 1, ax}, wy[4] = {1 - ay, 1, 1, ay};
    double sum = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            if (biased <= depth_at(int(x0) - 1 + i, int(y0) - 1 + j)) sum += wx[i] * wy[j];
    return sum / 9;
}

}  // namespace meshtex::render::detail
