// What a tile records about itself and the image it belongs to, as text
// attributes (meshtex:tile:*), and the digest that ties tiles of one run.
#include <meshtex/tiles.h>

#include <fmt/format.h>

#include <charconv>
#include <map>

namespace meshtex::tiles {

namespace {

constexpr std::pair<PixelType, std::string_view> kTypeNames[] = {
    {PixelType::UInt8, "uint8"}, {PixelType::UInt16, "uint16"}, {PixelType::Half, "half"}, {PixelType::Float, "float"}};

std::string key(std::string_view field) { return std::string(kTileKeyPrefix) + std::string(field); }

int to_int(const std::string& text, bool& ok) {
    int v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    ok = ok && !text.empty() && ec == std::errc() && ptr == text.data() + text.size();
    return v;
}

}  // namespace

std::string digest(std::span<const std::string> parts) {
    uint64_t h = 0xcbf29ce484222325ull;   // FNV-1a offset basis and prime (Fowler, Noll, Vo)
    auto mix = [&](std::string_view bytes) {
        for (char c : bytes) h = (h ^ uint8_t(c)) * 0x100000001b3ull;
    };
    for (const std::string& part : parts) {
        mix(fmt::format("{}:", part.size()));
        mix(part);
    }
    return fmt::format("{:016x}", h);
}

TileInfo tile_info(const std::string& program, int full_width, int full_height, Region region, std::string digest,
                   const std::string& format, const ImageWriteOptions& whole) {
    TileInfo info;
    info.program = program;
    info.full_width = full_width;
    info.full_height = full_height;
    info.region = region;
    info.digest = std::move(digest);
    info.format = format;
    info.type = whole.type;
    info.color_space = whole.color_space;
    info.png_level = whole.png_level;
    info.attributes = whole.attributes;
    return info;
}

ImageWriteOptions tile_write_options(const TileInfo& info, ImageWriteOptions whole) {
    const Region& r = info.region;
    auto add = [&](std::string_view field, std::string value) { whole.attributes.emplace_back(key(field), std::move(value)); };
    add("program", info.program);
    add("full_size", fmt::format("{}x{}", info.full_width, info.full_height));
    add("region", fmt::format("{},{},{},{}", r.x, r.y, r.width, r.height));
    add("digest", info.digest);
    add("format", info.format);
    for (const auto& [type, name] : kTypeNames)
        if (type == info.type) add("pixel_type", std::string(name));
    add("color_space", info.color_space);
    add("png_level", fmt::format("{}", info.png_level));
    if (!info.fill.empty()) {
        add("fill", info.fill);
        add("shaded", encode_runs(info.shaded, r.width, r.height));
    }
    return whole;
}

TileInfo parse_tile_info(const std::vector<std::pair<std::string, std::string>>& attributes, const std::string& name) {
    std::map<std::string, std::string> fields;
    TileInfo info;
    for (const auto& [k, v] : attributes) {
        if (k.compare(0, kTileKeyPrefix.size(), kTileKeyPrefix) == 0)
            fields[k.substr(kTileKeyPrefix.size())] = v;
        else
            info.attributes.emplace_back(k, v);
    }
    for (const char* field : {"program", "full_size", "region", "digest", "format", "pixel_type", "png_level"})
        if (!fields.count(field))
            throw Error(ExitStatus::InvalidInput, name,
                        fmt::format("not a meshtex tile: no {} attribute (write tiles with --tile or --region)",
                                    key(field)));
    auto bad = [&](const char* field) {
        throw Error(ExitStatus::InvalidInput, name, fmt::format("tile attribute {} '{}' does not parse", key(field),
                                                                fields[field]));
    };
    info.program = fields["program"];
    info.digest = fields["digest"];
    info.format = fields["format"];
    info.color_space = fields["color_space"];
    bool ok = true;
    const std::string& size = fields["full_size"];
    const size_t cross = size.find('x');
    info.full_width = to_int(size.substr(0, cross), ok);
    info.full_height = cross == std::string::npos ? 0 : to_int(size.substr(cross + 1), ok);
    if (!ok || cross == std::string::npos || info.full_width < 1 || info.full_height < 1) bad("full_size");
    try {
        info.region = parse_region(fields["region"], info.full_width, info.full_height);
    } catch (const Error&) {
        bad("region");
    }
    bool typed = false;
    for (const auto& [type, type_name] : kTypeNames)
        if (fields["pixel_type"] == type_name) info.type = type, typed = true;
    if (!typed) bad("pixel_type");
    info.png_level = to_int(fields["png_level"], ok);
    if (!ok) bad("png_level");
    info.fill = fields["fill"];
    if (!info.fill.empty() && info.fill != "pull-push") bad("fill");
    if (!info.fill.empty())
        info.shaded = decode_runs(fields["shaded"], info.region.width, info.region.height, name);
    return info;
}

}  // namespace meshtex::tiles
