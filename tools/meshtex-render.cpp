// meshtex-render: a preview image of a mesh, framed automatically, shaded
// with its albedo texture, or one of the debug views.
#include <meshtex/cli.h>
#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/solid.h>
#include <meshtex/texture.h>
#include <meshtex/tiles.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <charconv>
#include <memory>

using namespace meshtex;

namespace {

// The environment named by `path`, or the procedural sky for "". 8-bit
// images are sRGB colour; float images linear.
std::unique_ptr<texture::Environment> read_environment(cli::Program& program, const std::string& path) {
    if (path.empty()) return std::make_unique<texture::StudioEnvironment>();
    ImageSourceFormat stored;
    Image image = program.read_image(path, &stored);
    return texture::environment_from_image(image, {.srgb = !stored.floating}, path);
}

// "R,G,B" (sRGB 0-255) to linear RGB, or "environment"; else Error(Usage).
void parse_background(const std::string& text, render::RenderOptions& options) {
    if (text == "environment") {
        options.environment_background = true;
        return;
    }
    int rgb[3];
    std::string_view rest = text;
    for (int k = 0; k < 3; ++k) {
        const size_t comma = k < 2 ? rest.find(',') : rest.size();
        const std::string_view part = rest.substr(0, comma);
        auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), rgb[k]);
        if (comma == std::string_view::npos || part.empty() || ec != std::errc() || end != part.data() + part.size() ||
            rgb[k] < 0 || rgb[k] > 255)
            throw Error(ExitStatus::Usage, "",
                        fmt::format("--background '{}': expected R,G,B of 0 to 255, or environment", text));
        rest = k < 2 ? rest.substr(comma + 1) : std::string_view{};
    }
    options.background = {imageops::srgb_to_linear(rgb[0] / 255.0f), imageops::srgb_to_linear(rgb[1] / 255.0f),
                          imageops::srgb_to_linear(rgb[2] / 255.0f)};
}

// An sRGB colour map of 1 to 4 channels (albedo, specular), mipmapped in linear light.
texture::MipMap read_colour_map(cli::Program& program, const std::string& path, const char* what) {
    Image image = program.read_image(path);
    if (image.empty()) throw Error(ExitStatus::InvalidInput, path, fmt::format("the {} image is empty", what));
    if (image.channels > 4)
        throw Error(ExitStatus::Unsupported, path, fmt::format("{} channels: the {} needs 1 to 4", image.channels, what));
    cli::Stage mip(program, "mipmap");
    return texture::build_mipmap(image, {.srgb = true});
}

// A tangent-space normal map (data) of 3 or 4 channels.
texture::MipMap read_normal_map(cli::Program& program, const std::string& path) {
    Image image = program.read_image(path);
    if (image.channels < 3 || image.channels > 4)
        throw Error(ExitStatus::InvalidInput, path, fmt::format("{} channels: a normal map has 3 (or 4)", image.channels));
    cli::Stage mip(program, "mipmap");
    return texture::build_mipmap(image);
}

// A data map (bump, shininess): no colour decoding.
texture::MipMap read_data_map(cli::Program& program, const std::string& path, const char* what) {
    Image image = program.read_image(path);
    if (image.empty()) throw Error(ExitStatus::InvalidInput, path, fmt::format("the {} is empty", what));
    cli::Stage mip(program, "mipmap");
    return texture::build_mipmap(image);
}

constexpr NamedValue<render::Framing::Fit> kFitNames[] = {
    {"bounds", render::Framing::Fit::ProjectedBounds},
    {"sphere", render::Framing::Fit::BoundingSphere},
};

