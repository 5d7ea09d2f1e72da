// meshtex-bake: a solid (3D procedural) texture baked into a mesh's UV
// atlas, anti-aliased over each texel's footprint, with seamless gutters;
// or, with --from, a detailed mesh's normals, heights, occlusion and
// textures baked into it by casting rays (bake_transfer.h).

#include <meshtex/bake.h>
#include <meshtex/cli.h>
#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/tiles.h>

#include "bake_transfer.h"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

using namespace meshtex;

// The options a tile's digest leaves out: file names (their bytes count),
// outputs and how the run talks (tiles::run_digest).
static const std::vector<std::string> kNotPixels{"MESH", "output", "report", "depfile", "depfile-target", "threads",
                                                 "quiet", "verbose", "progress", "png-level"};

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-bake",
                         "Bake a solid (3D procedural) texture, or a detailed mesh's maps, into a mesh's UV atlas.");
    CLI::App& app = program.app();
    std::vector<std::string> outputs;
    std::string input = "-", image_format, size = "1024", texture_text = "marble", ramp_text, preview;
    bake::BakeOptions options;
    texture::Space space = texture::Space::Object;
    int bits = 0;
    app.add_option("MESH", input, "Mesh with UVs (- for standard input)");
    uint32_t uv_set = 0;
    app.add_option("-o,--output", outputs,
                   "Baked image (- for standard output, with --image-format); with --from one per map, or a pattern "
                   "with {map}");
    app.add_option("--image-format", image_format, "Output format when it cannot come from the name: png, exr, tif");
    app.add_option("--size", size, "Output resolution W or WxH in texels")->capture_default_str();
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read);
    tools::TransferFlags transfer;
    std::vector<CLI::Option*> solid_only;
    solid_only.push_back(app.add_option("--texture", texture_text,
                   "Built-in (stripes, marble, wood, granite, checker-3d) or an expression, e.g. 'marble(p*3)'")
        ->capture_default_str());
    solid_only.push_back(app.add_option("--ramp", ramp_text,
                   "Colour output through a ramp: grey, marble, wood, granite, or stops POS:RRGGBB,... (sRGB)"));
    solid_only.push_back(cli::add_choice(app, "--space", space, texture::kSpaceNames,
                    "Texture coordinates: object or world (the positions as read), normalised (bounding box to unit cube)"));
    CLI::Option* samples_flag =
        app.add_option("--samples", options.samples, "N: a regular N x N grid of samples per texel, 1 to 16 (with --from: default 1)")
            ->capture_default_str();
    solid_only.push_back(app.add_option("--tolerance", options.tolerance,
                   "Pick the grid (1 to 16) from this target RMS error per texel instead of --samples")
        ->excludes(samples_flag));
    app.add_option("--padding", options.padding, "Gutter texels around every chart shaded with the texture itself")
        ->capture_default_str();
    solid_only.push_back(cli::add_choice(app, "--gutter", options.gutter, bake::kGutterNames,
                    "Past a UV seam: extend the triangle's plane, or fold onto the adjacent face"));
    int png_level = kDefaultPngLevel;
    cli::add_png_level(app, png_level);
    app.add_option("--bits", bits, "Output depth: 8 or 16 (png, tif), 16 = half or 32 = float (exr, tif)")
        ->check(CLI::IsMember({8, 16, 32}))
        ->default_str("8; exr: 16");
    solid_only.push_back(
        app.add_option("--also-render", preview, "Also write a meshtex-render preview (PNG) with the bake as albedo"));
    transfer.add(app);
    tiles::TileFlags tile;
    tile.add(app);
    for (CLI::Option* o : solid_only) o->excludes(transfer.from_flag);
    program.bind_parameters({{"pixel_type_for_bits(format)", "--image-format"},
                             {"pixel_type_for_bits(bits)", "--bits"},
                             {"bake::BakeOptions::{width,height}", "--size"},
                             {"bake::BakeOptions::samples", "--samples"},
                             {"bake::BakeOptions::tolerance", "--tolerance"},
                             {"bake::BakeOptions::padding", "--padding"},
                             {"bake::BakeOptions::region_{x,y,width,height}", "--region"},
                             {"texture::parse_ramp(text)", "--ramp"},
                             {"texture::SolidTexture(texture)", "--texture"},
                             {"texture::Space::Normalised", "--space normalised"},
                             {"bake::TransferOptions::{width,height}", "--size"},
                             {"bake::TransferOptions::samples", "--samples"},
                             {"bake::TransferOptions::padding", "--padding"},
                             {"bake::TransferOptions::max_distance", "--max-distance"},
                             {"bake::TransferOptions::ao_rays", "--ao-rays"},
                             {"bake::TransferOptions::ao_distance", "--ao-distance"}});

    return program.run(argc, argv, [&] {
        if (!transfer.from.empty() && tile.active())
            throw Error(ExitStatus::Usage, "", "--tile and --region are not supported with --from yet");
        if (!transfer.from.empty()) {
            transfer.options.samples = samples_flag->count() ? options.samples : 1;
            transfer.options.padding = options.padding;
            return tools::run_transfer(program, transfer, input, outputs, image_format, bits, png_level, size);
        }
        if (outputs.size() > 1)
            throw Error(ExitStatus::Usage, "", "--output: a solid bake writes one image (several -o need --from)");
        const std::string output = outputs.empty() ? "-" : outputs[0];
        const cli::ImageSize texels = cli::parse_size(size, cli::SizeSyntax::SideOrWidthByHeight);
        options.width = texels.width;
        options.height = texels.height;
        bake::check_bake_options(options);
        // Colour is sRGB in integer files and linear in float ones; a scalar is data.
        cli::ImageEncoding encoding =
            cli::image_encoding(output, image_format, bits,
                                ramp_text.empty() ? cli::ImageContent::Data : cli::ImageContent::Colour,
                                "a baked texture");
        encoding.write.png_level = png_level;
        const bool linear_file = !encoding.srgb;   // or data, which is never encoded
        const texture::Ramp ramp = ramp_text.empty() ? texture::Ramp{} : texture::parse_ramp(ramp_text);
        if (!preview.empty() && image_extension(preview) != "png")
            throw Error(ExitStatus::Usage, "", fmt::format("--also-render '{}': the preview is a .png", preview));
        // An expression error is a usage error: compile before reading the mesh.
        texture::check_solid_texture(texture_text);
        // A tile shades its region; the fill beyond the padding needs the
        // whole image, so it runs in meshtex-assemble (tiles.h).
        const std::optional<tiles::Region> region = tile.region(options.width, options.height);
        if (region && !preview.empty())
            throw Error(ExitStatus::Usage, "", "--also-render needs the whole bake: not with --tile or --region");
        if (region) {
            options.region_x = region->x, options.region_y = region->y;
            options.region_width = region->width, options.region_height = region->height;
        }
        options.fill = false;

        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
            cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Read, input);
        }
        const texture::SolidTexture texture(texture_text, ramp, space, bounding_box(mesh.positions));
        bake::BakeResult baked;
        {
            cli::Stage stage(program, "bake");
            cli::Progress progress(program, "bake");
            options.progress = progress.sink();
            baked = bake::bake_solid(mesh, texture, options, input);
            options.progress = nullptr;
        }
        if (baked.overlapping_texels > 0)
            program.warning(input, fmt::format("{} texels lie under overlapping UV triangles; the first triangle wins",
                                               baked.overlapping_texels));
        if (options.tolerance > 0 && baked.error_estimate > options.tolerance)
            program.warning(input, fmt::format("tolerance {} not met: {} x {} samples reach an estimated {:.3g}",
                                               options.tolerance, baked.samples, baked.samples, baked.error_estimate));
        {
            cli::Stage stage(program, "write");
            // The fill beyond the padding runs on the values the file stores
            // (encoded, rounded), as meshtex-assemble runs it on the tiles'.
            Image image = ramp.empty() || linear_file ? baked.image : imageops::encode_srgb(baked.image);
            tiles::round_to_stored(image, encoding.write.type);
            if (region) {
                tiles::TileInfo info = tiles::tile_info(program.name(), options.width, options.height, *region,
                                                        tiles::run_digest(program.app(), std::vector{input}, kNotPixels),
                                                        encoding.format, encoding.write);
                tiles::set_fill(info, "pull-push", baked.shaded);
                const ImageRows all = rows_of(image);   // outlives its region's view
                tiles::write_tile(program, output, tiles::region_rows(all, *region), encoding.format, encoding.write,
                                  info);
                tiles::report_tile(program.report(), info,
                                   {{"/bake/covered_texels", "sum"}, {"/bake/gutter_texels", "sum"},
                                    {"/bake/filled_texels", "sum"}, {"/bake/folded_samples", "sum"},
                                    {"/bake/evaluations", "sum"}});
            } else {
                imageops::pull_push(image, baked.shaded);
                program.write_image(output, image, encoding.format, encoding.write);
            }
            if (!preview.empty()) {
                // The preview's albedo is filled in linear floats, as it was
                // before the file's fill moved after rounding.
                Image linear = baked.image;
                imageops::pull_push(linear, baked.shaded);
                texture::MipMap albedo = texture::build_mipmap(linear);
                render::RenderOptions view;
                view.albedo = &albedo;
                const render::RenderResult shown = render::render(mesh, view, input);
                ImageWriteOptions png;
                png.color_space = "sRGB";
                png.png_level = png_level;
                program.write_image(preview, imageops::encode_srgb(shown.image), "png", png);
            }
        }
        auto& report = program.report();
        report.set("/bake/width", options.width);
        report.set("/bake/height", options.height);
        report.set("/bake/bits", encoding.bits);
        report.set("/bake/texture", texture::texture_expression(texture_text));
        report.set("/bake/channels", baked.image.channels);
        report.set("/bake/samples", baked.samples);
        report.set("/bake/error_estimate", baked.error_estimate);
        report.set("/bake/probe_texels", baked.probe_texels);
        report.set("/bake/covered_texels", baked.covered_texels);
        report.set("/bake/gutter_texels", baked.gutter_texels);
        report.set("/bake/filled_texels", baked.filled_texels);
        report.set("/bake/folded_samples", baked.folded_samples);
        report.set("/bake/overlapping_texels", baked.overlapping_texels);
        report.set("/bake/degenerate_uv_triangles", baked.degenerate_uv_triangles);
        report.set("/bake/evaluations", baked.evaluations);
        return 0;
    });
}
