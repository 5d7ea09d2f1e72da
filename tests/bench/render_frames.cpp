// meshtex's side of tests/bench/render.sh, timed as
// meshtex-bench-render-llvmpipe times llvmpipe: the first (cold) frame and
// warm frames in one process, each frame being what meshtex-render's
// mipmap and render stages do (build_mipmap of the sRGB albedo, then
// render::render: fan indices, smooth normals, clip transform, the frame's
// allocation and clear, drawing). Reading and writing are outside, as they
// are for the peer.
//
// Usage: meshtex-bench-render-frames MESH ALBEDO.png -o OUT.png
//          [--size WxH] [--sampler nearest|bilinear|trilinear|anisotropic] [--frames N] [--threads N]
// Prints one line: "frames N cold_ms C cold_cpu_ms C warm_ms W warm_cpu_ms W"
// (warm: median of N frames after the cold one; CPU: the whole process's).
#include <meshtex/cli.h>
#include <meshtex/imageops.h>
#include <meshtex/render.h>
#include <meshtex/texture.h>

#include "frame_timing.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

using namespace meshtex;
using bench::median;
using bench::process_cpu_seconds;

int main(int argc, char** argv) {
    cli::Program program("meshtex-bench-render-frames", "meshtex-render's frames timed in one process");
    CLI::App& app = program.app();
    std::string mesh_path, albedo_path, output, size = "512x512", sampler = "trilinear";
    int frames = 5;
    app.add_option("MESH", mesh_path)->required();
    app.add_option("ALBEDO", albedo_path)->required();
    app.add_option("-o,--output", output)->required();
    app.add_option("--size", size);
    app.add_option("--sampler", sampler)->check(CLI::IsMember({"nearest", "bilinear", "trilinear", "anisotropic"}));
    app.add_option("--frames", frames)->check(CLI::Range(0, 1000));
    return program.run(argc, argv, [&] {
        render::RenderOptions options;
        if (std::sscanf(size.c_str(), "%dx%d", &options.width, &options.height) != 2)
            throw Error(ExitStatus::Usage, "", fmt::format("--size '{}': expected WIDTHxHEIGHT", size));
        options.sampler.filter = *texture::parse_mip_filter(sampler);
        render::check_render_options(options);
        const Mesh mesh = program.read_mesh(mesh_path);
        // The camera render_llvmpipe builds (the bounding sphere's), so both
        // sides draw the same pixels; meshtex-render's own default frames
        // the projected bounds instead.
        options.camera = render::frame_camera(bounding_box(mesh.positions), {}, options.width, options.height);
        const Image albedo = read_image(program.read_file(albedo_path), albedo_path);

        Image last;
        auto frame = [&] {
            const auto wall = std::chrono::steady_clock::now();
            const double cpu = process_cpu_seconds();
            const texture::MipMap mip = texture::build_mipmap(albedo, {.srgb = true});
            options.albedo = &mip;
            last = render::render(mesh, options, mesh_path).image;
            options.albedo = nullptr;
            return std::pair{std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
                             process_cpu_seconds() - cpu};
        };
        const auto [cold_wall, cold_cpu] = frame();
        std::vector<double> warm_wall, warm_cpu;
        for (int i = 0; i < frames; ++i) {
            const auto [wall, cpu] = frame();
            warm_wall.push_back(wall), warm_cpu.push_back(cpu);
        }
        program.write_file(output, write_image(imageops::encode_srgb(last), output, {.type = PixelType::UInt8, .color_space = "sRGB"}));
        fmt::print("frames {} cold_ms {:.3f} cold_cpu_ms {:.3f} warm_ms {:.3f} warm_cpu_ms {:.3f}\n", frames,
                   cold_wall * 1e3, cold_cpu * 1e3, median(warm_wall) * 1e3, median(warm_cpu) * 1e3);
        return 0;
    });
}
