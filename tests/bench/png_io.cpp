// PNG reading and writing: meshtex's own codec (lib/io/png_*.cpp) at every
// --png-level beside OpenImageIO's PNG (libpng at its default level, from
// the image codec module), the input of tests/bench/png.sh. Prints
// Markdown tables of median wall and CPU time over RUNS runs and output
// sizes; with --write-height FILE also writes the 16-bit height PNG the
// script's whole-process comparison reads.
//
// Usage: meshtex-bench-png [SIZE [RUNS]] [--max-level L] [--write-height FILE]
//        (default 4096 5, every level 0-12)
//
// Content: a height field of smooth hills with fine ridges and +-16 counts
// of 16-bit noise (a scanned or sculpted height map, not a synthetic ramp),
// and the 8-bit RGB normal map meshtex-normalmap makes of it.
#include <meshtex/io.h>
#include <meshtex/normalmap.h>

#include "../../lib/io/image_codec.h"

#include <dlfcn.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace meshtex;

namespace {

struct Timing {
    double wall = 0, cpu = 0;
};

double seconds(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Median wall and CPU time of `runs` calls.
Timing median_time(int runs, const std::function<void()>& body) {
    std::vector<double> wall, cpu;
    for (int r = 0; r < runs; ++r) {
        const double w0 = seconds(CLOCK_MONOTONIC), c0 = seconds(CLOCK_PROCESS_CPUTIME_ID);
        body();
        wall.push_back(seconds(CLOCK_MONOTONIC) - w0);
        cpu.push_back(seconds(CLOCK_PROCESS_CPUTIME_ID) - c0);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

Image height_field(int n) {
    Image h(n, n, 1);
    uint32_t state = 1;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            state = state * 1664525u + 1013904223u;
            const double u = double(x) / n, v = double(y) / n;
            double z = 0.5 + 0.25 * std::sin(6.283 * 3 * u) * std::cos(6.283 * 2 * v) +
                       0.1 * std::sin(6.283 * (17 * u + 11 * v)) + 0.03 * std::sin(6.283 * 90 * u * v);
            z += (double(state >> 27) - 16) / 65535.0;
            h.at(x, y, 0) = float(std::round(std::clamp(z, 0.0, 1.0) * 65535) / 65535);
        }
    return h;
}

const io::ImageCodec& libpng_codec() {
    static const io::ImageCodec* codec = [] {
        void* module = dlopen(MESHTEX_BIN_DIR "/meshtex-image-codec.so", RTLD_NOW | RTLD_LOCAL);
        auto entry = module ? reinterpret_cast<const io::ImageCodec* (*)()>(dlsym(module, "meshtex_image_codec"))
                            : nullptr;
        return entry ? entry() : nullptr;
    }();
    if (!codec) {
        std::fprintf(stderr, "meshtex-bench-png: cannot load %s/meshtex-image-codec.so\n", MESHTEX_BIN_DIR);
        std::exit(1);
    }
    return *codec;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> positional;
    std::string height_path;
    int max_level = 12;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--write-height" && i + 1 < argc)
            height_path = argv[++i];
        else if (std::string(argv[i]) == "--max-level" && i + 1 < argc)
            max_level = std::atoi(argv[++i]);
        else
            positional.push_back(argv[i]);
    }
    const int n = positional.size() > 0 ? std::atoi(positional[0].c_str()) : 4096;
    const int runs = positional.size() > 1 ? std::atoi(positional[1].c_str()) : 5;
    load_image_support();

    const Image height = height_field(n);
    normalmap::ImageOptions options;
    const Image normals = normalmap::normal_map_from_height(height, options, "height");
    ImageWriteOptions rgb8;
    rgb8.color_space = "Raw";
    ImageWriteOptions grey16 = rgb8;
    grey16.type = PixelType::UInt16;
    if (!height_path.empty()) {
        const std::string bytes = write_image(height, height_path, grey16);
        std::ofstream(height_path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    }

    std::printf("### Writing a %d x %d 8-bit RGB normal map (%.1f MB of samples), median of %d\n\n", n, n,
                3.0 * n * n / 1e6, runs);
    std::printf("| writer | level | size (MB) | vs OpenImageIO | wall (s) | CPU (s) |\n|---|---|---|---|---|---|\n");
    std::string theirs;
    const Timing oiio = median_time(runs, [&] { theirs = libpng_codec().write(normals, "n.png", rgb8); });
    std::printf("| OpenImageIO (libpng) | default (6) | %.2f | 1.000 | %.3f | %.3f |\n", theirs.size() / 1e6, oiio.wall,
                oiio.cpu);
    for (int level = 0; level <= max_level; ++level) {
        ImageWriteOptions o = rgb8;
        o.png_level = level;
        std::string ours;
        const int level_runs = level >= 10 ? std::max(1, runs / 2) : runs;
        const Timing t = median_time(level_runs, [&] { ours = write_image(normals, "n.png", o); });
        std::printf("| meshtex | %d%s | %.2f | %.3f | %.3f | %.3f |\n", level,
                    level == kDefaultPngLevel ? " (default)" : "", ours.size() / 1e6,
                    double(ours.size()) / double(theirs.size()), t.wall, t.cpu);
    }

    std::printf("\n### Reading a %d x %d 16-bit grey height map, median of %d\n\n", n, n, runs);
    std::printf("| file written by | size (MB) | reader | wall (s) | CPU (s) |\n|---|---|---|---|---|\n");
    const std::string ours16 = write_image(height, "h.png", grey16);
    const std::string theirs16 = libpng_codec().write(height, "h.png", grey16);
    for (const auto& [writer, bytes] : {std::pair{"meshtex", &ours16}, {"OpenImageIO", &theirs16}}) {
        const Timing t_ours = median_time(runs, [&] { read_image(*bytes, "h.png"); });
        const Timing t_oiio = median_time(runs, [&] { libpng_codec().read(*bytes, "h.png", nullptr, {}); });
        std::printf("| %s | %.2f | meshtex (libdeflate) | %.3f | %.3f |\n", writer, bytes->size() / 1e6, t_ours.wall,
                    t_ours.cpu);
        std::printf("| %s | %.2f | OpenImageIO (libpng) | %.3f | %.3f |\n", writer, bytes->size() / 1e6, t_oiio.wall,
                    t_oiio.cpu);
    }
    return 0;
}
