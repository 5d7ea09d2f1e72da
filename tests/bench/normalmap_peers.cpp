// meshtex-normalmap's image-only bake against analytic normals and beside
// NVTT 2.0's normal-map conversion (when built with it), the input of
// tests/bench/normalmap.sh. Prints Markdown tables.
//
// Usage: meshtex-bench-normalmap [SIZES...]   (default 1024 4096 8192)
//        meshtex-bench-normalmap --write-height SIZE BITS OUT.png
//   (the wave of wavelength 16 as a BITS-bit grey PNG of height range 16,
//   the input of normalmap.sh's whole-process runs)
//
// The analytic set: plane waves h = A sin(k (cos 30 X + sin 30 Y)) of
// wavelength 6, 16 and 64 texels with maximum slope 1, texel = 1 unit.
// Errors are angles to the exact normal, mean and max over texels at least
// 3 from the edges.
//
// NVTT converts with setNormalFilter(1, 0, 0, 0) (its 3 x 3 Sobel, unit
// gain) and a fixed z of 1/16, so its strength is 16 per unit height per
// texel and its x is mirrored against OpenGL (docs/normal-maps.md, "NVTT");
// it is fed the same waves with that height range, reads only 8-bit BGRA,
// and its x is re-signed before measuring; its gamma is set to 1 (it
// applies 2.2 by default) and it truncates when encoding. Times are in-process medians of
// 3 runs at every size. Beside NVTT, meshtex runs on one thread as NVTT
// 2.0 does (its library links no thread library), and the ratio is NVTT's
// time over meshtex's (above 1: meshtex faster).
#include <meshtex/cli.h>
#include <meshtex/io.h>
#include <meshtex/normalmap.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#ifdef MESHTEX_HAVE_NVTT
#include <nvtt/nvtt.h>
#endif

using namespace meshtex;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kPi = std::numbers::pi;

struct Wave {
    double wavelength;
    double kx() const { return 2 * kPi / wavelength * std::cos(kPi / 6); }
    double ky() const { return 2 * kPi / wavelength * std::sin(kPi / 6); }
    // Exact normal at texel (i, j): X = i, Y = -j.
    Vec3 normal(int i, int j) const {
        double slope = std::cos(kx() * i - ky() * j);   // A k = 1
        double k = 2 * kPi / wavelength;
        Vec3 n{-slope * kx() / k, -slope * ky() / k, 1};
        return n * (1 / length(n));
    }
};

// Heights as data in [0, 1] for a height range D: A = 1/k world units.
Image wave_image(const Wave& wave, int size, double range, int bits) {
    Image image(size, size, 1);
    double amplitude = wave.wavelength / (2 * kPi) / range;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            double h = 0.5 + amplitude * std::sin(wave.kx() * i - wave.ky() * j);
            if (bits == 8) h = std::round(h * 255) / 255;
            if (bits == 16) h = std::round(h * 65535) / 65535;
            image.at(i, j, 0) = float(h);
        }
    return image;
}

double degrees_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)) * 180 / kPi; }

struct Errors {
    double mean = 0, max = 0;
};

template <class Decode>
Errors measure(const Wave& wave, int size, Decode decode) {
    Errors e;
    size_t count = 0;
    for (int j = 3; j < size - 3; ++j)
        for (int i = 3; i < size - 3; ++i) {
            double a = degrees_between(decode(i, j), wave.normal(i, j));
            e.mean += a;
            e.max = std::max(e.max, a);
            ++count;
        }
    e.mean /= double(count);
    return e;
}

