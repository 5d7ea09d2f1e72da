// meshtex io: mesh and image files. Readers take the whole file as bytes
// (slurped from a file or a pipe, so no reader ever seeks or hangs), sniff and
// validate it, and either return a mesh that satisfies find_mesh_defect() or
// throw Error(InvalidInput) naming the file and where it went wrong. Writers
// return the file's bytes; the cli module commits them atomically.
#pragma once

#include <meshtex/core.h>
#include <meshtex/image_rows.h>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace meshtex {

enum class MeshFormat { Obj, Ply, Off, Stl, Om, Drc, Gltf, Glb };

// What a format can hold. write_mesh drops what the target cannot hold
// (polygons, uv, normals, tangents, creases; with a warning each) before
// calling the format's writer, so writers never have to decide that
// themselves; the other fields describe what the writers do themselves, and
// warn or note about.
struct FormatCapabilities {
    bool polygons;           // faces of more than 3 corners (else triangulated)
    bool uv, normals, tangents;
    bool creases;            // edge creases and vertex corners
    bool uv_seams;           // UVs per corner: a seam costs no vertex split
    bool normal_seams;       // normals per corner: a hard edge costs no vertex split
    bool isolated_vertices;  // vertices no face uses are kept
    bool float64;            // values stored as doubles, so round trips are exact
    bool uv_sets;            // UV sets after the first (Mesh::extra_uvs)
};

// One entry of the mesh format registry (lib/io/format_registry.cpp), which
// the name lookups, detection, read_mesh and write_mesh below, the programs'
// --input-format / --output-format and meshtex-convert --list-formats read.
struct MeshFormatInfo {
    MeshFormat format;
    const char* name;                           // "obj": what --output-format and reports say
    std::vector<std::string_view> extensions;   // lower case, no dot; name first ("stl", "stla", "stlb")
    const char* title;                          // "OBJ", "DRC (Draco)": for help texts
    FormatCapabilities holds;
    // Stores values in fewer bits than the doubles they came from (float32,
    // Draco's quantization), so writing changes them.
    bool lossy() const { return !holds.float64; }
};

// Every mesh format meshtex reads and writes, in MeshFormat order.
std::span<const MeshFormatInfo> mesh_formats();
const MeshFormatInfo& mesh_format_info(MeshFormat format);

// "obj", "ply", ...; the lower-case extension without the dot.
const char* mesh_format_name(MeshFormat format);
// From a name as given to --input-format / --output-format, or any of a
// format's extensions (case-insensitive).
std::optional<MeshFormat> mesh_format_from_name(std::string_view name);
// From a path's extension (case-insensitive); nullopt for none or unknown.
std::optional<MeshFormat> mesh_format_from_path(std::string_view path);
// From the content's first bytes: PLY, OFF, OM, DRC, GLB and glTF JSON have
// magic; binary STL is recognised by its size (84 + 50 n), ASCII STL by
// "solid" followed by "facet"; OBJ by its statements. nullopt if unknown.
std::optional<MeshFormat> sniff_mesh_format(std::string_view bytes);

// Picks the format of input `bytes` named `path`: the declared format if
// given, else the sniffed content (a PLY named .obj is read as PLY, as
// OpenImageIO does for images), else the extension. Throws
// Error(Unsupported) when none of them names a format meshtex reads.
MeshFormat detect_mesh_format(std::string_view bytes, std::string_view path,
                              std::optional<MeshFormat> declared);

FormatCapabilities mesh_format_capabilities(MeshFormat format);
// The names of the capabilities `holds` has, in the struct's order:
// "polygons", "uv", "normals", "tangents", "creases", "uv-seams",
// "normal-seams", "isolated-vertices", "float64" (meshtex-convert --list-formats).
std::vector<std::string_view> capability_names(const FormatCapabilities& holds);

struct MeshReadOptions {
    // Name used in error messages ("-" for standard input).
    std::string name;
    // Loads a file a mesh refers to (a glTF's external buffer or image, an
    // OBJ's .mtl and texture images) by its URI, relative to the mesh; the
    // cli records it for depfiles. Unset: external buffers are
    // Error(Unsupported), and images and .mtl files are not loaded (images
    // keep their uri only, an OBJ's materials are dropped with a warning).
    std::function<std::string(const std::string& uri)> load_resource;
    // Progress in bytes parsed (OBJ, PLY and OM; the other readers report
    // the end only, and a program shows their time while they run).
    ProgressSink progress{};
};

