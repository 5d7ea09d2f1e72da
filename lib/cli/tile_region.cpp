// Tile regions: the bands of --tile, the rectangles of --region, and views
// of an image's rows restricted to one.
#include <meshtex/tiles.h>

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cstring>

namespace meshtex::tiles {

namespace {

// Decimal integers separated by `separator`, all of the text; empty when it
// is not that.
std::vector<long long> integers(std::string_view text, char separator) {
    std::vector<long long> values;
    size_t at = 0;
    for (;;) {
        const size_t end = std::min(text.find(separator, at), text.size());
        long long v = 0;
        const char* first = text.data() + at;
        const char* last = text.data() + end;
        auto [ptr, ec] = std::from_chars(first, last, v);
        if (first == last || ec != std::errc() || ptr != last) return {};
        values.push_back(v);
        if (end == text.size()) return values;
        at = end + 1;
    }
}

}  // namespace

Region tile_band(int index, int count, int width, int height) {
    assert(index >= 0 && index < count);
    // In 64 bits: index * height reaches 2^14 * 2^31.
    const int y0 = int((long long)index * height / count), y1 = int((long long)(index + 1) * height / count);
    return {0, y0, width, y1 - y0};
}

Region parse_tile(std::string_view text, int width, int height) {
    auto fail = [&](const std::string& what) {
        throw Error(ExitStatus::Usage, "", fmt::format("--tile '{}': {}", text, what));
    };
    const std::vector<long long> v = integers(text, '/');
    if (v.size() != 2) fail("expected INDEX/COUNT, e.g. 0/8");
    if (v[1] < 1 || v[1] > (1 << 20)) fail("COUNT must be 1 to 1048576");
    if (v[0] < 0 || v[0] >= v[1]) fail(fmt::format("INDEX must be 0 to {} (COUNT - 1)", v[1] - 1));
    const Region band = tile_band(int(v[0]), int(v[1]), width, height);
    if (band.height == 0) fail(fmt::format("the band is empty: {} tiles of a {}-row image", v[1], height));
    return band;
}

Region parse_region(std::string_view text, int width, int height) {
    auto fail = [&](const std::string& what) {
        throw Error(ExitStatus::Usage, "", fmt::format("--region '{}': {}", text, what));
    };
    const std::vector<long long> v = integers(text, ',');
    if (v.size() != 4) fail("expected X,Y,W,H, e.g. 0,0,256,256");
    if (v[2] < 1 || v[3] < 1) fail("the region is empty (W and H must be at least 1)");
    if (v[0] < 0 || v[1] < 0 || v[0] + v[2] > width || v[1] + v[3] > height)
        fail(fmt::format("lies outside the {}x{} image", width, height));
    return {int(v[0]), int(v[1]), int(v[2]), int(v[3])};
}

ImageRows region_rows(const ImageRows& rows, Region region) {
    assert(region.x >= 0 && region.y >= 0 && region.x_end() <= rows.width && region.y_end() <= rows.height);
    ImageRows out{region.width, region.height, rows.channels, {}};
    out.rows = [rows, region](size_t first, size_t count, float* scratch) -> const float* {
        const size_t c = size_t(rows.channels), full = rows.row_values(), part = size_t(region.width) * c;
        // The source's whole rows, then the region's columns of each.
        std::vector<float> whole_rows(count * full);
        const float* source = rows.rows(size_t(region.y) + first, count, whole_rows.data());
        for (size_t k = 0; k < count; ++k)
            std::memcpy(scratch + k * part, source + k * full + size_t(region.x) * c, part * sizeof(float));
        return scratch;
    };
    return out;
}

}  // namespace meshtex::tiles
