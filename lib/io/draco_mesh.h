// Internal to the io module: the vertex-array form of a triangle mesh that
// Draco and glTF share (every vertex carries one value of each attribute, so
// a seam is a pair of vertices at one position), and its conversions to and
// from meshtex::Mesh and draco::Mesh. Used by drc.cpp and the glTF reader
// and writer.
#pragma once

#include "formats.h"

#include <draco/mesh/mesh.h>

#include <array>
#include <string>
#include <vector>

namespace meshtex::io {

// A triangle mesh with per-vertex attributes. A channel is either empty or
// holds one value per vertex.
struct VertexArrays {
    std::vector<double> positions;    // 3 per vertex
    std::vector<double> uvs;          // 2 per vertex, or empty
    std::vector<double> normals;      // 3 per vertex, or empty
    std::vector<double> tangents;     // 4 per vertex, or empty
    std::vector<std::vector<double>> extra_uvs;  // UV sets 1, 2, ...: 2 per vertex each
    std::vector<uint32_t> triangles;  // 3 vertex indices per triangle

    size_t vertex_count() const { return positions.size() / 3; }
    // Every UV set, set 0 (uvs) first.
    std::vector<std::vector<double>*> uv_sets() {
        std::vector<std::vector<double>*> sets{&uvs};
        for (std::vector<double>& set : extra_uvs) sets.push_back(&set);
        return sets;
    }
};

// The distinct (position, uv, normal, tangent, extra UV sets...) index
// tuples of a mesh's corners, numbered in order of first use: what glTF
// calls vertices and Draco points. A channel the mesh lacks has index 0 in
// every tuple. Slot 0 is the position, then corner_channels' order.
// Both arrays are written in parallel by find_corner_points, their pages
// first touched there: the allocator leaves new elements unwritten.
struct CornerPoints {
    using Indices = std::vector<uint32_t, detail::UninitializedAllocator<uint32_t>>;
    Indices point_of_corner;                // one per corner
    size_t width = 4;                       // slots per tuple: 4 + extra UV sets
    Indices tuples;                         // `width` per point

    size_t point_count() const { return tuples.size() / width; }
    uint32_t index(size_t point, size_t slot) const { return tuples[point * width + slot]; }
};
CornerPoints find_corner_points(const Mesh& mesh);

// De-indexes a triangle mesh into vertex arrays, one vertex per corner point
// (see find_corner_points). Isolated positions are not carried. O(corners).
VertexArrays split_vertices(const Mesh& mesh);

// Positions no face refers to: what split_vertices (and Draco) cannot carry.
size_t count_isolated_vertices(const Mesh& mesh);

// Rebuilds an indexed mesh: vertices with bit-identical positions become one
// position, and each channel's bit-identical values one value, all numbered
// in order of first use by the corners, so seams stay seams. Triangle
// indices must be in range. O(corners) expected (hashing).
Mesh weld_vertices(const VertexArrays& arrays);

// The attributes of a decoded Draco mesh that carry our channels; any but
// position may be null.
struct DracoAttributes {
    const draco::PointAttribute* position = nullptr;
    const draco::PointAttribute* uv = nullptr;
    const draco::PointAttribute* normal = nullptr;
    const draco::PointAttribute* tangent = nullptr;
    std::vector<const draco::PointAttribute*> extra_uvs;  // UV sets 1, 2, ...; read only beside uv
};

// The points and faces of a decoded Draco mesh as vertex arrays, values
// converted to double as stored (no UV convention applied). Every point and
// value index Draco gives is checked, since a corrupt file can produce any:
// failures are Error(InvalidInput) located at `where`.
VertexArrays vertex_arrays_from_draco(const draco::Mesh& mesh, const DracoAttributes& attributes,
                                      const MeshReadOptions& options, const std::string& where);

// Encodes a Draco mesh with `options` (quantization bits, compression
// level, sequential encoding when preserve_order), as write_drc does.
// `encoded_points`, when given, receives the number of points a decoder
// will produce (what glTF's accessors must count). Error(Usage) for options
// out of range, Error(OutputFailed) when Draco fails. Deterministic.
std::string encode_draco(const draco::Mesh& mesh, const DracoOptions& options, size_t* encoded_points);

// Draco has no tangent semantic (TANGENT exists only in transcoder builds and
// older decoders do not know it): tangents travel as a 4-component GENERIC
// attribute whose metadata entry "name" holds this value.
inline constexpr const char* kDracoTangentName = "TANGENT";

}  // namespace meshtex::io
