// Height map to tangent-space normal map, row by row: the derivative along
// the columns (smoothed across rows for Sobel and Scharr) and along the rows
// (smoothed across columns), then normalised and encoded in one pass.
#include "encode.h"
#include "height_plane.h"
#include "stencil.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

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

namespace {

// What every row needs: the checked height plane, the stencils and the
// slope factors. Shared by the rows handed out, so it lives as long as
// they do.
class NormalRows {
public:
    NormalRows(const Image& height, const ImageOptions& options, const std::string& name)
        : plane_(height, options.channel, name),
          kernel_{derivative_stencil(options.filter, options.wrap, plane_.width()),
                  derivative_stencil(options.filter, options.wrap, plane_.height()),
                  smoothing_stencil(options.filter, options.wrap, plane_.width()),
                  smoothing_stencil(options.filter, options.wrap, plane_.height())},
          kx_(float(options.strength * options.height_range / options.texel_width)),
          // Rows run down; OpenGL's +y is up, so its y slope is minus the row slope.
          ky_(float(options.strength * options.height_range / options.texel_height) *
              (options.y == YAxis::Up ? 1.0f : -1.0f)),
          levels_(quantisation_levels(options.bits)) {}

    int width() const { return plane_.width(); }
    int height() const { return plane_.height(); }

    // Rows [begin, end) of the map into `out`, 3 interleaved channels.
    void compute(size_t begin, size_t end, float* out) const {
        const size_t width = size_t(plane_.width());
        thread_local std::vector<float> gx, gy, gz;
        gx.resize(width);
        gy.resize(width);
        gz.resize(width);
        for (size_t y = begin; y < end; ++y) {
            derivatives(y, gx.data(), gy.data());
            encode(gx, gy, gz);
            float* pixel = out + (y - begin) * width * 3;
            for (size_t x = 0; x < width; ++x) {
                pixel[3 * x] = gx[x];
                pixel[3 * x + 1] = gy[x];
                pixel[3 * x + 2] = gz[x];
            }
        }
    }

private:
    // The derivatives of row y along the columns (gx) and the rows (gy).
    void derivatives(size_t y, float* gx, float* gy) const {
        const int width = plane_.width();
        std::fill(gx, gx + width, 0.0f);
        std::fill(gy, gy + width, 0.0f);
        const Taps& across = kernel_.smooth_y.at[y];
        for (int k = 0; k < across.count; ++k)
            add_along_row(plane_.row(across.index[k]), kernel_.dx, across.weight[k], width, gx);
        const Taps& down = kernel_.dy.at[y];
        for (int k = 0; k < down.count; ++k) {
            const float* row = plane_.row(down.index[k]);
            if (kernel_.smooth_x.interior.count == 1) {
                for (int x = 0; x < width; ++x) gy[x] += down.weight[k] * row[x];
            } else {
                add_along_row(row, kernel_.smooth_x, down.weight[k], width, gy);
            }
        }
    }

    // Slopes to encoded normals, planar so each loop vectorises.
    void encode(std::vector<float>& gx, std::vector<float>& gy, std::vector<float>& gz) const {
        for (size_t x = 0; x < gx.size(); ++x) {
            float nx = -kx_ * gx[x], ny = ky_ * gy[x];
            float inverse = 1.0f / std::sqrt(nx * nx + ny * ny + 1.0f);
            gx[x] = nx * inverse * 0.5f + 0.5f;
            gy[x] = ny * inverse * 0.5f + 0.5f;
            gz[x] = inverse * 0.5f + 0.5f;
        }
        if (levels_ > 0)
            for (std::vector<float>* channel : {&gx, &gy, &gz})
                for (float& e : *channel) e = quantise(e, levels_);
    }

    HeightPlane plane_;
    Kernel kernel_;
    float kx_, ky_, levels_;
};

}  // namespace

ImageRows normal_map_rows(const Image& height, const ImageOptions& options, const std::string& name) {
    check_image_options(options);
    auto normals = std::make_shared<const NormalRows>(height, options, name);
    ImageRows rows{normals->width(), normals->height(), 3, {}};
    rows.rows = [normals](size_t first, size_t count, float* scratch) {
        normals->compute(first, first + count, scratch);
        return static_cast<const float*>(scratch);
    };
    return rows;
}

Image normal_map_from_height(const Image& height, const ImageOptions& options, const std::string& name) {
    const ImageRows rows = normal_map_rows(height, options, name);
    Image out(rows.width, rows.height, 3, Image::Unfilled{});
    ProgressCounter progress(options.progress, size_t(rows.height));
    parallel_for(size_t(rows.height), 16, [&](size_t begin, size_t end) {
        rows.rows(begin, end - begin, &out.pixels[begin * size_t(rows.width) * 3]);
    }, progress);
    return out;
}

Vec3 decode_normal(const Image& map, int x, int y) {
    Vec3 n{map.at(x, y, 0) * 2.0 - 1, map.at(x, y, 1) * 2.0 - 1, map.at(x, y, 2) * 2.0 - 1};
    return normalized(n, n);
}

}  // namespace meshtex::normalmap
