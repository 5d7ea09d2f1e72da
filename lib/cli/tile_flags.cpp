// --tile and --region on a program, the digest of its run, and the tile's
// output and report.
#include <meshtex/tiles.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace meshtex::tiles {

void TileFlags::add(CLI::App& app) {
    tile_flag = app.add_option("--tile", tile,
                               "INDEX/COUNT: compute only band INDEX (0-based) of COUNT full-width bands, for "
                               "meshtex-assemble");
    region_flag = app.add_option("--region", region_text,
                                 "X,Y,W,H: compute only this rectangle of the image, for meshtex-assemble")
                      ->excludes(tile_flag);
    tile_flag->excludes(region_flag);
}

bool TileFlags::active() const { return tile_flag->count() > 0 || region_flag->count() > 0; }

std::optional<Region> TileFlags::region(int width, int height) const {
    if (tile_flag->count()) return parse_tile(tile, width, height);
    if (region_flag->count()) return parse_region(region_text, width, height);
    return std::nullopt;
}

std::string run_digest(const CLI::App& app, std::span<const std::string> input_paths,
                       std::span<const std::string> ignored) {
    std::vector<std::string> parts;
    for (const std::string& path : input_paths) {
        if (path.empty()) continue;
        if (path == "-")
            throw Error(ExitStatus::Usage, "",
                        "--tile and --region need named input files: the tiles' digest reads them again");
        std::ifstream in(path, std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        if (!in) throw Error(ExitStatus::InvalidInput, path, "cannot be read again for the tile digest");
        parts.push_back(bytes.str());
    }
    // One "name=value" line per option, defaults included; the paths
    // themselves are left out with the outputs (a tile may name its inputs
    // differently; their bytes are what counts).
    std::istringstream config(app.config_to_str(true, false));
    for (std::string line; std::getline(config, line);) {
        const std::string name = line.substr(0, line.find('='));
        const bool skip = name == "tile" || name == "region" ||
                          std::find(ignored.begin(), ignored.end(), name) != ignored.end();
        if (!skip) parts.push_back(line);
    }
    return digest(parts);
}

void write_tile(cli::Program& program, const std::string& path, const ImageRows& rows, const std::string& format,
                const ImageWriteOptions& whole, const TileInfo& info) {
    // The formats whose writers keep free-form text (io.h, ImageWriteOptions::attributes).
    if (format != "png" && format != "exr")
        throw Error(ExitStatus::Unsupported, path,
                    fmt::format("a tile is a PNG or OpenEXR file: {} cannot hold the tile's metadata", format));
    program.write_image(path, rows, format, tile_write_options(info, whole));
}

void report_tile(cli::JsonObject& report, const TileInfo& info,
                 std::initializer_list<std::pair<std::string_view, std::string_view>> rules) {
    const Region& r = info.region;
    report.set("/tile/x", r.x);
    report.set("/tile/y", r.y);
    report.set("/tile/width", r.width);
    report.set("/tile/height", r.height);
    report.set("/tile/full_width", info.full_width);
    report.set("/tile/full_height", info.full_height);
    report.set("/tile/texels", r.area());
    report.set("/tile/digest", info.digest);
    for (const auto& [pointer, rule] : rules) {
        // A JSON pointer inside a key: "/" and "~" escaped (RFC 6901).
        std::string escaped;
        for (char c : pointer) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
        report.set("/tile/merge/" + escaped, std::string(rule));
    }
}

}  // namespace meshtex::tiles
