// The IMAGE_* rules. Texel rules report once per image, with the count of
// texels and the first one in row order, since a broken map breaks
// millions of texels at once.
#include "findings.h"

#include <meshtex/raster.h>

#include <cmath>
#include <deque>

namespace meshtex::check {

namespace {

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Counts texels for which `bad(x, y)` holds and remembers the first.
struct TexelTally {
    size_t count = 0;
    int x = 0, y = 0;
    void add(int tx, int ty) {
        if (count++ == 0) x = tx, y = ty;
    }
    void report(FindingSink& sink, int rule, auto&&... args) const {
        if (count) sink.add(rule, Pointer::texel(x, y), fmt::arg("count", count), fmt::arg("x", x), fmt::arg("y", y), args...);
    }
};

void non_finite(const Image& image, FindingSink& sink) {
    TexelTally tally;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c)
                if (!std::isfinite(image.at(x, y, c))) tally.add(x, y);
    tally.report(sink, sink.rule("IMAGE_NON_FINITE"));
}

// Decoded as n = 2c - 1, the convention of integer maps and of float maps
// stored the same way; a float map with negative samples holds n itself.
void normal_map(const Image& image, const Thresholds& t, FindingSink& sink) {
    if (image.channels < 3) return;
    bool raw = false;
    for (float v : image.pixels) raw |= v < 0;
    TexelTally not_unit, negative;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            double n[3];
            for (int c = 0; c < 3; ++c) n[c] = raw ? image.at(x, y, c) : 2.0 * image.at(x, y, c) - 1;
            const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!std::isfinite(l)) continue;
            if (std::abs(l - 1) > t.normal_map_tolerance) not_unit.add(x, y);
            // Below the half-step of 8-bit storage, which cannot hold 0.
            if (n[2] < -1.0 / 255) negative.add(x, y);
        }
    not_unit.report(sink, sink.rule("IMAGE_NORMAL_NOT_UNIT"), fmt::arg("limit", t.normal_map_tolerance));
    negative.report(sink, sink.rule("IMAGE_NORMAL_NEGATIVE_Z"));
}

// The value a majority of `texels` share (Boyer-Moore vote, then a count),
// or nothing when no value holds more than half of them.
std::optional<size_t> majority_texel(const Image& image, const std::vector<size_t>& texels) {
    auto same = [&](size_t a, size_t b) {
        for (int c = 0; c < image.channels; ++c)
            if (image.pixels[a * image.channels + c] != image.pixels[b * image.channels + c]) return false;
        return true;
    };
    size_t candidate = 0, votes = 0;
    for (size_t t : texels) {
        if (votes == 0) candidate = t, votes = 1;
        else votes += same(t, candidate) ? 1 : size_t(-1);
    }
    if (texels.empty()) return std::nullopt;
    size_t count = 0;
    for (size_t t : texels) count += same(t, candidate);
    if (2 * count <= texels.size()) return std::nullopt;
    return candidate;
}

// Texels within `padding` (8-neighbour steps) of the layout's texels that
// still hold the background, the majority value of the texels farther out,
// while the chart texel they are nearest to does not.
void unpadded(const Image& image, const Mesh& layout, const Thresholds& t, FindingSink& sink) {
    const int rule = sink.rule("IMAGE_UNPADDED");
    if (!sink.enabled(rule) || !layout.uv.present()) return;
    std::vector<raster::TexelTriangle> triangles;
    for (uint32_t f = 0; f < layout.face_count(); ++f) {
        const uint32_t c0 = layout.face_begin(f);
        auto at = [&](uint32_t c) {
            const double* uv = layout.uv.value(layout.uv.indices[c]);
            return raster::uv_to_texel({uv[0], uv[1]}, image.width, image.height);
        };
        for (uint32_t k = 1; k + 1 < layout.face_size(f); ++k)
            triangles.push_back({{at(c0), at(c0 + k), at(c0 + k + 1)}});
    }
    const raster::TexelCoverage coverage = raster::rasterize(triangles, image.width, image.height, true);
    const size_t n = size_t(image.width) * image.height;
    constexpr uint32_t kFar = UINT32_MAX;
    std::vector<uint32_t> distance(n, kFar);
    std::vector<size_t> source(n, 0);
    std::deque<size_t> queue;
    for (size_t i = 0; i < n; ++i)
        if (coverage.texels[i].coverage != raster::Coverage::None) distance[i] = 0, source[i] = i, queue.push_back(i);
    while (!queue.empty()) {
        const size_t i = queue.front();
        queue.pop_front();
        if (distance[i] >= uint32_t(t.padding)) continue;
        const int x = int(i % image.width), y = int(i / image.width);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
                const size_t j = size_t(ny) * image.width + nx;
                if (distance[j] == kFar) distance[j] = distance[i] + 1, source[j] = source[i], queue.push_back(j);
            }
    }
    std::vector<size_t> far;
    for (size_t i = 0; i < n; ++i)
        if (distance[i] == kFar) far.push_back(i);
    const std::optional<size_t> background = majority_texel(image, far);
    if (!background) return;
    auto same = [&](size_t a, size_t b) {
        for (int c = 0; c < image.channels; ++c)
            if (image.pixels[a * image.channels + c] != image.pixels[b * image.channels + c]) return false;
        return true;
    };
    TexelTally tally;
    for (size_t i = 0; i < n; ++i)
        if (distance[i] != kFar && distance[i] > 0 && same(i, *background) && !same(source[i], *background))
            tally.add(int(i % image.width), int(i / image.width));
    tally.report(sink, rule, fmt::arg("padding", t.padding));
}

}  // namespace

FileReport check_image(const Image& image, const ImageSourceFormat& source, const std::string& name,
                       const Settings& settings, const Mesh* layout) {
    FileReport report;
    report.file = name;
    report.kind = "image";
    report.info = {{"width", double(image.width)}, {"height", double(image.height)},
                   {"channels", double(image.channels)}, {"bits", double(source.bits)}};
    FindingSink sink(report, settings);
    const Thresholds& t = settings.thresholds;
    const ImageRole role = settings.image_role == ImageRole::Auto ? image_role_for(name) : settings.image_role;
    non_finite(image, sink);
    if (image.width > t.max_image_size || image.height > t.max_image_size)
        sink.add(sink.rule("IMAGE_TOO_LARGE"), Pointer{}, fmt::arg("width", image.width),
                 fmt::arg("height", image.height), fmt::arg("limit", t.max_image_size));
    if (!power_of_two(image.width) || !power_of_two(image.height))
        sink.add(sink.rule("IMAGE_NOT_POWER_OF_TWO"), Pointer{}, fmt::arg("width", image.width),
                 fmt::arg("height", image.height));
    if (role == ImageRole::Height && !source.floating && source.bits <= 8)
        sink.add(sink.rule("IMAGE_HEIGHT_LOW_BIT_DEPTH"), Pointer{}, fmt::arg("bits", source.bits));
    const bool data = role == ImageRole::Height || role == ImageRole::Normal || role == ImageRole::Data;
    if (data && source.srgb_tagged)
        sink.add(sink.rule("IMAGE_DATA_SRGB"), Pointer{}, fmt::arg("role", check::name(role)));
    if (role == ImageRole::Normal) normal_map(image, t, sink);
    if (layout) unpadded(image, *layout, t, sink);
    sink.finish();
    return report;
}

}  // namespace meshtex::check
