// Seeds for every fuzz target, written by meshtex's writers; the two PNG
// layouts the writer never produces (Adam7 interlacing, a palette with
// transparency) are assembled here from zlib, as any other encoder's files
// would be, because they reach the two decoders besides our own (libspng
// and OpenImageIO).
#include "seed_corpus.h"

#include "../fixtures/cubes.h"

#include <zlib.h>

#include <array>
#include <stdexcept>

namespace meshtex::fuzz {

namespace {

// The seamed unit cube of six quads with 13 UVs and one normal per face,
// plus two creased edges and a sharp corner: every channel the mesh formats
// hold.
Mesh quad_cube() {
    Mesh m = testing::seamed_quad_cube();
    m.creases = {{0, 1, 2.5}, {1, 2, 10}};
    m.corners = {{6, 3}};
    return m;
}

// The cube in triangles, with a tangent per face and a second UV set: what
// glTF and the binary formats hold beyond the quads.
Mesh triangle_cube() {
    Mesh m = quad_cube();
    m.creases.clear();
    m.corners.clear();
    triangulate(m);
    for (size_t f = 0; f < m.face_count(); ++f) {
        m.tangent.values.insert(m.tangent.values.end(), {1, 0, 0, f % 2 ? -1.0 : 1.0});
        for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) m.tangent.indices.push_back(uint32_t(f));
    }
    Channel lightmap{2, {}, {}};
    for (size_t v = 0; v < m.vertex_count(); ++v)
        lightmap.values.insert(lightmap.values.end(), {m.positions[v].x * 0.5, m.positions[v].y * 0.5});
    lightmap.indices = m.face_vertices;
    m.extra_uvs.push_back(lightmap);
    return m;
}

// A w x h image of `channels` whose samples differ from pixel to pixel, so
// every PNG filter type is chosen somewhere and nothing compresses away.
Image pattern(int w, int h, int channels) {
    Image image(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) image.at(x, y, c) = float((x * 37 + y * 11 + c * 71) % 256) / 255;
    return image;
}

std::string encoded(const Image& image, const std::string& name, PixelType type, const std::string& color_space = "",
                    int png_level = kDefaultPngLevel) {
    ImageWriteOptions options;
    options.type = type;
    options.color_space = color_space;
    options.png_level = png_level;
    return write_image(image, name, options);
}

std::string be32(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string png_chunk(const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()));
    return be32(uint32_t(data.size())) + body + be32(uint32_t(crc));
}

std::string zlib_stream(const std::string& raw) {
    uLongf size = compressBound(uLong(raw.size()));
    std::string out(size, '\0');
    compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
              uLong(raw.size()), 9);
    out.resize(size);
    return out;
}

std::string png_file(uint32_t w, uint32_t h, int bits, int colour_type, int interlace, const std::string& extra_chunks,
                     const std::string& raw_scanlines) {
    const std::string ihdr = be32(w) + be32(h) + char(bits) + char(colour_type) + '\0' + '\0' + char(interlace);
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + extra_chunks +
           png_chunk("IDAT", zlib_stream(raw_scanlines)) + png_chunk("IEND", "");
}