// The flags, and the options they set directly.
struct Flags {
    std::string input = "-", output = "-", image_format, albedo_path, normal_map_path, bump_path, environment_path;
    int png_level = kDefaultPngLevel;
    std::string specular_path, shininess_path;
    std::string size = "512x512", background = "128,128,128";
    render::ContactSheetOptions sheet;
    render::RenderOptions options;
    std::vector<double> view{options.framing.azimuth, options.framing.elevation};
    int checker = 0;
    // Per side of the pixel's grid (RenderOptions::samples is its square): 2 by
    // default, smooth silhouettes for a preview at a sixth to a half more time.
    int samples = 2;
    bool normals = false;
    texture::Wrap wrap = texture::Wrap::Repeat;
    std::string solid_text, solid_ramp;
    texture::Space solid_space = texture::Space::Object;
    CLI::Option *checker_flag = nullptr, *views_flag = nullptr, *reflect_flag = nullptr, *refract_flag = nullptr;
    CLI::Option *environment_flag = nullptr, *view_flag = nullptr, *ground_flag = nullptr;
    bool ground = true;
    uint32_t uv_set = 0;
    tiles::TileFlags tile;

    void add_to(CLI::App& app);
    // The flags that are not options yet, into `options`; Error(Usage) for
    // any bad flag or combination.
    void apply();
    bool contact_sheet() const { return views_flag->count() > 0; }
    bool uses_environment() const {
        return options.environment_surface != render::EnvironmentSurface::None || options.environment_background;
    }
};

void Flags::add_to(CLI::App& app) {
    app.add_option("MESH", input, "Mesh to render (- for standard input)");
    app.add_option("-o,--output", output, "Image (- for standard output, with --image-format)");
    app.add_option("--image-format", image_format, "Output format when it cannot come from the name: png, exr, tif ...");
    cli::add_png_level(app, png_level);
    view_flag = app.add_option("--view", view,
                               "Camera direction AZIMUTH,ELEVATION in degrees (azimuth 0 on +z, 90 on +x); "
                               "default 30,20 from the mesh's detected front")
                    ->delimiter(',')
                    ->expected(2);
    cli::add_choice(app, "--frame", options.framing.fit, kFitNames,
                    "What fills the image: bounds (the projected mesh) or sphere (the bounding box's sphere: the "
                    "same camera for meshes of one box)");
    app.add_option("--fov", options.framing.fov_y, "Vertical field of view, degrees")->capture_default_str();
    app.add_option("--distance", options.framing.distance, "Camera distance, a multiple of the fitting distance")
        ->capture_default_str();
    app.add_option("--size", size, "Image size WxH (or N for N x N) in pixels")->capture_default_str();
    app.add_option("--background", background,
                   "Background colour R,G,B (sRGB, 0-255), or environment: the environment seen through each pixel")
        ->capture_default_str();
    CLI::Option* albedo_flag = app.add_option("--albedo", albedo_path, "Albedo texture (sRGB colour) through the UVs");
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read);
    cli::add_choice(app, "--sampler", options.sampler.filter, texture::kMipFilterNames,
                    "Albedo filter: nearest, bilinear (level 0), trilinear (mipmapped) or anisotropic (16 probes)");
    cli::add_choice(app, "--wrap", wrap, texture::kWrapNames, "Albedo outside [0, 1]: repeat, clamp or mirror");
    checker_flag = app.add_flag("--uv-checker{8}", checker,
                                "Debug view: a checkerboard of 8 squares per UV unit, shaded (--uv-checker=N: N squares)")
                       ->excludes(albedo_flag);
    app.add_flag("--normals", normals, "Debug view: shading normals as colours, n * 0.5 + 0.5, unlit")
        ->excludes(albedo_flag)
        ->excludes(checker_flag);
    CLI::Option* normal_flag =
        app.add_option("--normal-map", normal_map_path, "Tangent-space normal map (data) through the UVs");
    app.add_flag("--y-down", options.normal_map_y_down, "Normal map in DirectX orientation: green points down")
        ->needs(normal_flag);
    CLI::Option* bump_flag = app.add_option("--bump", bump_path, "Bump map: height in [0, 1] (data) through the UVs")
                                 ->excludes(normal_flag);
    app.add_option("--bump-scale", options.bump_scale, "World units a bump height of 1 stands for")
        ->capture_default_str()
        ->needs(bump_flag);
    app.add_option("--specular", specular_path, "Specular colour map (sRGB colour) through the UVs");
    app.add_option("--shininess", shininess_path, "Shininess map (data): channel 0 t in [0, 1] is the exponent 2 * 512^t");
    CLI::Option* shadows_flag = app.add_flag("--shadows", options.shadows, "Shadows of the light from a shadow map");
    app.add_option("--shadow-size", options.shadow_size, "Shadow map texels per side, 16-8192")
        ->capture_default_str()
        ->needs(shadows_flag);
    ground_flag = app.add_flag("--ground,!--no-ground", ground,
                               "A shadow-catching ground under the mesh (default with --shadows; --ground alone "
                               "turns shadows on)");
    reflect_flag =
        app.add_option("--reflect", options.reflectance,
                       "Reflect the environment with Fresnel reflectance F0 at normal incidence, 0-1 (1: a mirror)");
    refract_flag =
        app.add_option("--refract", options.ior,
                       "Clear dielectric of this index of refraction, 0.1-10: Fresnel blend of reflected and refracted "
                       "environment")
            ->excludes(reflect_flag);
    environment_flag = app.add_option(
        "--environment", environment_path,
        "Environment for --reflect, --refract, --background environment: latitude-longitude (2:1) or cube cross "
        "(4:3, 3:4) image; default a studio (sky, light boxes, floor)");
    CLI::Option* solid_flag =
        app.add_option("--solid", solid_text, "Albedo: a solid texture (as meshtex-bake --texture) evaluated per pixel")
            ->excludes(albedo_flag);
    app.add_option("--solid-ramp", solid_ramp, "With --solid: its colour ramp (as meshtex-bake --ramp)")->needs(solid_flag);
    cli::add_choice(app, "--solid-space", solid_space, texture::kSpaceNames,
                    "With --solid: its coordinates (as meshtex-bake --space)")
        ->needs(solid_flag);
    app.add_flag("--wireframe", options.wireframe, "Overlay the polygons' edges as 1 px lines");
    app.add_flag("--show-seams", options.show_seams, "Overlay the UV seams as magenta 1 px lines");
    views_flag =
        app.add_option("--views", sheet.views, "A contact sheet of N views, azimuths 360/N apart, 1-64")
            ->default_str("1");
    app.add_option("--gutter", sheet.gutter, "Pixels between the contact sheet's cells, 0-256")
        ->capture_default_str()
        ->needs(views_flag);
    app.add_option("--samples", samples, "N: an N x N grid of samples per pixel (1, 2 or 4), averaged in linear light")
        ->capture_default_str();
    tile.add(app);
}