template <class Run>
double median_seconds(Run run, int runs) {
    std::vector<double> seconds;
    for (int r = 0; r < runs; ++r) {
        auto start = Clock::now();
        run();
        seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    return seconds[seconds.size() / 2];
}

const char* filter_name(normalmap::Filter f) {
    switch (f) {
    case normalmap::Filter::Forward: return "forward";
    case normalmap::Filter::Central: return "central";
    case normalmap::Filter::Central4: return "central4";
    case normalmap::Filter::Sobel: return "sobel";
    case normalmap::Filter::Scharr: return "scharr";
    }
    return "";
}

const normalmap::Filter kFilters[] = {normalmap::Filter::Central4, normalmap::Filter::Central,
                                      normalmap::Filter::Scharr, normalmap::Filter::Sobel,
                                      normalmap::Filter::Forward};

#ifdef MESHTEX_HAVE_NVTT
struct Capture : nvtt::OutputHandler {
    std::vector<unsigned char> bytes;
    void beginImage(int, int, int, int, int, int) override {}
    bool writeData(const void* data, int size) override {
        const auto* p = static_cast<const unsigned char*>(data);
        bytes.insert(bytes.end(), p, p + size);
        return true;
    }
};

// NVTT's normal map of an 8-bit height image (RGBA bytes out).
std::vector<unsigned char> nvtt_normals(const Image& height) {
    std::vector<unsigned char> bgra(size_t(height.width) * size_t(height.height) * 4);
    for (size_t t = 0; t < size_t(height.width) * size_t(height.height); ++t) {
        unsigned char h = (unsigned char)std::lround(height.pixels[t] * 255);
        bgra[4 * t] = bgra[4 * t + 1] = bgra[4 * t + 2] = h;
        bgra[4 * t + 3] = 255;
    }
    nvtt::InputOptions input;
    input.setTextureLayout(nvtt::TextureType_2D, height.width, height.height);
    input.setMipmapData(bgra.data(), height.width, height.height);
    input.setMipmapGeneration(false);
    input.setWrapMode(nvtt::WrapMode_Repeat);
    input.setNormalMap(false);
    input.setConvertToNormalMap(true);
    input.setHeightEvaluation(1, 0, 0, 0);
    input.setNormalFilter(1, 0, 0, 0);
    input.setGamma(1.0f, 1.0f);   // heights and normals are data (NVTT applies 2.2 by default)
    nvtt::CompressionOptions compression;
    compression.setFormat(nvtt::Format_RGBA);
    compression.setPixelFormat(32, 0xFF, 0xFF00, 0xFF0000, 0xFF000000);
    Capture capture;
    nvtt::OutputOptions output;
    output.setOutputHeader(false);
    output.setOutputHandler(&capture);
    nvtt::Compressor().process(input, compression, output);
    return capture.bytes;
}
#endif

}  // namespace

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);   // as the programs do: page faults dominate 200 MB outputs
    if (argc == 5 && std::string(argv[1]) == "--write-height") {
        const int n = std::atoi(argv[2]), bits = std::atoi(argv[3]);
        const Image height = wave_image(Wave{16}, n, 16, bits);
        ImageWriteOptions options;
        options.type = bits == 8 ? PixelType::UInt8 : PixelType::UInt16;
        const std::string bytes = write_image(height, argv[4], options);
        std::FILE* out = std::fopen(argv[4], "wb");
        if (!out || std::fwrite(bytes.data(), 1, bytes.size(), out) != bytes.size() || std::fclose(out) != 0) return 4;
        return 0;
    }
    std::vector<int> sizes;
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
    if (sizes.empty()) sizes = {1024, 4096, 8192};
    const Wave waves[] = {{6}, {16}, {64}};

    std::printf("### Speed: megatexels per second (wavelength 16, 16-bit heights, median of 3)\n\n");
    std::printf("| filter | output bits | size | 1 thread | 2 threads |\n|---|---|---|---|---|\n");
    for (normalmap::Filter filter : kFilters)
        for (int bits : {8, 16, 32})
            for (int size : sizes) {
                Image height = wave_image(waves[1], size, 1, 16);
                normalmap::ImageOptions options;
                options.filter = filter;
                options.bits = bits;
                double rate[2];
                for (int threads : {1, 2}) {
                    set_thread_count(threads);
                    double s = median_seconds([&] { normalmap::normal_map_from_height(height, options, "h"); }, 3);
                    rate[threads - 1] = double(size) * size / s / 1e6;
                }
                set_thread_count(0);
                std::printf("| %s | %d | %d | %.0f | %.0f |\n", filter_name(filter), bits, size, rate[0], rate[1]);
                std::fflush(stdout);
            }

    const int size = 1024;
    std::printf("\n### Error against the analytic normals (degrees, mean / max; %d^2, 16-bit heights)\n\n", size);
    std::printf("| filter | output bits | wavelength 6 | wavelength 16 | wavelength 64 |\n|---|---|---|---|---|\n");
    for (normalmap::Filter filter : kFilters)
        for (int bits : {8, 16, 32}) {
            std::printf("| %s | %d |", filter_name(filter), bits);
            for (const Wave& wave : waves) {
                normalmap::ImageOptions options;
                options.filter = filter;
                options.bits = bits;
                Image map = normalmap::normal_map_from_height(wave_image(wave, size, 1, 16), options, "h");
                Errors e = measure(wave, size, [&](int i, int j) { return normalmap::decode_normal(map, i, j); });
                std::printf(" %.3f / %.3f |", e.mean, e.max);
            }
            std::printf("\n");
            std::fflush(stdout);
        }

#ifdef MESHTEX_HAVE_NVTT
    std::printf("\n### Beside NVTT 2.0 (strength 16 per unit height per texel, 8-bit output)\n\n");
    std::printf("One thread each; ratio = NVTT seconds / meshtex seconds (above 1: meshtex faster).\n\n");
    std::printf("| size | height bits | tool | seconds | megatexels/s | ratio (NVTT / meshtex) | error at wavelength 16 (mean / max) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int n : sizes) {
        if (n > 4096) continue;   // NVTT needs about a minute at 8192
        const Wave& wave = waves[1];
        Image height8 = wave_image(wave, n, 16, 8), height16 = wave_image(wave, n, 16, 16);
        std::vector<unsigned char> theirs;
        double nvtt_seconds = median_seconds([&] { theirs = nvtt_normals(height8); }, 3);
        Errors nvtt_error = measure(wave, n, [&](int i, int j) {
            const unsigned char* p = &theirs[(size_t(j) * size_t(n) + size_t(i)) * 4];
            Vec3 v{-(p[0] / 255.0 * 2 - 1), p[1] / 255.0 * 2 - 1, p[2] / 255.0 * 2 - 1};   // x mirrored
            return v * (1 / length(v));
        });
        std::printf("| %d | 8 | NVTT | %.3f | %.2f | 1.00 | %.3f / %.3f |\n", n, nvtt_seconds,
                    double(n) * n / nvtt_seconds / 1e6, nvtt_error.mean, nvtt_error.max);
        for (auto [input, bits] : {std::pair{&height8, 8}, std::pair{&height16, 16}}) {
            normalmap::ImageOptions options;
            options.height_range = 16;
            Image ours;
            set_thread_count(1);
            double s = median_seconds([&] { ours = normalmap::normal_map_from_height(*input, options, "h"); }, 3);
            set_thread_count(0);
            Errors e = measure(wave, n, [&](int i, int j) { return normalmap::decode_normal(ours, i, j); });
            std::printf("| %d | %d | meshtex central4 | %.3f | %.0f | %.1f | %.3f / %.3f |\n", n, bits, s,
                        double(n) * n / s / 1e6, nvtt_seconds / s, e.mean, e.max);
        }
        std::fflush(stdout);
    }
#else
    std::printf("\nNVTT not found at build time (Debian package libnvtt-dev): its rows are skipped.\n");
#endif
    return 0;
}