// An Adam7-interlaced PNG (PNG spec, 8.2): the seven passes' reduced images
// one after another, every row filtered None. Our decoder hands these to
// libspng.
std::string interlaced_png(uint32_t w, uint32_t h, int bits, int colour_type, int samples) {
    struct Pass { uint32_t x0, y0, dx, dy; };
    constexpr std::array<Pass, 7> passes{{{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                          {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}}};
    const int bytes_per_pixel = samples * bits / 8;
    std::string raw;
    for (const Pass& p : passes) {
        if (p.x0 >= w || p.y0 >= h) continue;   // an empty pass has no rows, not even filter bytes
        for (uint32_t y = p.y0; y < h; y += p.dy) {
            raw += '\0';
            for (uint32_t x = p.x0; x < w; x += p.dx)
                for (int b = 0; b < bytes_per_pixel; ++b) raw += char(x * 29 + y * 13 + b * 7);
        }
    }
    return png_file(w, h, bits, colour_type, 1, "", raw);
}

// A 3 x 2 palette PNG of 4 bits with a tRNS chunk: a layout our decoder
// leaves to OpenImageIO.
std::string palette_png() {
    const std::string plte("\xff\x00\x00\x00\xff\x00\x00\x00\xff\x80\x80\x80", 12);
    const std::string trns("\xff\x80\x00", 3);
    const std::string raw("\x00\x01\x23\x00\x32\x10", 6);   // two rows: filter byte, 3 pixels of 4 bits
    return png_file(3, 2, 4, 3, 0, png_chunk("PLTE", plte) + png_chunk("tRNS", trns), raw);
}

std::vector<std::string> png_seeds() {
    std::vector<std::string> seeds;
    for (PixelType type : {PixelType::UInt8, PixelType::UInt16})
        for (int channels = 1; channels <= 4; ++channels)
            seeds.push_back(encoded(pattern(7, 5, channels), "seed.png", type));
    seeds.push_back(encoded(pattern(9, 4, 3), "seed.png", PixelType::UInt8, "sRGB"));
    seeds.push_back(encoded(pattern(9, 4, 1), "seed.png", PixelType::UInt16, "linear", 0));   // stored blocks
    ImageWriteOptions text;
    text.attributes = {{"meshtex:height-range", "0 2.5"}};
    seeds.push_back(write_image(pattern(4, 4, 2), "seed.png", text));
    // Two bands (png_write.cpp cuts 512 KiB of rows per band), so the bands
    // chunk and the parallel decoder see mutations too.
    seeds.push_back(encoded(pattern(512, 520, 1), "seed.png", PixelType::UInt16, "", 1));
    seeds.push_back(interlaced_png(7, 5, 8, 2, 3));
    seeds.push_back(interlaced_png(5, 9, 16, 0, 1));
    seeds.push_back(palette_png());
    return seeds;
}

// The formats OpenImageIO reads for us (read_image sends it all but PNG).
std::vector<std::string> oiio_image_seeds() {
    return {encoded(pattern(7, 5, 3), "seed.exr", PixelType::Half),
            encoded(pattern(5, 3, 1), "seed.exr", PixelType::Float),
            encoded(pattern(7, 5, 3), "seed.tif", PixelType::UInt8),
            encoded(pattern(5, 3, 4), "seed.tif", PixelType::UInt16),
            encoded(pattern(5, 3, 1), "seed.tif", PixelType::Float),
            encoded(pattern(8, 8, 3), "seed.jpg", PixelType::UInt8),
            encoded(pattern(8, 8, 1), "seed.jpg", PixelType::UInt8)};
}

// The cube with two materials: textures in both OBJ (.mtl map_ statements)
// and glTF (embedded images), real PNG bytes so a reader that decodes them
// gets a valid image.
Mesh textured_cube() {
    Mesh mesh = quad_cube();
    const std::string albedo = encoded(pattern(4, 4, 3), "albedo.png", PixelType::UInt8, "sRGB");
    const std::string normal = encoded(pattern(4, 4, 3), "normal.png", PixelType::UInt8);
    Material painted;
    painted.name = "painted";
    painted.base_color_factor = {0.5, 0.25, 1, 0.75};
    painted.base_color_texture = TextureRef{{"albedo.png", albedo, "image/png"}, {}, 0};
    painted.base_color_texture->sampler = {TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat,
                                           TextureFilter::Nearest, TextureFilter::LinearMipmapLinear};
    painted.normal_texture = TextureRef{{"normal.png", normal, "image/png"}, {}, 0};
    painted.normal_scale = 0.5;
    painted.alpha_mode = AlphaMode::Blend;
    Material glowing;
    glowing.name = "glowing";
    glowing.emissive_factor = {1, 0.5, 0.25};
    glowing.emissive_strength = 4;
    glowing.alpha_mode = AlphaMode::Mask;
    glowing.alpha_cutoff = 0.25;
    glowing.double_sided = true;
    mesh.materials = {painted, glowing};
    mesh.face_material = {0, 0, 0, 1, 1, 1};
    return mesh;
}

std::string written(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options = {}) {
    Diagnostics ignored;   // dropped channels: the seeds are what the format holds
    return write_mesh(mesh, format, options, ignored);
}

MeshWriteOptions ascii() {
    MeshWriteOptions options;
    options.ascii = true;
    return options;
}

std::vector<std::string> draco_seeds() {
    MeshWriteOptions lossless, ordered, in_glb;
    lossless.draco = {0, 0, 0, 0, 10, false, false};
    ordered.draco.preserve_order = true;
    in_glb.draco.gltf_extension = true;
    return {written(quad_cube(), MeshFormat::Drc), written(triangle_cube(), MeshFormat::Drc, lossless),
            written(triangle_cube(), MeshFormat::Drc, ordered), written(textured_cube(), MeshFormat::Glb, in_glb)};
}

std::vector<std::string> gltf_seeds(MeshFormat format) {
    MeshWriteOptions meshopt, meshopt_ordered;
    meshopt.meshopt.enabled = true;
    meshopt_ordered.meshopt = {true, 12, 10, 8, true};
    return {written(textured_cube(), format), written(triangle_cube(), format),
            written(triangle_cube(), format, meshopt), written(quad_cube(), format, meshopt_ordered)};
}

std::vector<std::string> mesh_seeds(MeshFormat format) {
    return {written(quad_cube(), format), written(triangle_cube(), format)};
}

std::vector<std::string> profile_seeds() {
    return {"# radius height\n0 0\n1 0\n1 1\n0.5 2\n",
            "0.0,0.0\n  1.5 , 0.25\r\n2e-1\t3.5 # a comment\n\n0 4\n"};
}

}  // namespace

