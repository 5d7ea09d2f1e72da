// meshtex-bake's transfer mode (--from HIGH): its flags, the images it reads
// for texture maps, the outputs it writes per map and its report. Included
// by meshtex-bake.cpp only; the bake itself is bake::bake_transfer.
#pragma once

#include <meshtex/bake.h>
#include <meshtex/cli.h>
#include <meshtex/imageops.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace meshtex::tools {

struct TransferFlags {
    std::string from, cage, miss_mask, maps_text = "normal";
    std::vector<std::string> textures;   // NAME=FILE
    bake::TransferOptions options;
    bool y_down = false, allow_misses = false, relative = false;
    double max_distance = 0;
    CLI::Option* from_flag = nullptr;

    void add(CLI::App& app) {
        from_flag = app.add_option("--from", from, "Bake from this detailed mesh (same object space) by casting rays");
        auto transfer = [&](CLI::Option* o) { return o->needs(from_flag); };
        transfer(app.add_option("--map", maps_text,
                                "With --from: maps to bake, comma-separated: normal, object-normal, height, ao, position, "
                                "curvature, thickness, albedo, or a --from-texture NAME")
                     ->capture_default_str());
        transfer(app.add_option("--from-texture", textures,
                                "With --from: NAME=FILE, a texture of the detailed mesh (through its UVs) that map NAME "
                                "transfers; albedo defaults to its material's base colour texture"));
        transfer(app.add_option("--cage", cage, "With --from: rays start on this mesh (the low mesh's topology, "
                                                "moved outward) and point at the low mesh"));
        transfer(app.add_option("--max-distance", max_distance,
                                "With --from: how far rays reach from the low mesh, both ways, in object units "
                                "(default: 5% of its bounding-box diagonal)"));
        transfer(app.add_flag("--relative", relative,
                              "With --from: --max-distance is a fraction of the low mesh's bounding-box diagonal"));
        transfer(app.add_option("--ao-rays", options.ao_rays, "With --from: rays per sample for ao and thickness")
                     ->capture_default_str());
        transfer(app.add_option("--ao-distance", options.ao_distance,
                                "With --from: occluders further away are ignored (default: the detailed mesh's "
                                "bounding-box diagonal)"));
        transfer(app.add_flag("--y-down", y_down, "With --from: DirectX normal maps (green down)"));
        transfer(cli::add_choice(app, "--bitangent", options.bitangent, normalmap::kBitangentNames,
                                 "With --from: rebuild the bitangent per pixel (Unreal, Blender) or per vertex (xNormal)"));
        transfer(app.add_option("--miss-mask", miss_mask,
                                "With --from: write a PNG mask, 255 where a covered texel's rays all missed"));
        transfer(app.add_flag("--allow-misses", allow_misses,
                              "With --from: succeed even when every ray missed the detailed mesh"));
    }
};

namespace transfer_detail {

inline std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    size_t start = 0;
    for (;;) {
        const size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return items;
        start = comma + 1;
    }
}

// The output for map `index` named `name`: a pattern's {map} filled in, or
// the index-th -o.
inline std::string output_for(const std::vector<std::string>& outputs, size_t index, const std::string& name,
                              size_t maps) {
    if (outputs.size() == 1 && outputs[0].find("{map}") != std::string::npos) {
        std::string path = outputs[0];
        for (size_t at; (at = path.find("{map}")) != std::string::npos;) path.replace(at, 5, name);
        return path;
    }
    if (outputs.size() != maps)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("--output: {} maps need one -o each ({} given) or one pattern with {{map}}", maps,
                                outputs.size()));
    return outputs[index];
}

// Maps whose values are not confined to [0, 1]: integer files hold them
// normalised to the covered texels' range (in the report and the file's
// metadata), float files as they are.
inline bool unbounded(bake::TransferMap m) {
    return m == bake::TransferMap::Height || m == bake::TransferMap::Position || m == bake::TransferMap::Curvature ||
           m == bake::TransferMap::Thickness;
}

inline Image linear_from_srgb(Image image) {
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (image.channels < 4 || i % size_t(image.channels) != 3)
            image.pixels[i] = imageops::srgb_to_linear(image.pixels[i]);
    return image;
}

}  // namespace transfer_detail