void Flags::apply() {
    const cli::ImageSize pixels = cli::parse_size(size, cli::SizeSyntax::SideOrWidthByHeight);
    if (samples != 1 && samples != 2 && samples != 4)
        throw Error(ExitStatus::Usage, "", fmt::format("--samples {}: 1, 2 or 4 (an N x N grid per pixel)", samples));
    options.samples = samples * samples;
    options.width = pixels.width;
    options.height = pixels.height;
    options.framing.azimuth = view[0];
    options.framing.elevation = view[1];
    // --ground brings shadows with it; --shadows brings the ground unless --no-ground.
    if (ground_flag->count() > 0 && ground) options.shadows = true;
    options.ground = options.shadows && ground;
    // Without --view the default 30,20 is a three-quarter view of the mesh's front.
    options.framing.front = view_flag->count() > 0 ? render::FrontAxis::PlusZ : render::FrontAxis::Detected;
    parse_background(background, options);
    options.environment_surface = reflect_flag->count() > 0   ? render::EnvironmentSurface::Reflect
                                  : refract_flag->count() > 0 ? render::EnvironmentSurface::Refract
                                                              : render::EnvironmentSurface::None;
    if (environment_flag->count() > 0 && !uses_environment())
        throw Error(ExitStatus::Usage, "",
                    "--environment needs --reflect, --refract or --background environment to use it");
    options.sampler.wrap_u = options.sampler.wrap_v = wrap;
    if (checker_flag->count() > 0) {
        options.view = render::PreviewView::UvChecker;
        options.checker_squares = checker;
    }
    if (normals) options.view = render::PreviewView::Normals;
    if (tile.active() && contact_sheet())
        throw Error(ExitStatus::Usage, "", "--tile and --region render one view: not with --views");
    if (const std::optional<tiles::Region> r = tile.region(options.width, options.height)) {
        options.region_x = r->x, options.region_y = r->y;
        options.region_width = r->width, options.region_height = r->height;
    }
    if (contact_sheet())
        render::check_contact_sheet(options, sheet);
    else
        render::check_render_options(options);
}

