// Gutter padding by repeated one-ring dilation (Blender's EXTEND margin):
// each pass reads only the previous pass's values, so the result does not
// depend on the order texels are visited. That is also what lets a pass run
// over bands of rows in parallel: every band first lists the texels it
// grows and their values, and only when all bands are done do they write
// them.
#include <meshtex/imageops.h>

#include <vector>

namespace meshtex::imageops {

namespace {

constexpr size_t kBandRows = 16;

// What one band grows in one pass: texel indices, and `channels` values each.
struct Growth {
    std::vector<size_t> texels;
    std::vector<float> values;
};

// For every column x, whether rows y - 1, y or y + 1 hold a filled texel
// there: an empty texel can grow only where this is set at x - 1, x or
// x + 1, which rules out most of an image's background in three byte reads.
void filled_near_row(std::span<const uint8_t> filled, int w, int h, int y, std::vector<uint8_t>& nearby) {
    const uint8_t* row = &filled[size_t(y) * size_t(w)];
    const uint8_t* above = y > 0 ? row - w : row;
    const uint8_t* below = y + 1 < h ? row + w : row;
    for (int x = 0; x < w; ++x) nearby[size_t(x)] = above[x] | row[x] | below[x];
}

// The empty texels of rows [begin, end) with a filled 8-neighbour, each
// with the mean of those neighbours.
void find_growth(const Image& image, std::span<const uint8_t> filled, size_t begin, size_t end, Growth& out) {
    const int w = image.width, h = image.height, c = image.channels;
    std::vector<uint8_t> nearby(static_cast<size_t>(w));
    std::vector<float> sums(static_cast<size_t>(c));
    out.texels.clear();
    out.values.clear();
    for (int y = int(begin); y < int(end); ++y) {
        filled_near_row(filled, w, h, y, nearby);
        for (int x = 0; x < w; ++x) {
            const size_t index = size_t(y) * size_t(w) + size_t(x);
            const bool near_filled =
                nearby[size_t(x)] || (x > 0 && nearby[size_t(x - 1)]) || (x + 1 < w && nearby[size_t(x + 1)]);
            if (filled[index] || !near_filled) continue;
            int count = 0;
            std::fill(sums.begin(), sums.end(), 0.0f);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = x + dx, ny = y + dy;
                    if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    size_t n = size_t(ny) * size_t(w) + size_t(nx);
                    if (!filled[n]) continue;
                    ++count;
                    for (int k = 0; k < c; ++k) sums[size_t(k)] += image.pixels[n * size_t(c) + size_t(k)];
                }
            out.texels.push_back(index);
            for (int k = 0; k < c; ++k) out.values.push_back(sums[size_t(k)] / float(count));
        }
    }
}

void apply_growth(Image& image, std::span<uint8_t> filled, const Growth& g) {
    const size_t c = size_t(image.channels);
    for (size_t i = 0; i < g.texels.size(); ++i) {
        filled[g.texels[i]] = 1;
        std::copy_n(&g.values[i * c], c, &image.pixels[g.texels[i] * c]);
    }
}

}  // namespace

void dilate(Image& image, std::span<uint8_t> filled, int texels) {
    const size_t h = size_t(image.height);
    std::vector<Growth> bands((h + kBandRows - 1) / kBandRows);
    for (int pass = 0; pass < texels; ++pass) {
        parallel_for(bands.size(), 1, [&](size_t begin, size_t end) {
            for (size_t b = begin; b < end; ++b)
                find_growth(image, filled, b * kBandRows, std::min(h, (b + 1) * kBandRows), bands[b]);
        });
        bool grew = false;
        for (const Growth& g : bands) grew |= !g.texels.empty();
        if (!grew) return;
        parallel_for(bands.size(), 1, [&](size_t begin, size_t end) {
            for (size_t b = begin; b < end; ++b) apply_growth(image, filled, bands[b]);
        });
    }
}

}  // namespace meshtex::imageops