std::span<const std::string_view> target_names() {
    static constexpr std::string_view names[] = {"obj", "mtl", "ply", "off", "stl", "om",
                                                 "drc", "gltf", "glb", "png", "image", "profile"};
    return names;
}

MeshFiles textured_obj() {
    MeshWriteOptions options;
    options.file_name = "cube.obj";
    Diagnostics ignored;
    return write_mesh_files(textured_cube(), MeshFormat::Obj, options, ignored);
}

std::vector<std::string> seed_corpus(std::string_view target) {
    if (target == "obj") return {textured_obj().bytes, written(quad_cube(), MeshFormat::Obj)};
    if (target == "mtl") {
        std::vector<std::string> seeds;
        for (const SideFile& file : textured_obj().side_files)
            if (file.name.ends_with(".mtl")) seeds.push_back(file.bytes);
        return seeds;
    }
    if (target == "ply") {
        MeshWriteOptions face_uvs;
        face_uvs.ply_face_uvs = true;
        return {written(quad_cube(), MeshFormat::Ply), written(quad_cube(), MeshFormat::Ply, ascii()),
                written(triangle_cube(), MeshFormat::Ply, face_uvs)};
    }
    if (target == "off") return mesh_seeds(MeshFormat::Off);
    if (target == "stl") return {written(triangle_cube(), MeshFormat::Stl), written(triangle_cube(), MeshFormat::Stl, ascii())};
    if (target == "om") return mesh_seeds(MeshFormat::Om);
    if (target == "drc") return draco_seeds();
    if (target == "gltf") return gltf_seeds(MeshFormat::Gltf);
    if (target == "glb") return gltf_seeds(MeshFormat::Glb);
    if (target == "png") return png_seeds();
    if (target == "image") return oiio_image_seeds();
    if (target == "profile") return profile_seeds();
    throw std::invalid_argument("no fuzz target named '" + std::string(target) + "'");
}

}  // namespace meshtex::fuzz
