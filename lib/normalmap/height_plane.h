// Internal: the height channel both modes read, checked once: one
// contiguous row-major plane (the image's own pixels when it has a single
// channel, else a copy).
#pragma once

#include <meshtex/normalmap.h>

#include <string>
#include <vector>

namespace meshtex::normalmap {

class HeightPlane {
public:
    // Error(InvalidInput, name) for an empty image or a non-finite height
    // (naming the first texel, in row order); Error(Usage, name) for a
    // channel the image lacks.
    HeightPlane(const Image& image, int channel, const std::string& name);
    HeightPlane(const HeightPlane&) = delete;
    HeightPlane& operator=(const HeightPlane&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    const float* row(int y) const { return data_ + size_t(y) * size_t(width_); }
    float at(int x, int y) const { return row(y)[x]; }

private:
    int width_, height_;
    std::vector<float> copy_;
    const float* data_;
};

}  // namespace meshtex::normalmap
