// Height map to tangent-space normal map, row by row: the derivative along
// the columns (smoothed across rows for Sobel and Scharr) and along the rows
// (smoothed across columns), then normalised and encoded in one pass.
#include "encode.h"
#include "height_plane.h"
#include "stencil.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::normalmap {

namespace {

// out[x] += scale * (stencil applied along the row at x), for every x. The
// interior runs one tap at a time over the row, a loop compilers vectorise.
void add_along_row(const float* row, const AxisStencil& s, float scale, int width, float* out) {
    const Taps& in = s.interior;
    for (int k = 0; k < in.count; ++k) {
        const float w = scale * in.weight[k];
        const float* src = row + in.index[k];
        for (int x = s.margin; x < width - s.margin; ++x) out[x] += w * src[x];
    }
    auto gather = [&](int x) {
        const Taps& t = s.at[size_t(x)];
        float sum = 0;
        for (int k = 0; k < t.count; ++k) sum += t.weight[k] * row[t.index[k]];
        out[x] += scale * sum;
    };
    for (int x = 0; x < std::min(s.margin, width); ++x) gather(x);
    for (int x = std::max(width - s.margin, s.margin); x < width; ++x) gather(x);
}

struct Kernel {
    AxisStencil dx, dy;             // derivatives along columns (x) and rows (y)
    AxisStencil smooth_x, smooth_y; // smoothing across them
};

}  // namespace

void check_image_options(const ImageOptions& o) {
    if (o.bits != 8 && o.bits != 16 && o.bits != 32)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("normalmap::ImageOptions::bits must be 8, 16 or 32, not {}", o.bits))
            .naming({"normalmap::ImageOptions::bits"});
    for (double v : {o.height_range, o.texel_width, o.texel_height, o.strength})
        if (!std::isfinite(v)) throw Error(ExitStatus::Usage, "", "height range, texel size and strength must be finite");
    if (!(o.texel_width > 0 && o.texel_height > 0))
        throw Error(ExitStatus::Usage, "", "the texel size must be positive");
    if (o.channel < 0) throw Error(ExitStatus::Usage, "", "the channel must not be negative");
}

Image normal_map_from_height(const Image& height, const ImageOptions& options, const std::string& name) {
    check_image_options(options);
    const HeightPlane plane(height, options.channel, name);
    const int width = plane.width(), rows = plane.height();
    const Kernel kernel{derivative_stencil(options.filter, options.wrap, width),
                        derivative_stencil(options.filter, options.wrap, rows),
                        smoothing_stencil(options.filter, options.wrap, width),
                        smoothing_stencil(options.filter, options.wrap, rows)};
    const float kx = float(options.strength * options.height_range / options.texel_width);
    // Rows run down; OpenGL's +y is up, so its y slope is minus the row slope.
    const float ky = float(options.strength * options.height_range / options.texel_height) *
                     (options.y == YAxis::Up ? 1.0f : -1.0f);
    const float levels = quantisation_levels(options.bits);

    Image out(width, rows, 3, Image::Unfilled{});
    ProgressCounter progress(options.progress, size_t(rows));
    parallel_for(size_t(rows), 16, [&](size_t begin, size_t end) {
        std::vector<float> gx(static_cast<size_t>(width)), gy(static_cast<size_t>(width)), gz(static_cast<size_t>(width));
        for (size_t y = begin; y < end; ++y) {
            std::fill(gx.begin(), gx.end(), 0.0f);
            std::fill(gy.begin(), gy.end(), 0.0f);
            const Taps& across = kernel.smooth_y.at[y];
            for (int k = 0; k < across.count; ++k)
                add_along_row(plane.row(across.index[k]), kernel.dx, across.weight[k], width, gx.data());
            const Taps& down = kernel.dy.at[y];
            for (int k = 0; k < down.count; ++k) {
                const float* row = plane.row(down.index[k]);
                if (kernel.smooth_x.interior.count == 1) {
                    for (int x = 0; x < width; ++x) gy[size_t(x)] += down.weight[k] * row[x];
                } else {
                    add_along_row(row, kernel.smooth_x, down.weight[k], width, gy.data());
                }
            }
            // Planar first, so each loop vectorises; then interleaved.
            for (int x = 0; x < width; ++x) {
                float nx = -kx * gx[size_t(x)], ny = ky * gy[size_t(x)];
                float inverse = 1.0f / std::sqrt(nx * nx + ny * ny + 1.0f);
                gx[size_t(x)] = nx * inverse * 0.5f + 0.5f;
                gy[size_t(x)] = ny * inverse * 0.5f + 0.5f;
                gz[size_t(x)] = inverse * 0.5f + 0.5f;
            }
            if (levels > 0)
                for (std::vector<float>* channel : {&gx, &gy, &gz})
                    for (float& e : *channel) e = quantise(e, levels);
            float* pixel = &out.pixels[y * size_t(width) * 3];
            for (int x = 0; x < width; ++x) {
                pixel[3 * x] = gx[size_t(x)];
                pixel[3 * x + 1] = gy[size_t(x)];
                pixel[3 * x + 2] = gz[size_t(x)];
            }
        }
    }, progress);
    return out;
}

Vec3 decode_normal(const Image& map, int x, int y) {
    Vec3 n{map.at(x, y, 0) * 2.0 - 1, map.at(x, y, 1) * 2.0 - 1, map.at(x, y, 2) * 2.0 - 1};
    return normalized(n, n);
}

}  // namespace meshtex::normalmap
