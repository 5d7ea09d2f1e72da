// Joining tiles: every tile checked against the first (same run, same
// image), the regions checked to cover the image exactly once, the pixels
// copied into place.
#include <meshtex/tiles.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

namespace meshtex::tiles {

namespace {

std::string rows_text(const Region& r) {
    return fmt::format("x {}-{}, rows {}-{}", r.x, r.x_end() - 1, r.y, r.y_end() - 1);
}

void check_same_run(const Tile& tile, const Tile& first) {
    const TileInfo &a = tile.info, &b = first.info;
    auto fail = [&](const std::string& what) {
        throw Error(ExitStatus::InvalidInput, tile.name, fmt::format("{} ({})", what, first.name));
    };
    if (a.program != b.program) fail(fmt::format("made by {}, not {} as the first tile", a.program, b.program));
    if (a.full_width != b.full_width || a.full_height != b.full_height)
        fail(fmt::format("a tile of a {}x{} image, not {}x{} as the first tile", a.full_width, a.full_height,
                         b.full_width, b.full_height));
    if (a.digest != b.digest)
        fail(fmt::format("digest {} differs from the first tile's {}: other inputs or settings", a.digest, b.digest));
    if (a.format != b.format || a.type != b.type || a.color_space != b.color_space || a.png_level != b.png_level ||
        a.attributes != b.attributes)
        fail("written with other output settings than the first tile");
    if (a.fill != b.fill)
        fail(fmt::format("fill '{}' differs from the first tile's '{}'", a.fill, b.fill));
}

// The first rectangle no tile covers, scanning rows from the top: the
// coverage of each row is an interval union of the tiles crossing it.
std::optional<Region> first_gap(std::span<const Tile> tiles, int width, int height) {
    std::vector<int> ys{0, height};
    for (const Tile& t : tiles) ys.push_back(t.info.region.y), ys.push_back(t.info.region.y_end());
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    for (size_t k = 0; k + 1 < ys.size(); ++k) {
        const int y0 = ys[k], y1 = ys[k + 1];   // no tile starts or ends inside: one interval set for all rows
        std::vector<std::pair<int, int>> spans;
        for (const Tile& t : tiles)
            if (t.info.region.y <= y0 && t.info.region.y_end() >= y1)
                spans.emplace_back(t.info.region.x, t.info.region.x_end());
        std::sort(spans.begin(), spans.end());
        int x = 0;
        for (const auto& [a, b] : spans) {
            if (a > x) return Region{x, y0, a - x, y1 - y0};
            x = std::max(x, b);
        }
        if (x < width) return Region{x, y0, width - x, y1 - y0};
    }
    return std::nullopt;
}

}  // namespace

Image assemble(std::span<const Tile> tiles) {
    if (tiles.empty()) throw Error(ExitStatus::Usage, "", "no tiles to assemble");
    const Tile& first = tiles[0];
    for (const Tile& t : tiles) {
        check_same_run(t, first);
        const Region& r = t.info.region;
        if (t.image.width != r.width || t.image.height != r.height)
            throw Error(ExitStatus::InvalidInput, t.name,
                        fmt::format("the image is {}x{}, but its region {} is {}x{}", t.image.width, t.image.height,
                                    rows_text(r), r.width, r.height));
        if (t.image.channels != first.image.channels)
            throw Error(ExitStatus::InvalidInput, t.name,
                        fmt::format("{} channels, not {} as {}", t.image.channels, first.image.channels, first.name));
    }
    for (size_t i = 0; i < tiles.size(); ++i)
        for (size_t j = 0; j < i; ++j) {
            const Region &a = tiles[i].info.region, &b = tiles[j].info.region;
            const Region both{std::max(a.x, b.x), std::max(a.y, b.y), 0, 0};
            const int x1 = std::min(a.x_end(), b.x_end()), y1 = std::min(a.y_end(), b.y_end());
            if (x1 > both.x && y1 > both.y)
                throw Error(ExitStatus::InvalidInput, tiles[i].name,
                            fmt::format("overlaps {} at {}", tiles[j].name,
                                        rows_text({both.x, both.y, x1 - both.x, y1 - both.y})));
        }
    const int w = first.info.full_width, h = first.info.full_height, c = first.image.channels;
    if (const std::optional<Region> gap = first_gap(tiles, w, h))
        throw Error(ExitStatus::InvalidInput, "",
                    fmt::format("the tiles leave {} of the {}x{} image uncovered (a tile is missing)",
                                rows_text(*gap), w, h));
    Image out(w, h, c, Image::Unfilled{});   // every pixel is some tile's, checked above
    for (const Tile& t : tiles) {
        const Region& r = t.info.region;
        const size_t part = size_t(r.width) * size_t(c);
        for (int y = 0; y < r.height; ++y)
            std::memcpy(&out.pixels[(size_t(r.y + y) * size_t(w) + size_t(r.x)) * size_t(c)],
                        &t.image.pixels[size_t(y) * part], part * sizeof(float));
    }
    return out;
}

}  // namespace meshtex::tiles