// Parses `bytes` as `format`. Throws Error(InvalidInput) on any defect, with
// a location; Error(Unsupported) for valid files using features meshtex does
// not read (e.g. a glTF with sparse accessors). Warnings (skipped statements,
// faces the reader had to change) go to `diag`. Never allocates more than a
// small multiple of bytes.size(), whatever counts a header claims.
Mesh read_mesh(std::string_view bytes, MeshFormat format, const MeshReadOptions& options,
               Diagnostics& diag);

struct DracoOptions {
    // Quantization bits per attribute, 0 = lossless (no quantization).
    int position_bits = 11, uv_bits = 10, normal_bits = 8, tangent_bits = 8;
    int compression_level = 7;        // 0..10, as draco_encoder's -cl
    bool preserve_order = false;      // sequential encoding: keeps face order
    // glTF and GLB outputs: compress the primitive with
    // KHR_draco_mesh_compression (required: no uncompressed fallback).
    bool gltf_extension = false;
};

// glTF and GLB: EXT_meshopt_compression with KHR_mesh_quantization, as
// gltfpack -c writes them. Positions become unsigned integers on a uniform
// grid whose offset and step are the node's translation and scale; normals
// and tangents octahedral-filtered signed integers; UVs in [0, 1]
// normalized unsigned integers (others stay float: their dequantisation
// would need a material's KHR_texture_transform). The files require both
// extensions: there is no uncompressed fallback, so a reader without
// EXT_meshopt_compression refuses the file rather than drawing nothing.
// Bit counts as gltfpack's -vp, -vt, -vn; out of range is Error(Usage).
struct MeshoptOptions {
    bool enabled = false;
    int position_bits = 14;  // 1..16
    int uv_bits = 12;        // 1..16
    int normal_bits = 8;     // 2..16, normals and tangents
    // Keep face and corner order (the INDICES codec) instead of reordering
    // triangles for the vertex cache and compressing them as TRIANGLES,
    // which also rotates corners; as DracoOptions::preserve_order.
    bool preserve_order = false;
};

struct MeshWriteOptions {
    bool ascii = false;               // PLY and STL: ASCII instead of binary
    // PLY: UVs in MeshLab's per-face `texcoord` lists, corner by corner,
    // instead of per vertex (`s t`) with vertices split at UV seams. meshtex
    // reads them back; Blender 3.4 and assimp do not read them per corner,
    // and OpenMesh 9 drops faces on them.
    bool ply_face_uvs = false;
    DracoOptions draco;
    MeshoptOptions meshopt;           // glTF and GLB only
    std::string generator = "meshtex";  // written where a format has a field for it
    // The output's file name without its directory ("cube.obj"), which names
    // the files write_mesh_files puts beside it ("cube.mtl", "cube.bin") and
    // which the mesh file refers to. "" (standard output, or a caller that
    // wants one file): nothing can go beside it, so OBJ drops its materials
    // with a warning and glTF embeds everything.
    std::string file_name;
    // .gltf: the buffer in a .bin file and the images as files beside the
    // .gltf, instead of base64 data: URIs. Needs file_name (else
    // Error(Usage)); ignored by the other formats.
    bool external = false;
    // Progress in elements written (OBJ: vertices, UVs, normals and faces;
    // other writers report the end only).
    ProgressSink progress{};
};

// A file a mesh file refers to, written beside it: an OBJ's .mtl and
// texture images, a .gltf's .bin and images.
struct SideFile {
    std::string name;    // relative to the mesh file's directory, '/'-separated
    std::string bytes;
};

// A written mesh: the mesh file's bytes and the files beside it.
struct MeshFiles {
    std::string bytes;
    std::vector<SideFile> side_files;
};

// Serialises `mesh` (which must satisfy find_mesh_defect() == "") as `format`.
// Whatever the format cannot hold is dropped or converted (polygons
// triangulated, seams split into vertices) with one warning each in `diag`.
// Deterministic: same mesh and options, same bytes. Throws
// Error(Unsupported) for a value a float32 format cannot hold (beyond
// 3.4e38), naming the vertex or channel value, and Error(InvalidInput) for a
// mesh the format cannot hold at all (Draco: every face repeats a vertex);
// these errors name no file, for the caller to name the output.
std::string write_mesh(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options,
                       Diagnostics& diag);

