// meshtex-render: a preview image of a mesh, framed automatically, shaded
// with its albedo texture, or one of the debug views.
#include "choice_flag.h"

#include <meshtex/bake.h>
#include <meshtex/cli.h>
#include <meshtex/raster.h>
#include <meshtex/texture.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <memory>

using namespace meshtex;

namespace {

// "WxH" to width and height, or Error(Usage).
void parse_size(const std::string& text, int& width, int& height) {
    const size_t x = text.find_first_of("xX");
    auto number = [&](std::string_view s, int& out) {
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && end == s.data() + s.size() && !s.empty();
    };
    if (x == std::string::npos || !number(std::string_view(text).substr(0, x), width) ||
        !number(std::string_view(text).substr(x + 1), height))
        throw Error(ExitStatus::Usage, "", fmt::format("--size '{}': expected WIDTHxHEIGHT, e.g. 512x512", text));
}

// The environment named by `path`, or the procedural sky for "". 8-bit
// images are sRGB colour; float images linear.
std::unique_ptr<texture::Environment> read_environment(cli::Program& program, const std::string& path) {
    if (path.empty()) return std::make_unique<texture::SkyEnvironment>();
    ImageSourceFormat stored;
    Image image = read_image(program.read_file(path), path, &stored);
    texture::MipOptions mip{.srgb = !stored.floating};
    if (image.width == 2 * image.height) return std::make_unique<texture::EquirectEnvironment>(texture::build_mipmap(image, mip));
    if (4 * image.height == 3 * image.width || 3 * image.height == 4 * image.width) {
        const std::array<Image, 6> faces = texture::split_cube_cross(image);
        return std::make_unique<texture::CubeEnvironment>(texture::build_cube_map(faces, mip));
    }
    throw Error(ExitStatus::InvalidInput, path,
                fmt::format("{}x{}: an environment is a 2:1 latitude-longitude map or a 4:3 or 3:4 cube cross",
                            image.width, image.height));
}

// "R,G,B" (sRGB 0-255) to linear RGB, or "environment"; else Error(Usage).
void parse_background(const std::string& text, raster::RenderOptions& options) {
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
    options.background = {texture::srgb_to_linear(rgb[0] / 255.0f), texture::srgb_to_linear(rgb[1] / 255.0f),
                          texture::srgb_to_linear(rgb[2] / 255.0f)};
}

// An sRGB colour map of 1 to 4 channels (albedo, specular), mipmapped in linear light.
texture::MipMap read_colour_map(cli::Program& program, const std::string& path, const char* what) {
    Image image = read_image(program.read_file(path), path);
    if (image.empty()) throw Error(ExitStatus::InvalidInput, path, fmt::format("the {} image is empty", what));
    if (image.channels > 4)
        throw Error(ExitStatus::Unsupported, path, fmt::format("{} channels: the {} needs 1 to 4", image.channels, what));
    cli::Stage mip(program, "mipmap");
    return texture::build_mipmap(image, {.srgb = true});
}

// A data map (bump, shininess): no colour decoding.
texture::MipMap read_data_map(cli::Program& program, const std::string& path, const char* what) {
    Image image = read_image(program.read_file(path), path);
    if (image.empty()) throw Error(ExitStatus::InvalidInput, path, fmt::format("the {} is empty", what));
    cli::Stage mip(program, "mipmap");
    return texture::build_mipmap(image);
}

}  // namespace

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-render", "Render a preview image of a mesh, textured or as a debug view.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-", image_format, albedo_path, normal_map_path, bump_path, environment_path;
    std::string specular_path, shininess_path;
    std::string size = "512x512", background = "128,128,128";
    raster::ContactSheetOptions sheet;
    raster::RenderOptions options;
    std::vector<double> view{options.framing.azimuth, options.framing.elevation};
    int checker = 0;
    bool normals = false;
    texture::Wrap wrap = texture::Wrap::Repeat;
    app.add_option("MESH", input, "Mesh to render (- for standard input)");
    app.add_option("-o,--output", output, "Image (- for standard output, with --image-format)");
    app.add_option("--image-format", image_format, "Output format when it cannot come from the name: png, exr, tif ...");
    app.add_option("--view", view, "Camera direction AZIMUTH,ELEVATION in degrees (azimuth 0 on +z, 90 on +x)")
        ->delimiter(',')
        ->expected(2)
        ->default_str("30,20");
    app.add_option("--fov", options.framing.fov_y, "Vertical field of view, degrees")->capture_default_str();
    app.add_option("--distance", options.framing.distance, "Camera distance, a multiple of the fitting distance")
        ->capture_default_str();
    app.add_option("--size", size, "Image size WxH in pixels")->capture_default_str();
    app.add_option("--background", background,
                   "Background colour R,G,B (sRGB, 0-255), or environment: the environment seen through each pixel")
        ->capture_default_str();
    CLI::Option* albedo_flag = app.add_option("--albedo", albedo_path, "Albedo texture (sRGB colour) through the UVs");
    add_choice(app, "--sampler", options.sampler.filter,
               {{"nearest", texture::MipFilter::Nearest}, {"bilinear", texture::MipFilter::Bilinear},
                {"trilinear", texture::MipFilter::Trilinear}, {"anisotropic", texture::MipFilter::Anisotropic}},
               "Albedo filter: nearest, bilinear (level 0), trilinear (mipmapped) or anisotropic (16 probes)");
    add_choice(app, "--wrap", wrap,
               {{"repeat", texture::Wrap::Repeat}, {"clamp", texture::Wrap::Clamp}, {"mirror", texture::Wrap::Mirror}},
               "Albedo outside [0, 1]: repeat, clamp or mirror");
    CLI::Option* checker_flag =
        app.add_option("--uv-checker", checker, "Debug view: a checkerboard of N squares per UV unit, shaded")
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
    CLI::Option* reflect_flag =
        app.add_option("--reflect", options.reflectance,
                       "Reflect the environment with Fresnel reflectance F0 at normal incidence, 0-1 (1: a mirror)");
    CLI::Option* refract_flag =
        app.add_option("--refract", options.ior,
                       "Clear dielectric of this index of refraction, 0.1-10: Fresnel blend of reflected and refracted "
                       "environment")
            ->excludes(reflect_flag);
    CLI::Option* environment_flag = app.add_option(
        "--environment", environment_path,
        "Environment for --reflect, --refract, --background environment: latitude-longitude (2:1) or cube cross "
        "(4:3, 3:4) image; default a sky");
    std::string solid_text, solid_ramp;
    bake::Space solid_space = bake::Space::Object;
    CLI::Option* solid_flag =
        app.add_option("--solid", solid_text, "Albedo: a solid texture (as meshtex-bake --texture) evaluated per pixel")
            ->excludes(albedo_flag);
    app.add_option("--solid-ramp", solid_ramp, "With --solid: its colour ramp (as meshtex-bake --ramp)")->needs(solid_flag);
    add_choice(app, "--solid-space", solid_space,
               {{"object", bake::Space::Object}, {"world", bake::Space::World},
                {"normalised", bake::Space::Normalised}, {"normalized", bake::Space::Normalised}},
               "With --solid: its coordinates (as meshtex-bake --space)")
        ->needs(solid_flag);
    app.add_flag("--wireframe", options.wireframe, "Overlay the polygons' edges as 1 px lines");
    app.add_flag("--show-seams", options.show_seams, "Overlay the UV seams as magenta 1 px lines");
    CLI::Option* views_flag =
        app.add_option("--views", sheet.views, "A contact sheet of N views, azimuths 360/N apart, 1-64")
            ->default_str("1");
    app.add_option("--gutter", sheet.gutter, "Pixels between the contact sheet's cells, 0-256")
        ->capture_default_str()
        ->needs(views_flag);
    app.add_option("--aa", options.samples, "Samples per pixel: 1, 4 (2 x 2) or 16 (4 x 4), averaged in linear light")
        ->capture_default_str();
    // As the messages have always named them: the render options by their
    // flags without dashes (reflectance for --reflect), the solid texture's
    // by meshtex-bake's names (texture, --ramp, --space) for --solid,
    // --solid-ramp and --solid-space.
    program.bind_parameters({{"raster::RenderOptions::{width,height}", "size"},
                             {"raster::RenderOptions::framing.{azimuth,elevation}", "view"},
                             {"raster::RenderOptions::framing.fov_y", "fov"},
                             {"raster::RenderOptions::framing.distance", "distance"},
                             {"raster::RenderOptions::samples", "aa"},
                             {"raster::RenderOptions::checker_squares", "uv-checker"},
                             {"raster::RenderOptions::reflectance", "reflectance"},
                             {"raster::RenderOptions::ior", "refract"},
                             {"raster::RenderOptions::shadow_size", "shadow size"},
                             {"raster::ContactSheetOptions::views", "views"},
                             {"raster::ContactSheetOptions::gutter", "gutter"},
                             {"bake::parse_ramp(text)", "--ramp"},
                             {"bake::SolidTexture(texture)", "texture"},
                             {"bake::Space::Normalised", "--space normalised"}});

    return program.run(argc, argv, [&] {
        // Every flag is checked before any input is read.
        parse_size(size, options.width, options.height);
        options.framing.azimuth = view[0];
        options.framing.elevation = view[1];
        parse_background(background, options);
        options.environment_surface = reflect_flag->count() > 0   ? raster::EnvironmentSurface::Reflect
                                      : refract_flag->count() > 0 ? raster::EnvironmentSurface::Refract
                                                                  : raster::EnvironmentSurface::None;
        const bool uses_environment =
            options.environment_surface != raster::EnvironmentSurface::None || options.environment_background;
        if (environment_flag->count() > 0 && !uses_environment)
            throw Error(ExitStatus::Usage, "",
                        "--environment needs --reflect, --refract or --background environment to use it");
        options.sampler.wrap_u = options.sampler.wrap_v = wrap;
        if (checker_flag->count() > 0) {
            options.view = raster::PreviewView::UvChecker;
            options.checker_squares = checker;
        }
        if (normals) options.view = raster::PreviewView::Normals;
        const bool contact_sheet = views_flag->count() > 0;
        if (contact_sheet)
            raster::check_contact_sheet(options, sheet);
        else
            raster::check_render_options(options);
        const std::string format = image_extension(image_format.empty() ? output : "x." + image_format);
        if (format.empty())
            throw Error(ExitStatus::Usage, "", "the output format cannot come from the name: give --image-format");
        ImageWriteOptions write;
        const bool linear_output = format == "exr" || format == "hdr" || format == "pfm";
        write.type = format == "exr" ? PixelType::Half : linear_output ? PixelType::Float : PixelType::UInt8;
        write.color_space = linear_output ? "linear" : "sRGB";

        const bake::Ramp ramp = solid_ramp.empty() ? bake::Ramp{} : bake::parse_ramp(solid_ramp);
        if (!solid_text.empty()) bake::SolidTexture(solid_text, ramp, bake::Space::Object, {});   // usage errors first
        std::unique_ptr<bake::SolidTexture> solid;
        Mesh mesh;
        texture::MipMap albedo, normal_map, bump, specular, shininess;
        std::unique_ptr<texture::Environment> environment;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
            if (!solid_text.empty()) {
                solid = std::make_unique<bake::SolidTexture>(solid_text, ramp, solid_space, bounding_box(mesh.positions));
                options.solid = solid.get();
            }
            if (!albedo_path.empty()) {
                albedo = read_colour_map(program, albedo_path, "albedo");
                options.albedo = &albedo;
            }
            if (!specular_path.empty()) {
                specular = read_colour_map(program, specular_path, "specular map");
                options.specular_map = &specular;
            }
            if (!shininess_path.empty()) {
                shininess = read_data_map(program, shininess_path, "shininess map");
                options.shininess_map = &shininess;
            }
            if (!normal_map_path.empty()) {
                Image image = read_image(program.read_file(normal_map_path), normal_map_path);
                if (image.channels < 3 || image.channels > 4)
                    throw Error(ExitStatus::InvalidInput, normal_map_path,
                                fmt::format("{} channels: a normal map has 3 (or 4)", image.channels));
                cli::Stage mip(program, "mipmap");
                normal_map = texture::build_mipmap(image);
                options.normal_map = &normal_map;
            }
            if (!bump_path.empty()) {
                bump = read_data_map(program, bump_path, "bump map");
                options.bump = &bump;
            }
            if (uses_environment) environment = read_environment(program, environment_path);
            options.environment = environment.get();
        }
        raster::RenderResult result;
        {
            cli::Stage stage(program, "render");
            result = contact_sheet ? raster::render_contact_sheet(mesh, options, sheet, input)
                                   : raster::render(mesh, options, input);
        }
        {
            cli::Stage stage(program, "write");
            const Image& image = linear_output ? result.image : raster::encode_srgb(result.image);
            program.write_file(output, write_image(image, "render." + format, write));
        }
        auto& report = program.report();
        report.set("/render/width", result.image.width);
        report.set("/render/height", result.image.height);
        report.set("/render/views", contact_sheet ? sheet.views : 1);
        report.set("/render/samples", options.samples);
        report.set("/render/triangles", result.triangles);
        report.set("/render/fragments", result.stats.fragments);
        report.set("/render/clipped", result.stats.clipped);
        report.set("/render/culled_degenerate", result.stats.culled_degenerate);
        report.set("/render/camera/eye", std::vector<double>{result.camera.eye.x, result.camera.eye.y,
                                                             result.camera.eye.z});
        report.set("/render/camera/near", result.camera.near);
        return 0;
    });
}
