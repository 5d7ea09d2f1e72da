// Two baked maps of the same atlas compared texel by texel, the measure of
// tests/bench/transfer.sh (meshtex-bake --from beside Blender's
// selected-to-active bake). Prints one JSON line.
//
// Usage: meshtex-bench-normal-compare normal|scalar A B [--mask MASK] [--background V[,V...]]
//   normal: both maps encode unit normals as n / 2 + 1/2 in their first three
//     channels (any depth; float EXR keeps them exact); prints the texels
//     compared and the median, mean, 95th percentile and largest angle
//     between the two decoded normals, in degrees.
//   scalar: the first channel of each (ambient occlusion, height); prints
//     the texels compared, the RMS and largest |A - B| and the mean A - B
//     (a bias the RMS hides).
// A texel is compared where MASK's first channel is not 0 (any image of the
// maps' size, e.g. Blender's margin-0 bake of a positive texture: non-zero
// exactly on the texels its rasteriser covers); without a mask, where
// neither map is background: channel c equal to the c-th V (the last V for
// the rest; default 0). Blender clears a normal bake to 0.5,0.5,1, which is
// also the flat normal, so a mask is the safer choice there. Maps of
// different sizes, or no texel to compare, are an error (exit 3).
#include <meshtex/cli.h>
#include <meshtex/normalmap.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

using namespace meshtex;

namespace {

// Whether channel c of the texel at (x, y) of `map` is background[c] for
// every c (the last value standing for the channels past the list).
bool is_background(const Image& map, int x, int y, const std::vector<double>& background) {
    for (int c = 0; c < map.channels; ++c)
        if (map.at(x, y, c) != background[std::min(size_t(c), background.size() - 1)]) return false;
    return true;
}

// The texels to compare, row-major: the mask's, or both maps' non-background ones.
std::vector<bool> compared_texels(const Image& a, const Image& b, const std::optional<Image>& mask,
                                  const std::vector<double>& background) {
    std::vector<bool> chosen(size_t(a.width) * a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            chosen[size_t(y) * a.width + x] =
                mask ? mask->at(x, y, 0) != 0
                     : !is_background(a, x, y, background) && !is_background(b, x, y, background);
    return chosen;
}

// Degrees between two unit vectors; atan2 keeps small angles exact.
double degrees_between(Vec3 u, Vec3 v) {
    return std::atan2(length(cross(u, v)), dot(u, v)) * 180 / std::numbers::pi;
}

// The value at fraction q (0..1) of sorted `values`, nearest rank.
double quantile(std::vector<double>& values, double q) {
    const size_t k = std::min(values.size() - 1, size_t(q * double(values.size())));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

void compare_normals(const Image& a, const Image& b, const std::vector<bool>& chosen) {
    std::vector<double> angles;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (chosen[size_t(y) * a.width + x])
                angles.push_back(degrees_between(normalmap::decode_normal(a, x, y), normalmap::decode_normal(b, x, y)));
    double sum = 0;
    for (double d : angles) sum += d;
    const double mean = sum / double(angles.size());
    const double largest = *std::max_element(angles.begin(), angles.end());
    const double p95 = quantile(angles, 0.95);
    const double median = quantile(angles, 0.5);
    fmt::print("{{\"texels\": {}, \"median_degrees\": {:.6g}, \"mean_degrees\": {:.6g}, \"p95_degrees\": {:.6g}, "
               "\"max_degrees\": {:.6g}}}\n", angles.size(), median, mean, p95, largest);
}

void compare_scalars(const Image& a, const Image& b, const std::vector<bool>& chosen) {
    size_t texels = 0;
    double squares = 0, sum = 0, largest = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!chosen[size_t(y) * a.width + x]) continue;
            const double d = double(a.at(x, y, 0)) - b.at(x, y, 0);
            ++texels;
            squares += d * d;
            sum += d;
            largest = std::max(largest, std::abs(d));
        }
    fmt::print("{{\"texels\": {}, \"rms\": {:.6g}, \"max\": {:.6g}, \"mean_difference\": {:.6g}}}\n", texels,
               std::sqrt(squares / double(texels)), largest, sum / double(texels));
}

}  // namespace

int main(int argc, char** argv) {
    cli::Program program("meshtex-bench-normal-compare",
                         "Angles between two normal maps, or differences of two scalar maps");
    std::string kind, a_path, b_path, mask_path;
    std::vector<double> background{0};
    program.app().add_option("KIND", kind)->required()->check(CLI::IsMember({"normal", "scalar"}));
    program.app().add_option("A", a_path)->required();
    program.app().add_option("B", b_path)->required();
    program.app().add_option("--mask", mask_path, "Compare where this image's first channel is not 0");
    program.app()
        .add_option("--background", background, "Without a mask: skip texels whose channels equal these values")
        ->delimiter(',');
    return program.run(argc, argv, [&] {
        const Image a = program.read_image(a_path), b = program.read_image(b_path);
        const size_t need = kind == "normal" ? 3 : 1;
        for (const auto& [image, path] : {std::pair{&a, a_path}, std::pair{&b, b_path}})
            if (size_t(image->channels) < need)
                throw Error(ExitStatus::InvalidInput, path, fmt::format("fewer than {} channels", need));
        if (a.width != b.width || a.height != b.height)
            throw Error(ExitStatus::InvalidInput, b_path, fmt::format("{}x{}, not the {}x{} of {}", b.width, b.height,
                                                                      a.width, a.height, a_path));
        std::optional<Image> mask;
        if (!mask_path.empty()) {
            mask = program.read_image(mask_path);
            if (mask->width != a.width || mask->height != a.height)
                throw Error(ExitStatus::InvalidInput, mask_path, fmt::format("{}x{}, not the maps' {}x{}", mask->width,
                                                                             mask->height, a.width, a.height));
        }
        const std::vector<bool> chosen = compared_texels(a, b, mask, background);
        if (std::find(chosen.begin(), chosen.end(), true) == chosen.end())
            throw Error(ExitStatus::InvalidInput, mask_path.empty() ? a_path : mask_path, "no texel to compare");
        if (kind == "normal")
            compare_normals(a, b, chosen);
        else
            compare_scalars(a, b, chosen);
        return 0;
    });
}