// As write_mesh, and the files the mesh file refers to (write_mesh writes
// as if options.file_name were ""): OBJ writes its materials to an .mtl
// named for options.file_name and the embedded texture images beside it;
// .gltf with options.external a .bin and the images. Materials go to OBJ,
// glTF and GLB; the other formats drop them with a warning. Images with a
// uri keep its name beside the output (when it is a plain relative path),
// others are named for the output, material and slot.
MeshFiles write_mesh_files(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options,
                           Diagnostics& diag);

// The largest position and UV differences between two meshes with the same
// corners in the same order (or, when faces were reordered, matched by
// nearest corner): used to report Draco's quantization error. The UV
// difference is the largest over the UV sets both meshes have. `progress`
// counts corners grouped and positions matched (a few seconds for millions
// of faces); meshes of the same corners take one step.
struct MeshDifference {
    double max_position_error = 0;
    double max_uv_error = 0;
    double max_normal_error = 0;
    bool topology_matches = false;
};
MeshDifference compare_meshes(const Mesh& reference, const Mesh& other, const ProgressSink& progress = {});

// ---------------------------------------------------------------------------
// Packing a finished asset (meshtex-pack): images as glTF holds them, and
// one material bound to a whole mesh.

// The image file `path` (its `bytes`) for a material texture: PNG and JPEG,
// glTF's core image types, byte for byte, with uri the file's base name.
// Other formats are refused with Error(Unsupported, path): converting a
// float EXR or TIFF to PNG means choosing a transfer function and a bit
// depth that only the user knows (sRGB for colour, 16 bits for data).
ImageSource texture_image_from_file(std::string bytes, const std::string& path);

// A normal map baked with green pointing down (DirectX, Y-) turned into
// glTF's Y+ (OpenGL) orientation: green inverted (g' = 1 - g), re-encoded as
// PNG at the source's bit depth (8 or 16) and deflate level `png_level`
// (ImageWriteOptions::png_level), uri "<stem>_y-up.png" so the original is
// never overwritten. Decodes through the image codec; throws its
// Error(InvalidInput) for undecodable bytes. Cost: O(pixels).
ImageSource flip_normal_green(const ImageSource& image, int png_level);

// Checks `material`'s factors against glTF's ranges (colour factors and
// metallic, roughness in [0, 1], emissive strength >= 0, alpha cutoff >= 0,
// normal scale finite, occlusion strength in [0, 1]); throws Error(Usage)
// naming the Material field.
void check_material(const Material& material);

// Makes `material` the only material of `mesh`, bound to every face. A mesh
// without UVs cannot show textures: Error(InvalidInput, name) when the
// material binds one. Tangents only serve a normal map: without one the
// mesh's tangents are dropped (with a note), so no viewer or validator
// meets unused tangents. Tangents for a normal map are the caller's
// (normalmap::mikktspace_tangents). Cost: O(faces).
void bind_material(Mesh& mesh, const Material& material, const std::string& name, Diagnostics& diag);

// ---------------------------------------------------------------------------
// Profiles (meshtex-revolve): one "radius height" pair per line, separated by
// whitespace and/or one comma; '#' starts a comment; blank lines are skipped.
// Throws Error(InvalidInput, name, what, "line N") for anything else,
// including non-finite numbers. Range checks (negative radius, too few
// points) are the caller's.
std::vector<Vec2> read_profile(std::string_view text, const std::string& name);

// ---------------------------------------------------------------------------
// Images, through OpenImageIO. Pixels are read as float without any colour
// conversion (height and normal maps are data).

// What the file stored, before the conversion to float.
struct ImageSourceFormat {
    int bits = 0;              // per channel: 8, 16, 32 ...
    bool floating = false;     // half or float samples
    // OpenImageIO's oiio:ColorSpace (for a PNG "sRGB" even when untagged).
    std::string color_space;
    // The file declares sRGB-encoded samples: for a PNG an sRGB, iCCP or
    // non-linear gAMA chunk; for other formats oiio:ColorSpace is "sRGB".
    bool srgb_tagged = false;
};

