// meshtex-assemble: the tiles of one image, written by meshtex-bake,
// meshtex-normalmap or meshtex-render with --tile or --region, joined into
// the image a single run writes, byte for byte; and their reports merged.
#include <meshtex/cli.h>
#include <meshtex/image_attributes.h>
#include <meshtex/imageops.h>
#include <meshtex/io.h>
#include <meshtex/tiles.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

using namespace meshtex;

int main(int argc, char** argv) {
    cli::Program program("meshtex-assemble",
                         "Join the tiles of one image (--tile, --region) into the image a single run writes.");
    CLI::App& app = program.app();
    std::vector<std::string> tile_paths, tile_reports;
    std::string output = "-";
    app.add_option("TILE", tile_paths, "Tile images, in any order")->required();
    app.add_option("-o,--output", output, "The whole image (- for standard output); its format is the tiles'");
    app.add_option("--tile-report", tile_reports,
                   "A tile's --report, once per tile: --report then holds their merged report under /merged");

    return program.run(argc, argv, [&] {
        if (!tile_reports.empty() && tile_reports.size() != tile_paths.size())
            throw Error(ExitStatus::Usage, "",
                        fmt::format("--tile-report: {} reports for {} tiles (give one per tile)", tile_reports.size(),
                                    tile_paths.size()));
        std::vector<tiles::Tile> parts;
        {
            cli::Stage stage(program, "read");
            for (const std::string& path : tile_paths) {
                const std::string bytes = program.read_file(path);
                tiles::Tile tile{path, tiles::parse_tile_info(read_image_attributes(bytes), path), {}};
                tile.image = read_image(bytes, path);
                parts.push_back(std::move(tile));
            }
        }
        const tiles::TileInfo& info = parts[0].info;
        const std::string extension = output == "-" ? "" : image_extension(output);
        if (!extension.empty() && extension != info.format)
            throw Error(ExitStatus::Usage, output,
                        fmt::format("the tiles are {} images: name a .{} output (or convert the result)", info.format,
                                    info.format));
        Image whole;
        {
            cli::Stage stage(program, "assemble");
            whole = tiles::assemble(parts);
            // The fill the tiles left (meshtex-bake's pull-push beyond the
            // padding), over the joined values as the whole run fills its own.
            if (info.fill == "pull-push") imageops::pull_push(whole, tiles::shaded_flags(parts));
        }
        {
            cli::Stage stage(program, "write");
            ImageWriteOptions write;
            write.type = info.type;
            write.color_space = info.color_space;
            write.png_level = info.png_level;
            write.attributes = info.attributes;
            program.write_image(output, whole, info.format, write);
        }
        auto& report = program.report();
        report.set("/assemble/tiles", parts.size());
        report.set("/assemble/program", info.program);
        report.set("/assemble/width", info.full_width);
        report.set("/assemble/height", info.full_height);
        report.set("/assemble/digest", info.digest);
        if (!tile_reports.empty()) {
            std::vector<std::string> texts;
            for (const std::string& path : tile_reports) texts.push_back(program.read_file(path));
            tiles::merge_reports(texts, tile_reports, report, "/merged");
        }
        return 0;
    });
}
