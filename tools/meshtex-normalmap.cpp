// meshtex-normalmap: a normal map from a height map, in physical units:
// image-only, or over a mesh's UV layout in its MikkTSpace frames or object
// space.
#include <meshtex/cli.h>
#include <meshtex/normalmap.h>
#include <meshtex/tiles.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

using namespace meshtex;

// The options a tile's digest leaves out: file names (their bytes count),
// outputs and how the run talks (tiles::run_digest).
static const std::vector<std::string> kNotPixels{"HEIGHT", "output", "mesh", "write-tangents", "report", "depfile",
                                                 "depfile-target", "threads", "quiet", "verbose", "progress",
                                                 "png-level"};

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-normalmap",
                         "Bake a height map into a tangent-space normal map, with slopes in world units.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-", image_format, mesh_path, tangents_path;
    normalmap::ImageOptions options;
    normalmap::MeshOptions mesh_options;
    std::vector<double> size, texel_size;
    int bits = 0;
    bool y_down = false;
    uint32_t uv_set = 0;
    app.add_option("HEIGHT", input, "Height map, data in [0, 1] (- for standard input)");
    app.add_option("-o,--output", output, "Normal map (- for standard output, with --image-format)");
    app.add_option("--image-format", image_format, "Output format when it cannot come from the name: png, exr, tif");
    app.add_option("--channel", options.channel, "Image channel holding the height (0 = first)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--height-range", options.height_range, "World units a height of 1 stands for")
        ->capture_default_str();
    CLI::Option* size_flag = app.add_option("--extent", size, "World size W[,H] the whole texture covers")
                                 ->delimiter(',')
                                 ->expected(1, 2);
    CLI::Option* texel_flag = app.add_option("--texel-size", texel_size, "World size S[,T] of one texel (default 1)")
                                  ->delimiter(',')
                                  ->expected(1, 2)
                                  ->excludes(size_flag);
    app.add_option("--strength", options.strength, "Plain multiplier on the slopes")->capture_default_str();
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read)
        ->description("With --mesh: the UV set the map is baked over (tangents follow it)");
    cli::add_choice(app, "--filter", options.filter, normalmap::kFilterNames,
                    "Derivative: central4 (fourth order, most accurate), central, scharr, sobel, forward");
    cli::add_choice(app, "--wrap", options.wrap, normalmap::kWrapNames,
                    "Edges: repeat (tiling map) or clamp (one-sided stencils)");
    app.add_flag("--y-down", y_down, "DirectX orientation: green points down (OpenGL's up is the default)");
    CLI::Option* mesh_flag =
        app.add_option("--mesh", mesh_path, "Bake over this mesh's UV layout (its tangent frames or object space)")
            ->excludes(size_flag)
            ->excludes(texel_flag);
    cli::add_choice(app, "--space", mesh_options.space, normalmap::kSpaceNames,
                    "With --mesh: tangent (MikkTSpace frames) or object space")
        ->needs(mesh_flag);
    cli::add_choice(app, "--bitangent", mesh_options.bitangent, normalmap::kBitangentNames,
                    "With --mesh: rebuild the bitangent per pixel (Unreal, Blender) or per vertex (xNormal)")
        ->needs(mesh_flag);
    app.add_option("--padding", mesh_options.padding, "With --mesh: gutter texels filled around every UV island")
        ->capture_default_str()
        ->needs(mesh_flag);
    app.add_option("--write-tangents", tangents_path,
                   "With --mesh: write the triangulated mesh with the tangent frames baked against (glTF TANGENT)")
        ->needs(mesh_flag);
    app.add_option("--bits", bits, "Output depth: 8 or 16 (png, tif), 16 = half or 32 = float (exr, tif)")
        ->check(CLI::IsMember({8, 16, 32}))
        ->default_str("8; exr: 16");
    int png_level = kDefaultPngLevel;
    cli::add_png_level(app, png_level);
    tiles::TileFlags tile;
    tile.add(app);
    program.bind_parameters({{"pixel_type_for_bits(format)", "--image-format"},
                             {"pixel_type_for_bits(bits)", "--bits"},
                             {"normalmap::ImageOptions::bits", "--bits"},
                             {"normalmap::MeshOptions::padding", "--padding"}});

    // --size was world units here but texels or pixels elsewhere (meshtex(7)).
    program.add_deprecated_spelling({"--size", "--extent", nullptr, nullptr});
    return program.run(argc, argv, [&] {
        cli::ImageEncoding encoding =
            cli::image_encoding(output, image_format, bits, cli::ImageContent::Data, "a normal map");
        encoding.write.png_level = png_level;
        // Half is rounded by the writer; integer depths are rounded here.
        options.bits = encoding.write.type == PixelType::Half ? 32 : encoding.bits;
        options.y = y_down ? normalmap::YAxis::Down : normalmap::YAxis::Up;
        normalmap::check_image_options(options);
        mesh_options.image = options;
        normalmap::check_mesh_options(mesh_options);
        if (!tangents_path.empty()) program.output_format_for(tangents_path);
        if (!tangents_path.empty() && mesh_options.space == normalmap::Space::Object)
            throw Error(ExitStatus::Usage, "", "--write-tangents needs --space tangent: object space uses no tangents");

        Image height;
        Mesh mesh;
        ImageSourceFormat stored;
        {
            cli::Stage stage(program, "read");
            if (!mesh_path.empty()) {
                mesh = program.read_mesh(mesh_path);
                cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Read, mesh_path);
            }
            height = program.read_image(input, &stored);
            if (stored.bits <= 8 && !stored.floating)
                program.warning(input, "an 8-bit height map terraces the normals; use 16 bits or float");
        }
        if (!size.empty()) {
            options.texel_width = size[0] / height.width;
            options.texel_height = (size.size() > 1 ? size[1] : size[0]) / height.height;
        } else if (!texel_size.empty()) {
            options.texel_width = texel_size[0];
            options.texel_height = texel_size.size() > 1 ? texel_size[1] : texel_size[0];
        }
        // A tile: the map's region, computed alone (tiles.h).
        const std::optional<tiles::Region> region = tile.region(height.width, height.height);
        if (region && !mesh_path.empty()) {
            mesh_options.region_x = region->x, mesh_options.region_y = region->y;
            mesh_options.region_width = region->width, mesh_options.region_height = region->height;
        }
        // Image mode hands the encoder rows to compute as it asks for them
        // (a PNG never holds the float map whole), so its bake stage only
        // checks the heights and builds the stencils, and the write stage
        // holds the normals' cost.
        ImageRows rows, rows_view;
        Image map;
        normalmap::MeshBakeResult baked;
        {
            cli::Stage stage(program, "bake");
            cli::Progress progress(program, "normalmap");
            if (mesh_path.empty()) {
                rows = normalmap::normal_map_rows(height, options, input);
                // Rows asked of the whole map's rows: their stencils read the
                // height rows around them, which the whole height map holds.
                if (region) rows = tiles::region_rows(rows, *region);
            } else {
                mesh_options.image.progress = progress.sink();
                baked = normalmap::normal_map_from_height(height, mesh, mesh_options, input, mesh_path);
                mesh_options.image.progress = nullptr;
                map = std::move(baked.map);
                if (baked.overlapping_texels > 0)
                    program.warning(mesh_path, fmt::format("{} texels lie under overlapping UV triangles; the first "
                                                           "triangle wins",
                                                           baked.overlapping_texels));
                if (baked.degenerate_uv_triangles > 0)
                    program.warning(mesh_path, fmt::format("{} triangles have no UV area; their texels keep the "
                                                           "unperturbed normal",
                                                           baked.degenerate_uv_triangles));
            }
        }
        {
            cli::Stage stage(program, "write");
            if (mesh_path.empty()) rows_view = rows;
            else rows_view = rows_of(map);
            if (region) {
                const std::vector<std::string> inputs{input, mesh_path};
                const tiles::TileInfo info = tiles::tile_info(program.name(), height.width, height.height, *region,
                                                              tiles::run_digest(program.app(), inputs, kNotPixels),
                                                              encoding.format, encoding.write);
                tiles::write_tile(program, output, rows_view, encoding.format, encoding.write, info);
                tiles::report_tile(program.report(), info, {{"/normalmap/covered_texels", "sum"}});
            } else {
                program.write_image(output, rows_view, encoding.format, encoding.write);
            }
            if (!tangents_path.empty()) {
                cli::restore_uv_sets(baked.mesh, uv_set);
                program.write_mesh(tangents_path, baked.mesh, {});
            }
        }
        auto& report = program.report();
        if (!mesh_path.empty()) {
            report.set("/normalmap/space", normalmap::name(mesh_options.space));
            report.set("/normalmap/covered_texels", baked.covered_texels);
            report.set("/normalmap/overlapping_texels", baked.overlapping_texels);
            report.set("/normalmap/degenerate_uv_triangles", baked.degenerate_uv_triangles);
        }
        report.set("/normalmap/width", height.width);
        report.set("/normalmap/height", height.height);
        report.set("/normalmap/bits", encoding.bits);
        report.set("/normalmap/y", normalmap::name(options.y));
        if (mesh_path.empty()) {
            report.set("/normalmap/texel_width", options.texel_width);
            report.set("/normalmap/texel_height", options.texel_height);
        }
        return 0;
    });
}