// The inputs the options point into, so they outlive the render.
struct Inputs {
    Mesh mesh;
    std::unique_ptr<texture::SolidTexture> solid;
    texture::MipMap albedo, normal_map, bump, specular, shininess;
    std::unique_ptr<texture::Environment> environment;
};

// Reads the mesh and every map the flags name into `in`, and points
// `options` at them.
void read_inputs(cli::Program& program, const Flags& flags, const texture::Ramp& ramp, Inputs& in,
                 render::RenderOptions& options) {
    in.mesh = program.read_mesh(flags.input);
    cli::select_uv_set(in.mesh, flags.uv_set, cli::UvSetUse::Read, flags.input);
    if (!flags.solid_text.empty()) {
        in.solid = std::make_unique<texture::SolidTexture>(flags.solid_text, ramp, flags.solid_space,
                                                           bounding_box(in.mesh.positions));
        options.solid = in.solid.get();
    }
    if (!flags.albedo_path.empty()) {
        in.albedo = read_colour_map(program, flags.albedo_path, "albedo");
        options.albedo = &in.albedo;
    }
    if (!flags.specular_path.empty()) {
        in.specular = read_colour_map(program, flags.specular_path, "specular map");
        options.specular_map = &in.specular;
    }
    if (!flags.shininess_path.empty()) {
        in.shininess = read_data_map(program, flags.shininess_path, "shininess map");
        options.shininess_map = &in.shininess;
    }
    if (!flags.normal_map_path.empty()) {
        in.normal_map = read_normal_map(program, flags.normal_map_path);
        options.normal_map = &in.normal_map;
    }
    if (!flags.bump_path.empty()) {
        in.bump = read_data_map(program, flags.bump_path, "bump map");
        options.bump = &in.bump;
    }
    if (flags.uses_environment()) in.environment = read_environment(program, flags.environment_path);
    options.environment = in.environment.get();
}

void report_render(cli::JsonObject& report, const render::RenderResult& result, int width, int height, int views,
                   int samples) {
    report.set("/render/width", width);
    report.set("/render/height", height);
    report.set("/render/views", views);
    report.set("/render/samples", samples);
    report.set("/render/triangles", result.triangles);
    report.set("/render/fragments", result.stats.fragments);
    report.set("/render/clipped", result.stats.clipped);
    report.set("/render/culled_degenerate", result.stats.culled_degenerate);
    report.set("/render/camera/eye", std::vector<double>{result.camera.eye.x, result.camera.eye.y,
                                                         result.camera.eye.z});
    report.set("/render/camera/near", result.camera.near);
}

// What a tile of this run records: the frame, its region, the digest of the
// inputs and of every flag but the outputs' names and the run's verbosity.
tiles::TileInfo tile_info(cli::Program& program, const Flags& flags, const cli::ImageEncoding& encoding) {
    const render::RenderOptions& o = flags.options;
    const std::vector<std::string> inputs{flags.input,         flags.albedo_path,   flags.normal_map_path,
                                          flags.bump_path,     flags.specular_path, flags.shininess_path,
                                          flags.environment_path};
    const std::vector<std::string> ignored{"MESH",      "output",    "albedo",      "normal-map", "bump",
                                           "specular",  "shininess", "environment", "report",     "depfile",
                                           "depfile-target", "threads", "quiet", "verbose", "progress", "png-level"};
    return tiles::tile_info(program.name(), o.width, o.height, {o.region_x, o.region_y, o.region_width, o.region_height},
                            tiles::run_digest(program.app(), inputs, ignored), encoding.format, encoding.write);
}

}  // namespace

