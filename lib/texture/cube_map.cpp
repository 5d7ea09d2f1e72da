// Cube maps: face selection and face coordinates per the table of
// ARB_texture_cube_map (OpenGL 4.6 section 8.13, Vulkan "Cube Map Face
// Selection and Transformations"), cross layouts, and filtered lookups with
// the derivatives carried onto the face.
#include <meshtex/texture.h>

#include <cassert>
#include <cmath>
#include <string>

namespace meshtex::texture {

namespace {

// One row of the table: sc = sc_sign * r[sc_axis], tc = tc_sign * r[tc_axis],
// ma = r[ma_axis].
struct FaceAxes {
    int sc_axis, sc_sign, tc_axis, tc_sign, ma_axis;
};
constexpr FaceAxes kFaceAxes[6] = {
    {2, -1, 1, -1, 0},   // +x: sc = -z, tc = -y
    {2, +1, 1, -1, 0},   // -x: sc = +z, tc = -y
    {0, +1, 2, +1, 1},   // +y: sc = +x, tc = +z
    {0, +1, 2, -1, 1},   // -y: sc = +x, tc = -z
    {0, +1, 1, -1, 2},   // +z: sc = +x, tc = -y
    {0, -1, 1, -1, 2},   // -z: sc = -x, tc = -y
};

double component(Vec3 v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// d(s) and d(t) for a change d of the direction r on `face`:
// s = (sc / |ma| + 1) / 2, so ds = (dsc |ma| - sc d|ma|) / (2 ma^2).
Vec2 face_derivative(CubeFace face, Vec3 r, Vec3 d) {
    const FaceAxes& a = kFaceAxes[int(face)];
    double ma = component(r, a.ma_axis), abs_ma = std::abs(ma);
    double dabs_ma = (ma < 0 ? -1 : 1) * component(d, a.ma_axis);
    double sc = a.sc_sign * component(r, a.sc_axis), dsc = a.sc_sign * component(d, a.sc_axis);
    double tc = a.tc_sign * component(r, a.tc_axis), dtc = a.tc_sign * component(d, a.tc_axis);
    double scale = 0.5 / (ma * ma);
    return {(dsc * abs_ma - sc * dabs_ma) * scale, (dtc * abs_ma - tc * dabs_ma) * scale};
}

Image copy_face(const Image& cross, int n, int column, int row, bool rotate_half_turn) {
    Image face(n, n, cross.channels, Image::Unfilled{});
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            int x = column * n + (rotate_half_turn ? n - 1 - i : i);
            int y = row * n + (rotate_half_turn ? n - 1 - j : j);
            for (int c = 0; c < cross.channels; ++c) face.at(i, j, c) = cross.at(x, y, c);
        }
    return face;
}

}  // namespace

CubeCoordinates cube_face_coordinates(Vec3 r) {
    assert(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z));
    assert(r.x != 0 || r.y != 0 || r.z != 0);
    double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    // Vulkan: "the first rule that rz wins over ry and rx, and the second
    // rule that ry wins over rx".
    CubeFace face = az >= ax && az >= ay ? (r.z < 0 ? CubeFace::NegativeZ : CubeFace::PositiveZ)
                    : ay >= ax           ? (r.y < 0 ? CubeFace::NegativeY : CubeFace::PositiveY)
                                         : (r.x < 0 ? CubeFace::NegativeX : CubeFace::PositiveX);
    const FaceAxes& a = kFaceAxes[int(face)];
    double abs_ma = std::abs(component(r, a.ma_axis));
    double sc = a.sc_sign * component(r, a.sc_axis), tc = a.tc_sign * component(r, a.tc_axis);
    return {face, 0.5 * (sc / abs_ma + 1), 0.5 * (tc / abs_ma + 1)};
}

CubeMap build_cube_map(std::span<const Image, 6> faces, const MipOptions& options) {
    const Image& first = faces[0];
    for (int f = 0; f < 6; ++f) {
        const Image& face = faces[f];
        if (face.empty() || face.width != face.height || face.width != first.width ||
            face.channels != first.channels)
            throw Error(ExitStatus::InvalidInput, "",
                        "cube map faces must be non-empty squares of one size and channel count (face " +
                            std::to_string(f) + " is " + std::to_string(face.width) + "x" +
                            std::to_string(face.height) + "x" + std::to_string(face.channels) + ", face 0 " +
                            std::to_string(first.width) + "x" + std::to_string(first.height) + "x" +
                            std::to_string(first.channels) + ")");
    }
    CubeMap map;
    for (int f = 0; f < 6; ++f) map.faces[f] = build_mipmap(faces[f], options);
    return map;
}

std::array<Image, 6> split_cube_cross(const Image& cross) {
    bool horizontal = cross.width % 4 == 0 && cross.width / 4 * 3 == cross.height;
    bool vertical = cross.height % 4 == 0 && cross.height / 4 * 3 == cross.width;
    if (cross.empty() || (!horizontal && !vertical))
        throw Error(ExitStatus::InvalidInput, "",
                    "a cube cross image must be 4n x 3n (horizontal) or 3n x 4n (vertical), not " +
                        std::to_string(cross.width) + "x" + std::to_string(cross.height));
    int n = horizontal ? cross.width / 4 : cross.width / 3;
    std::array<Image, 6> faces;
    faces[int(CubeFace::PositiveX)] = copy_face(cross, n, 2, 1, false);
    faces[int(CubeFace::NegativeX)] = copy_face(cross, n, 0, 1, false);
    faces[int(CubeFace::PositiveY)] = copy_face(cross, n, 1, 0, false);
    faces[int(CubeFace::NegativeY)] = copy_face(cross, n, 1, 2, false);
    faces[int(CubeFace::PositiveZ)] = copy_face(cross, n, 1, 1, false);
    faces[int(CubeFace::NegativeZ)] = horizontal ? copy_face(cross, n, 3, 1, false) : copy_face(cross, n, 1, 3, true);
    return faces;
}

void sample_cube(const CubeMap& map, Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy, const SampleOptions& options,
                 float* out) {
    CubeCoordinates c = cube_face_coordinates(direction);
    Vec2 dx = face_derivative(c.face, direction, ddir_dx), dy = face_derivative(c.face, direction, ddir_dy);
    SampleOptions o = options;
    o.wrap_u = o.wrap_v = Wrap::Clamp;
    // Rows count down the face, v up: v = 1 - t.
    sample(map.faces[int(c.face)], {c.s, 1 - c.t}, {dx.x, -dx.y}, {dy.x, -dy.y}, o, out);
}

}  // namespace meshtex::texture
