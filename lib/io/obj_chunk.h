// Internal to the io module: the statements of one piece of an OBJ file
// (text_chunks.h). obj_reader.cpp reads a file in two passes over its
// pieces, each on all threads: count_obj_chunk counts what every piece
// adds, so that a running sum of the counts says where each piece's
// elements go in the mesh; parse_obj_chunk then parses each piece straight
// into its place. Both passes read statements with the same code, so they
// consume every line alike (continued lines, comments, skipped statements);
// the first converts no numbers, writes nothing and skips the tokens of v,
// vt and vn lines that no backslash continues, so it costs a quarter of
// the second. What only the whole file decides (materials numbered in
// order of first use, indices beyond the elements read so far, material
// libraries) each piece collects in an ObjChunk, joined in file order.
#pragma once

#include <meshtex/io.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::io {

// A corner without a vt or vn; in a piece's face uses, a face before the
// piece's first usemtl.
constexpr uint32_t kMissing = UINT32_MAX;

enum class Element { Position, Uv, Normal };
constexpr Element kElements[] = {Element::Position, Element::Uv, Element::Normal};

// "vertex", "texture coordinate", "normal", as error messages name them.
const char* element_name(Element e);

// What statements add to a file: those of a piece, or of all the pieces
// before one.
struct ObjCounts {
    size_t elements[3] = {};         // v, vt, vn, by Element
    size_t faces = 0, corners = 0;   // of the faces kept (3 corners or more)
    size_t line_ends = 0;            // '\n' characters
    bool named[3] = {};              // by Element (vt, vn): a corner names one
    bool usemtl = false;

    void add(const ObjCounts& more);
    friend bool operator==(const ObjCounts&, const ObjCounts&) = default;
};

// Counts the statements of `text`, whole lines of an OBJ file
// (split_at_line_ends), as parse_obj_chunk reads them. The counts of a
// piece in error may be short: parsing it then throws.
ObjCounts count_obj_chunk(std::string_view text, const MeshReadOptions& options);

// The file's arrays, sized for the counts of every piece, into which
// parse_obj_chunk writes.
struct ObjArrays {
    std::vector<Vec3>& positions;
    std::vector<double>& uvs;            // 2 per value
    std::vector<double>& normals;        // 3 per value
    std::vector<uint32_t>& face_offsets;
    // Per corner, by Element: face vertices; vt and vn indices (kMissing
    // where a corner has none), or null when no corner names one.
    std::vector<uint32_t>* indices[3];
    // Per face, or null without usemtl: an index into the piece's
    // ObjChunk::materials, kMissing before the piece's first usemtl.
    std::vector<uint32_t>* face_use;
};

// The largest of some indices and the first line that holds it.
struct LargestIndex {
    uint64_t index = 0;
    size_t line = 0;
};

// Counts occurrences per name for "skipped N 'name' ..." warnings, in name
// order so the diagnostics are deterministic.
using NameCounts = std::map<std::string, size_t, std::less<>>;

// What a piece's statements add beyond its elements.
struct ObjChunk {
    std::vector<std::string> materials;   // usemtl names, in order of first use in the piece
    uint32_t current_use = kMissing;      // in use at the piece's end, as in ObjArrays::face_use
    std::vector<std::string> libraries;   // mtllib names, in order
    std::vector<EdgeCrease> creases;
    std::vector<VertexCorner> corners;
    // Per Element, the largest positive index (1-based, as in the file),
    // which the whole file must hold.
    LargestIndex largest[3];
    LargestIndex largest_tag_vertex;      // the largest tag vertex + 1
    NameCounts skipped_statements, skipped_tags;
    size_t coloured_vertices = 0, short_faces = 0;
    // By Element (vt, vn): reading the file in one pass, the per-corner
    // array would start in this piece: at a kept face's corner that names
    // one, or at a dropped face's (fewer than 3 corners) after kept ones.
    bool starts_indices[3] = {};
};

// Parses `text`, whole lines of an OBJ file of which `before` counts the
// lines and statements before, into `arrays` at the places `before` says,
// and what else it holds into `chunk`. Relative indices and every error
// are those of reading the whole file in one pass, except indices beyond
// the elements read so far (ObjChunk::largest), which only the whole file
// can judge. Returns what the piece adds, which is what count_obj_chunk
// counted. Throws Error(InvalidInput, options.name, what, "line N") at the
// first error, `chunk` then holding the statements before it; the arrays
// are then written only within the piece's places.
ObjCounts parse_obj_chunk(std::string_view text, const ObjCounts& before, const ObjArrays& arrays,
                          const MeshReadOptions& options, ObjChunk& chunk);

}  // namespace meshtex::io