// Spellings of the release before the one flag vocabulary (meshtex(7)).
static void add_old_spellings(cli::Program& program) {
    program.add_deprecated_spelling({"--aa", "--samples", [](std::string_view total) {
                                         return std::string(total == "4" ? "2" : total == "16" ? "4" : total);
                                     }, nullptr});
    program.add_deprecated_spelling({"--uv-checker", "--uv-checker", nullptr, [](std::string_view next) {
                                         return !next.empty() && next.find_first_not_of("0123456789") == next.npos;
                                     }});
}

// The render options by the flags that set them, as typed; the solid
// texture's by meshtex-render's own --solid flags.
static void bind_parameters(cli::Program& program) {
    program.bind_parameters({{"render::RenderOptions::{width,height}", "--size"},
                             {"render::RenderOptions::framing.{azimuth,elevation}", "--view"},
                             {"render::RenderOptions::framing.fov_y", "--fov"},
                             {"render::RenderOptions::framing.distance", "--distance"},
                             {"render::RenderOptions::samples", "--samples"},
                             {"render::RenderOptions::checker_squares", "--uv-checker"},
                             {"render::RenderOptions::reflectance", "--reflect"},
                             {"render::RenderOptions::ior", "--refract"},
                             {"render::RenderOptions::shadow_size", "--shadow-size"},
                             {"render::ContactSheetOptions::views", "--views"},
                             {"render::ContactSheetOptions::gutter", "--gutter"},
                             {"texture::parse_ramp(text)", "--solid-ramp"},
                             {"texture::SolidTexture(texture)", "--solid"},
                             {"texture::Space::Normalised", "--solid-space normalised"}});
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-render", "Render a preview image of a mesh, textured or as a debug view.");
    Flags flags;
    flags.add_to(program.app());
    bind_parameters(program);
    add_old_spellings(program);

    return program.run(argc, argv, [&] {
        // Every flag is checked before any input is read.
        flags.apply();
        render::RenderOptions& options = flags.options;
        const std::string& input = flags.input;
        cli::ImageEncoding encoding = cli::preview_encoding(flags.output, flags.image_format);
        encoding.write.png_level = flags.png_level;
        const bool linear_output = !encoding.srgb;
        const texture::Ramp ramp = flags.solid_ramp.empty() ? texture::Ramp{} : texture::parse_ramp(flags.solid_ramp);
        if (!flags.solid_text.empty()) texture::check_solid_texture(flags.solid_text);
        Inputs in;
        {
            cli::Stage stage(program, "read");
            read_inputs(program, flags, ramp, in, options);
        }
        render::RenderResult result;
        {
            cli::Stage stage(program, "render");
            cli::Progress progress(program, "render");
            options.progress = progress.sink();
            result = flags.contact_sheet() ? render::render_contact_sheet(in.mesh, options, flags.sheet, input)
                                           : render::render(in.mesh, options, input);
            options.progress = nullptr;
        }
        const int width = result.image.width, height = result.image.height;   // a contact sheet's, or the frame's
        {
            cli::Stage stage(program, "write");
            const Image& image = linear_output ? result.image : imageops::encode_srgb(result.image);
            if (flags.tile.active()) {
                const tiles::TileInfo info = tile_info(program, flags, encoding);
                tiles::write_tile(program, flags.output, rows_of(image), encoding.format, encoding.write, info);
                tiles::report_tile(program.report(), info, {{"/render/fragments", "sum"}});
            } else {
                program.write_image(flags.output, image, encoding.format, encoding.write);
            }
        }
        report_render(program.report(), result, flags.tile.active() ? options.width : width,
                      flags.tile.active() ? options.height : height, flags.contact_sheet() ? flags.sheet.views : 1,
                      options.samples);
        return 0;
    });
}
