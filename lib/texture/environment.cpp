// Environments backed by images: cube maps and latitude-longitude maps,
// read as RGB radiance.
#include <meshtex/texture.h>

#include <string>

namespace meshtex::texture {

namespace {

// Channels beyond this are never read, so a lookup can use a stack buffer.
constexpr int kMaxEnvironmentChannels = 16;

void check_channels(int channels) {
    if (channels < 1 || channels > kMaxEnvironmentChannels)
        throw Error(ExitStatus::InvalidInput, "",
                    "an environment map needs 1 to 16 channels, not " + std::to_string(channels));
}

Vec3 to_rgb(const float* v, int channels) {
    if (channels < 3) return {v[0], v[0], v[0]};
    return {v[0], v[1], v[2]};
}

}  // namespace

CubeEnvironment::CubeEnvironment(CubeMap map, SampleOptions options) : map_(std::move(map)), options_(options) {
    check_channels(map_.channels());
}

Vec3 CubeEnvironment::radiance(Vec3 direction) const { return radiance(direction, {}, {}); }

Vec3 CubeEnvironment::radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const {
    float v[kMaxEnvironmentChannels];
    sample_cube(map_, direction, ddir_dx, ddir_dy, options_, v);
    return to_rgb(v, map_.channels());
}

EquirectEnvironment::EquirectEnvironment(MipMap map, SampleOptions options)
    : map_(std::move(map)), options_(options) {
    check_channels(map_.channels());
}

Vec3 EquirectEnvironment::radiance(Vec3 direction) const { return radiance(direction, {}, {}); }

Vec3 EquirectEnvironment::radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const {
    float v[kMaxEnvironmentChannels];
    sample_equirect(map_, direction, ddir_dx, ddir_dy, options_, v);
    return to_rgb(v, map_.channels());
}

}  // namespace meshtex::texture
