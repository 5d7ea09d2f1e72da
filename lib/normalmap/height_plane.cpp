// The checked height plane; the finiteness scan runs over rows in parallel.
#include "height_plane.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::normalmap {

namespace {

// Throws for the first non-finite height of the channel, in row order.
void check_finite(const Image& image, int channel, const std::string& name) {
    std::vector<char> bad(size_t(image.height), 0);
    parallel_for(size_t(image.height), 64, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y) {
            const float* p = &image.pixels[y * size_t(image.width) * size_t(image.channels) + size_t(channel)];
            bool finite = true;
            for (int x = 0; x < image.width; ++x) finite &= std::isfinite(p[size_t(x) * size_t(image.channels)]);
            bad[y] = !finite;
        }
    });
    auto row = std::find(bad.begin(), bad.end(), 1);
    if (row == bad.end()) return;
    int y = int(row - bad.begin());
    for (int x = 0; x < image.width; ++x) {
        float h = image.at(x, y, channel);
        if (!std::isfinite(h))
            throw Error(ExitStatus::InvalidInput, name, fmt::format("height is {} (channel {})", h, channel),
                        fmt::format("texel ({}, {})", x, y));
    }
}

}  // namespace

HeightPlane::HeightPlane(const Image& image, int channel, const std::string& name)
    : width_(image.width), height_(image.height) {
    if (image.empty())
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("height map is empty ({} x {} with {} channels)", image.width, image.height,
                                image.channels));
    if (channel >= image.channels)
        throw Error(ExitStatus::Usage, name,
                    fmt::format("no channel {}: the height map has {} channel{}", channel, image.channels,
                                image.channels == 1 ? "" : "s"));
    check_finite(image, channel, name);
    if (image.channels == 1) {
        data_ = image.pixels.data();
        return;
    }
    copy_.resize(size_t(image.width) * size_t(image.height));
    for (size_t t = 0; t < copy_.size(); ++t) copy_[t] = image.pixels[t * size_t(image.channels) + size_t(channel)];
    data_ = copy_.data();
}

}  // namespace meshtex::normalmap
