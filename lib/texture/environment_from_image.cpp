// Which environment an image holds, told by its aspect ratio: the layout
// policy of meshtex-render --environment.
#include <meshtex/texture.h>

#include <fmt/format.h>

namespace meshtex::texture {

std::unique_ptr<Environment> environment_from_image(const Image& image, const MipOptions& mip,
                                                    const std::string& name) {
    if (image.width == 2 * image.height) return std::make_unique<EquirectEnvironment>(build_mipmap(image, mip));
    if (4 * image.height == 3 * image.width || 3 * image.height == 4 * image.width) {
        const std::array<Image, 6> faces = split_cube_cross(image);
        return std::make_unique<CubeEnvironment>(build_cube_map(faces, mip));
    }
    throw Error(ExitStatus::InvalidInput, name,
                fmt::format("{}x{}: an environment is a 2:1 latitude-longitude map or a 4:3 or 3:4 cube cross",
                            image.width, image.height));
}

}  // namespace meshtex::texture