// The transfer bake as meshtex-bake runs it; returns the exit status.
inline int run_transfer(cli::Program& program, TransferFlags& flags, const std::string& input,
                        const std::vector<std::string>& outputs, const std::string& image_format, int bits,
                        int png_level, const std::string& size) {
    using namespace transfer_detail;
    const cli::ImageSize texels = cli::parse_size(size, cli::SizeSyntax::SideOrWidthByHeight);
    bake::TransferOptions& options = flags.options;
    options.width = texels.width, options.height = texels.height;
    if (flags.max_distance > 0) options.max_distance = flags.max_distance, options.max_distance_relative = flags.relative;
    options.y = flags.y_down ? normalmap::YAxis::Down : normalmap::YAxis::Up;
    bake::check_transfer_options(options);

    // Map names, and the texture files they name.
    std::vector<bake::TransferRequest> requests;
    std::vector<std::string> texture_names, texture_files;
    for (const std::string& t : flags.textures) {
        const size_t eq = t.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
            throw Error(ExitStatus::Usage, "", fmt::format("--from-texture '{}': give NAME=FILE", t));
        texture_names.push_back(t.substr(0, eq));
        texture_files.push_back(t.substr(eq + 1));
    }
    for (const std::string& item : split_list(flags.maps_text)) {
        bake::TransferRequest r;
        r.name = item;
        if (auto kind = bake::parse_transfer_map(item)) r.map = *kind;
        else if (item == "albedo" || std::find(texture_names.begin(), texture_names.end(), item) != texture_names.end())
            r.map = bake::TransferMap::Texture;
        else
            throw Error(ExitStatus::Usage, "",
                        fmt::format("--map '{}': not a map (normal, object-normal, height, ao, position, curvature, "
                                    "thickness, albedo) nor a --from-texture name", item));
        requests.push_back(r);
    }
    std::vector<std::string> paths;
    std::vector<cli::ImageEncoding> encodings;
    for (size_t i = 0; i < requests.size(); ++i) {
        paths.push_back(output_for(outputs, i, requests[i].name, requests.size()));
        const bool colour = requests[i].map == bake::TransferMap::Texture;
        const std::string format = image_format.empty() ? std::string(image_extension(paths[i])) : image_format;
        // Distances and positions want float precision in float files.
        const int depth = bits == 0 && unbounded(requests[i].map) && format == "exr" ? 32 : bits;
        cli::ImageEncoding e = cli::image_encoding(paths[i], image_format, depth,
                                                   colour ? cli::ImageContent::Colour : cli::ImageContent::Data,
                                                   fmt::format("a baked {} map", requests[i].name));
        e.write.png_level = png_level;
        encodings.push_back(e);
    }
    if (!flags.miss_mask.empty() && image_extension(flags.miss_mask) != "png")
        throw Error(ExitStatus::Usage, "", fmt::format("--miss-mask '{}': the mask is a .png", flags.miss_mask));

    Mesh low, high, cage;
    {
        cli::Stage stage(program, "read");
        low = program.read_mesh(input);
        high = program.read_mesh(flags.from);
        if (!flags.cage.empty()) cage = program.read_mesh(flags.cage), options.cage = &cage;
    }
    // Texture maps: a --from-texture file, or albedo from HIGH's material.
    std::vector<Image> images(requests.size());
    for (size_t i = 0; i < requests.size(); ++i) {
        if (requests[i].map != bake::TransferMap::Texture) continue;
        const auto named = std::find(texture_names.begin(), texture_names.end(), requests[i].name);
        if (named != texture_names.end()) {
            images[i] = program.read_image(texture_files[size_t(named - texture_names.begin())]);
        } else {
            const TextureRef* found = nullptr;
            for (const Material& m : high.materials)
                if (m.base_color_texture && !found) found = &*m.base_color_texture;
            if (!found)
                throw Error(ExitStatus::InvalidInput, flags.from,
                            "the mesh's materials bind no base colour texture for --map albedo (give --from-texture "
                            "albedo=FILE)");
            if (!found->image.bytes.empty())
                images[i] = read_image(found->image.bytes, flags.from + ": " + found->image.uri);
            else
                images[i] = program.read_image(
                    (std::filesystem::path(flags.from).parent_path() / found->image.uri).string());
        }
        images[i] = linear_from_srgb(std::move(images[i]));
        requests[i].texture = &images[i];
    }

    bake::TransferResult baked;
    double bake_seconds = 0;
    {
        cli::Stage stage(program, "bake");
        cli::Progress progress(program, "bake");
        options.progress = progress.sink();
        const auto start = std::chrono::steady_clock::now();
        baked = bake::bake_transfer(low, high, requests, options, input, flags.from, flags.cage);
        bake_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        options.progress = nullptr;
    }
    const double miss_percent =
        baked.covered_texels ? 100.0 * double(baked.missed_texels) / double(baked.covered_texels) : 0;
    const std::string misses =
        fmt::format("{} of {} covered texels ({:.3g}%) had no hit within {:.4g} of the mesh", baked.missed_texels,
                    baked.covered_texels, miss_percent, baked.max_distance);
    if (baked.missed_texels > 0 && baked.missed_texels == baked.covered_texels && !flags.allow_misses)
        throw Error(ExitStatus::ProblemsFound, flags.from,
                    misses + ": every ray missed (raise --max-distance, check both meshes share one object space, "
                             "or pass --allow-misses)");
    if (baked.missed_texels > 0)
        program.warning(flags.from, misses + "; they are filled from their neighbours (--miss-mask shows them)");
    if (baked.overlapping_texels > 0)
        program.warning(input, fmt::format("{} texels lie under overlapping UV triangles; the first triangle wins",
                                           baked.overlapping_texels));

    auto& report = program.report();
    {
        cli::Stage stage(program, "write");
        for (size_t i = 0; i < baked.maps.size(); ++i) {
            bake::TransferMapResult& map = baked.maps[i];
            cli::ImageEncoding& e = encodings[i];
            Image image = std::move(map.image);
            const bool normalise = unbounded(map.map) && e.write.type != PixelType::Float &&
                                   e.write.type != PixelType::Half;
            if (normalise) {
                const double span = map.max > map.min ? map.max - map.min : 1;
                for (float& v : image.pixels) v = float((v - map.min) / span);
                e.write.attributes.push_back({"meshtex:range", fmt::format("{:.17g} {:.17g}", map.min, map.max)});
            }
            e.write.attributes.push_back({"meshtex:map", map.name});
            program.write_image(paths[i], e.srgb ? imageops::encode_srgb(image) : image, e.format, e.write);
            const std::string key = "/transfer/maps/" + map.name;
            report.set(key + "/file", paths[i]);
            report.set(key + "/bits", e.bits);
            report.set(key + "/min", map.min);
            report.set(key + "/max", map.max);
            report.set(key + "/normalised", normalise);
            report.set(key + "/error_estimate", map.error_estimate);
        }
        if (!flags.miss_mask.empty()) {
            Image mask(options.width, options.height, 1);
            for (size_t t = 0; t < baked.missed.size(); ++t) mask.pixels[t] = baked.missed[t] ? 1.0f : 0.0f;
            ImageWriteOptions png;
            png.png_level = png_level;
            program.write_image(flags.miss_mask, mask, "png", png);
        }
    }
    report.set("/transfer/width", options.width);
    report.set("/transfer/height", options.height);
    report.set("/transfer/samples", baked.samples);
    report.set("/transfer/max_distance", baked.max_distance);
    report.set("/transfer/ao_distance", baked.ao_distance);
    report.set("/transfer/ao_rays", options.ao_rays);
    report.set("/transfer/cage", !flags.cage.empty());
    report.set("/transfer/covered_texels", baked.covered_texels);
    report.set("/transfer/gutter_texels", baked.gutter_texels);
    report.set("/transfer/filled_texels", baked.filled_texels);
    report.set("/transfer/missed_texels", baked.missed_texels);
    report.set("/transfer/missed_samples", baked.missed_samples);
    report.set("/transfer/miss_percent", miss_percent);
    report.set("/transfer/overlapping_texels", baked.overlapping_texels);
    report.set("/transfer/degenerate_uv_triangles", baked.degenerate_uv_triangles);
    report.set("/transfer/primary_rays", baked.primary_rays);
    report.set("/transfer/secondary_rays", baked.secondary_rays);
    report.set("/transfer/rays_per_second",
               bake_seconds > 0 ? double(baked.primary_rays + baked.secondary_rays) / bake_seconds : 0.0);
    report.set("/transfer/probe_texels", baked.probe_texels);
    report.set("/transfer/refinement", baked.refinement);
    report.set("/transfer/float_spacing", baked.float_spacing);
    return 0;
}

}  // namespace meshtex::tools
