// Fills that need the whole image (meshtex-bake's pull-push beyond the
// padding): a tile records which of its texels it computed, meshtex-assemble
// joins those flags and fills the rest over the joined image, and the whole
// run fills the same values, rounded to what the file stores, so both write
// the same bytes.
#include <meshtex/tiles.h>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace meshtex::tiles {

void set_fill(TileInfo& info, std::string fill, const std::vector<uint8_t>& shaded) {
    const Region& r = info.region;
    info.fill = std::move(fill);
    info.shaded.resize(r.area());
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            info.shaded[size_t(y) * size_t(r.width) + size_t(x)] =
                shaded[size_t(r.y + y) * size_t(info.full_width) + size_t(r.x + x)];
}

std::vector<uint8_t> shaded_flags(std::span<const Tile> tiles) {
    const TileInfo& first = tiles[0].info;
    std::vector<uint8_t> flags(size_t(first.full_width) * size_t(first.full_height), 0);
    for (const Tile& t : tiles) {
        const Region& r = t.info.region;
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x)
                flags[size_t(r.y + y) * size_t(first.full_width) + size_t(r.x + x)] =
                    t.info.shaded[size_t(y) * size_t(r.width) + size_t(x)];
    }
    return flags;
}

// The writers' rounding is repeated here rather than asked of them (a write
// and a read of the whole image would cost an encode): PNG and TIFF clamp to
// [0, 1] and round to nearest (png_write.cpp), the readers return k / scale
// in double rounded to float (png_read.cpp); OpenEXR's half is IEEE
// binary16, which _Float16 rounds to nearest even, as Imath does.
void round_to_stored(Image& image, PixelType type) {
    if (type == PixelType::Float) return;
    const double scale = type == PixelType::UInt8 ? 255.0 : 65535.0;
    parallel_for(image.pixels.size(), 1 << 16, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            float& v = image.pixels[i];
            if (type == PixelType::Half) {
                v = float(_Float16(v));
            } else {
                const float c = v >= 0.0f ? std::min(v, 1.0f) : 0.0f;   // NaN compares false
                v = float(double(int32_t(double(c) * scale + 0.5)) / scale);
            }
        }
    });
}

std::string encode_runs(std::span<const uint8_t> flags, int width, int height) {
    std::string text;
    for (int y = 0; y < height; ++y) {
        if (y > 0) text += ';';
        const uint8_t* row = flags.data() + size_t(y) * size_t(width);
        uint8_t state = 0;
        int run = 0;
        for (int x = 0; x < width; ++x) {
            if ((row[x] != 0) != (state != 0)) {
                text += fmt::format("{},", run);
                state = !state, run = 0;
            }
            ++run;
        }
        text += fmt::format("{}", run);
    }
    return text;
}

std::vector<uint8_t> decode_runs(std::string_view text, int width, int height, const std::string& name) {
    auto fail = [&](const std::string& what) {
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("tile attribute {}shaded does not parse: {}", kTileKeyPrefix, what));
    };
    std::vector<uint8_t> flags(size_t(width) * size_t(height), 0);
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int y = 0; y < height; ++y) {
        if (y > 0 && (p == end || *p++ != ';')) fail(fmt::format("{} rows, not {}", y, height));
        int x = 0;
        uint8_t state = 0;
        for (;;) {
            int run = 0;
            auto [next, ec] = std::from_chars(p, end, run);
            if (ec != std::errc() || run < 0 || run > width - x) fail(fmt::format("row {}: runs past its width", y));
            std::fill_n(flags.begin() + ptrdiff_t(size_t(y) * size_t(width) + size_t(x)), run, state);
            x += run, p = next, state = !state;
            if (p == end || *p != ',') break;
            ++p;
        }
        if (x != width) fail(fmt::format("row {}: runs add up to {}, not {}", y, x, width));
    }
    if (p != end) fail(fmt::format("more than {} rows", height));
    return flags;
}

}  // namespace meshtex::tiles