// Whether a path names an image by its extension (png, exr, tif, tiff, jpg,
// jpeg, hdr, pfm, tga, bmp, ppm, pgm; case-insensitive), as opposed to a mesh.
bool is_image_path(std::string_view path);
// The lower-case extension of a path's file name without the dot ("tiff"
// given as "tif"), or "" when it has none.
std::string image_extension(std::string_view path);

// Loads image support (OpenImageIO, from the codec module beside the
// program) now rather than at the first read_image or write_image. Programs
// that read images from parallel loops call it first, on the main thread, so
// the libraries' initialisers do not run on a worker. Throws
// Error(Unsupported) when the module cannot be loaded.
void load_image_support();

// Reads an image held in memory; the content decides the format. PNG of 8
// or 16 bits without palette or tRNS is decoded by meshtex's own PNG
// decoder (libdeflate; libspng for interlaced files), without loading
// OpenImageIO, on all cores for a PNG written by write_image in bands; the
// rest by OpenImageIO. `name` carries the
// extension hint and is used in errors. `source`, when given, receives the stored sample format (so a
// program can warn that an 8-bit height map bands). `progress` counts
// decoded rows (as OpenImageIO's readers report them for other formats).
// Throws Error(InvalidInput) for unreadable data.
Image read_image(std::string_view bytes, const std::string& name, ImageSourceFormat* source = nullptr,
                 const ProgressSink& progress = {});

enum class PixelType { UInt8, UInt16, Half, Float };
// The pixel type a `bits`-deep file of `format` (an image_extension) is
// written with: png 8 or 16 (integers), exr 16 (half) or 32 (float), tif 8,
// 16 or 32. Throws Error(Usage) naming what fits, `what` naming the image
// ("a normal map") when the format is none of these.
PixelType pixel_type_for_bits(const std::string& format, int bits, std::string_view what);

// The PNG deflate level programs write at unless told (--png-level):
// libdeflate's level 2, chosen from tests/bench/png.sh's size/time table.
inline constexpr int kDefaultPngLevel = 2;

struct ImageWriteOptions {
    PixelType type = PixelType::UInt8;
    // Tag written as oiio:ColorSpace; data maps should say "Raw"/"linear".
    std::string color_space;
    // PNG only: libdeflate's level, 0 (stored) to 12 (smallest, slowest).
    int png_level = kDefaultPngLevel;
    // Encoded rows (as OpenImageIO's writers report them for other formats).
    ProgressSink progress{};
    // Text key/value pairs written with the image (a height map's world-unit
    // range, say), bytes as given: same input, same bytes. PNG: one tEXt
    // chunk per pair, in this order, before the image data. Other formats:
    // string attributes on OpenImageIO's ImageSpec; EXR stores each as a
    // header attribute (sorted by name, as EXR headers are), formats without
    // free-form metadata (TIFF, JPEG) keep only the names their writer knows.
    // Every key follows PNG's tEXt keyword rules, whatever the format: 1-79
    // printable Latin-1 characters (32-126, 161-255), no leading, trailing or
    // double space; not given twice; not in OpenImageIO's own "oiio:"
    // namespace (the colour space is `color_space`). OpenImageIO gives some
    // names meaning (compression, a format prefix such as "png:" in an EXR),
    // so prefer a prefix of your own ("meshtex:"). PNG reads text as Latin-1,
    // EXR as UTF-8: keep values ASCII to read the same everywhere. A value
    // holds no NUL.
    std::vector<std::pair<std::string, std::string>> attributes{};
};

// Encodes `image` in the format `name`'s extension names (png, exr, tif,
// ...). Values are clamped to [0, 1] for integer types and rounded to
// nearest. No timestamps or software tags: same image, same bytes, for any
// thread count. PNG of 1-4 channels goes through meshtex's own encoder
// (rows filtered per row, deflated with libdeflate in fixed bands on all
// cores); everything else through OpenImageIO. Throws Error(Usage) naming
// ImageWriteOptions::png_level outside 0-12 or an
// ImageWriteOptions::attributes pair breaking its rules, Error(Unsupported)
// for a format/type combination that cannot be written.
std::string write_image(const Image& image, const std::string& name, const ImageWriteOptions& options);

// The same bytes as write_image(to_image(rows), ...), from rows asked for a
// band at a time: PNG asks for each band as it deflates it, so the whole
// float image never exists; other formats gather it first.
std::string write_image(const ImageRows& rows, const std::string& name, const ImageWriteOptions& options);

}  // namespace meshtex
