// Draco (.drc) reader and writer through draco::Decoder (bounded, see
// draco_decode.h) and draco::Encoder.
//
// Writing, every distinct (position, uv, normal, tangent, UV set n) corner tuple is a
// Draco point whose attributes map explicitly to our value arrays, so seams
// are native and positions stay shared (Draco builds its connectivity from
// the position values). Reading, Draco's points are welded back by
// bit-identical position, since Draco duplicates points at seams.
#include "draco_decode.h"

#include <draco/compression/encode.h>
#include <fmt/format.h>

#include <cassert>
#include <algorithm>
#include <cmath>
#include <optional>

namespace meshtex::io {

using draco::GeometryAttribute;

// Finds the GENERIC attribute tagged as tangents (see kDracoTangentName);
// untagged generic data is not ours to interpret.
static int find_tangent_attribute(const draco::Mesh& mesh) {
    for (int id = 0; id < mesh.num_attributes(); ++id) {
        if (mesh.attribute(id)->attribute_type() != GeometryAttribute::GENERIC) continue;
        const draco::AttributeMetadata* metadata = mesh.GetAttributeMetadataByAttributeId(id);
        std::string name;
        if (metadata && metadata->GetEntryString("name", &name) && name == kDracoTangentName) return id;
    }
    return -1;
}

static void list_unread_attributes(const draco::Mesh& mesh, const DracoAttributes& read,
                                   std::vector<std::string>& dropped) {
    for (int id = 0; id < mesh.num_attributes(); ++id) {
        const draco::PointAttribute* attribute = mesh.attribute(id);
        if (attribute == read.position || attribute == read.uv || attribute == read.normal || attribute == read.tangent ||
            std::find(read.extra_uvs.begin(), read.extra_uvs.end(), attribute) != read.extra_uvs.end())
            continue;
        dropped.push_back(fmt::format("Draco attribute {} ({}) is not read: dropped", id,
                                      GeometryAttribute::TypeToString(attribute->attribute_type())));
    }
}

bool sniff_drc(std::string_view bytes) { return bytes.starts_with("DRACO"); }

// The attributes read_drc keeps: the first TEX_COORD set and the rest in
// order, NORMAL, our tagged tangents. Runs in the decoding process.
static DracoAttributes select_drc_attributes(const draco::Mesh& mesh, std::vector<std::string>& dropped) {
    const int tangent = find_tangent_attribute(mesh);
    DracoAttributes attributes{mesh.GetNamedAttribute(GeometryAttribute::POSITION),
                               mesh.GetNamedAttribute(GeometryAttribute::TEX_COORD),
                               mesh.GetNamedAttribute(GeometryAttribute::NORMAL),
                               tangent >= 0 ? mesh.attribute(tangent) : nullptr, {}};
    for (int n = 1; n < mesh.NumNamedAttributes(GeometryAttribute::TEX_COORD); ++n)
        attributes.extra_uvs.push_back(mesh.GetNamedAttribute(GeometryAttribute::TEX_COORD, n));
    list_unread_attributes(mesh, attributes, dropped);
    return attributes;
}

Mesh read_drc(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    const DecodedDraco decoded = decode_draco(bytes, select_drc_attributes, options, "", draco_budget_for(bytes.size()));
    for (const std::string& dropped : decoded.dropped) diag.warn_unmodelled(dropped);
    Mesh mesh = weld_vertices(decoded.arrays);
    diag.note("Draco stores positions as float32");
    return mesh;
}

static void check_options(const DracoOptions& options) {
    const std::pair<int, const char*> bits[] = {{options.position_bits, "position"},
                                                {options.uv_bits, "uv"},
                                                {options.normal_bits, "normal"},
                                                {options.tangent_bits, "tangent"}};
    for (auto [value, name] : bits)
        if (value < 0 || value > 30)  // Draco's limit (AttributeQuantizationTransform)
            throw Error(ExitStatus::Usage, "",
                        fmt::format("Draco {} quantization bits must be 0 (lossless) to 30, got {}", name, value));
    if (options.compression_level < 0 || options.compression_level > 10)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("Draco compression level must be 0 to 10, got {}", options.compression_level));
}

// write_mesh_files refused values beyond float32's range before any writer.
static float to_float32(double value) {
    const float f = float(value);
    assert(std::isfinite(f));
    return f;
}

// Adds a float32 attribute of `count` values, value i read by get(i, out),
// and maps every point to the value its tuple names in `slot`.
template <class Get>
static int add_attribute(draco::Mesh& draco_mesh, GeometryAttribute::Type type, int dim, size_t count,
                         const CornerPoints& points, int slot, Get get) {
    GeometryAttribute layout;
    layout.Init(type, nullptr, uint8_t(dim), draco::DT_FLOAT32, false, int64_t(sizeof(float)) * dim, 0);
    const int id = draco_mesh.AddAttribute(layout, false, uint32_t(count));
    draco::PointAttribute* attribute = draco_mesh.attribute(id);
    float value[4];
    for (size_t i = 0; i < count; ++i) {
        get(i, value);
        attribute->SetAttributeValue(draco::AttributeValueIndex(uint32_t(i)), value);
    }
    for (size_t p = 0; p < points.point_count(); ++p)
        attribute->SetPointMapEntry(draco::PointIndex(uint32_t(p)), draco::AttributeValueIndex(points.index(p, slot)));
    return id;
}

static void add_channel(draco::Mesh& draco_mesh, const Channel& channel, GeometryAttribute::Type type,
                        const CornerPoints& points, int slot) {
    add_attribute(draco_mesh, type, channel.dimension, channel.value_count(), points, slot, [&](size_t i, float* out) {
        for (int k = 0; k < channel.dimension; ++k) out[k] = to_float32(channel.value(i)[k]);
    });
}

static std::unique_ptr<draco::Mesh> to_draco_mesh(const Mesh& mesh) {
    const CornerPoints points = find_corner_points(mesh);
    auto draco_mesh = std::make_unique<draco::Mesh>();
    draco_mesh->set_num_points(uint32_t(points.point_count()));
    add_attribute(*draco_mesh, GeometryAttribute::POSITION, 3, mesh.vertex_count(), points, 0,
                  [&](size_t i, float* out) {
                      const Vec3& p = mesh.positions[i];
                      out[0] = to_float32(p.x);
                      out[1] = to_float32(p.y);
                      out[2] = to_float32(p.z);
                  });
    if (mesh.uv.present()) add_channel(*draco_mesh, mesh.uv, GeometryAttribute::TEX_COORD, points, 1);
    for (size_t n = 0; n < mesh.extra_uvs.size(); ++n)   // TEX_COORD attributes 1, 2, ... in set order
        add_channel(*draco_mesh, mesh.extra_uvs[n], GeometryAttribute::TEX_COORD, points, 4 + int(n));
    if (mesh.normal.present()) add_channel(*draco_mesh, mesh.normal, GeometryAttribute::NORMAL, points, 2);
    if (mesh.tangent.present()) {
        add_channel(*draco_mesh, mesh.tangent, GeometryAttribute::GENERIC, points, 3);
        auto metadata = std::make_unique<draco::AttributeMetadata>();
        metadata->AddEntryString("name", kDracoTangentName);
        draco_mesh->AddAttributeMetadata(draco_mesh->num_attributes() - 1, std::move(metadata));
    }
    draco_mesh->SetNumFaces(mesh.face_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t* c = points.point_of_corner.data() + mesh.face_begin(f);
        draco_mesh->SetFace(draco::FaceIndex(uint32_t(f)),
                            {draco::PointIndex(c[0]), draco::PointIndex(c[1]), draco::PointIndex(c[2])});
    }
    return draco_mesh;
}

// Whether triangle f has two corners at the same position (by value: Draco
// builds its connectivity from position values), which Draco's encoder
// drops or, when every face is such, refuses.
static bool repeats_a_position(const Mesh& mesh, size_t f) {
    const uint32_t* v = mesh.face_vertices.data() + mesh.face_begin(f);
    const Vec3 &a = mesh.positions[v[0]], &b = mesh.positions[v[1]], &c = mesh.positions[v[2]];
    return a == b || b == c || a == c;
}

// `mesh` with only the faces `kept` (ascending), all values kept.
static Mesh select_faces(const Mesh& mesh, const std::vector<size_t>& kept) {
    Mesh out;
    out.positions = mesh.positions;
    out.extra_uvs.resize(mesh.extra_uvs.size());
    const std::vector<Channel*> out_channels = corner_channels(out);
    const std::vector<const Channel*> channels = corner_channels(mesh);
    for (size_t k = 0; k < channels.size(); ++k) {
        out_channels[k]->dimension = channels[k]->dimension;
        out_channels[k]->values = channels[k]->values;
    }
    for (size_t f : kept) {
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            out.face_vertices.push_back(mesh.face_vertices[c]);
            for (size_t k = 0; k < channels.size(); ++k)
                if (channels[k]->present()) out_channels[k]->indices.push_back(channels[k]->indices[c]);
        }
        out.face_offsets.push_back(uint32_t(out.face_vertices.size()));
    }
    return out;
}

// The faces Draco can hold: those that repeat no position, dropped here with
// a warning rather than silently by the encoder. Error(InvalidInput) when
// none is left. Returns nullopt when every face is kept (no copy).
static std::optional<Mesh> without_repeating_faces(const Mesh& mesh, Diagnostics& diag) {
    std::vector<size_t> kept;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        if (!repeats_a_position(mesh, f)) kept.push_back(f);
    if (kept.size() == mesh.face_count()) return std::nullopt;
    if (kept.empty())
        throw Error(ExitStatus::InvalidInput, "",
                    fmt::format("every face repeats a vertex position ({} faces): drc cannot hold such faces, "
                                "so nothing is left to write",
                                mesh.face_count()));
    diag.warn(fmt::format("drc cannot hold faces that repeat a vertex position: {} of {} dropped",
                          mesh.face_count() - kept.size(), mesh.face_count()));
    return select_faces(mesh, kept);
}

std::string encode_draco(const draco::Mesh& draco_mesh, const DracoOptions& draco_options, size_t* encoded_points) {
    check_options(draco_options);
    draco::Encoder encoder;
    // As draco_encoder's -cl: encoding and decoding speed 10 - level.
    const int speed = 10 - draco_options.compression_level;
    encoder.SetSpeedOptions(speed, speed);
    const std::pair<GeometryAttribute::Type, int> bits[] = {{GeometryAttribute::POSITION, draco_options.position_bits},
                                                            {GeometryAttribute::TEX_COORD, draco_options.uv_bits},
                                                            {GeometryAttribute::NORMAL, draco_options.normal_bits},
                                                            {GeometryAttribute::GENERIC, draco_options.tangent_bits}};
    for (auto [type, value] : bits)
        if (value > 0) encoder.SetAttributeQuantization(type, value);
    // Edgebreaker reorders faces and corners; only sequential encoding keeps them.
    if (draco_options.preserve_order) encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
    encoder.SetTrackEncodedProperties(encoded_points != nullptr);

    draco::EncoderBuffer buffer;
    draco::Status status = encoder.EncodeMeshToBuffer(draco_mesh, &buffer);
    // What the encoder refuses is the mesh's content, not a failed write.
    if (!status.ok()) throw Error(ExitStatus::Unsupported, "", "Draco's encoder refused the mesh: " + status.error_msg_string());
    if (encoded_points) *encoded_points = encoder.num_encoded_points();
    return std::string(buffer.data(), buffer.size());
}

std::string write_drc(const Mesh& input, const MeshWriteOptions& options, Diagnostics& diag) {
    const std::optional<Mesh> kept = without_repeating_faces(input, diag);
    const Mesh& mesh = kept ? *kept : input;
    if (size_t isolated = count_isolated_vertices(mesh))
        diag.warn(fmt::format("drc keeps only vertices of faces: {} isolated vertices dropped", isolated));
    std::string bytes = encode_draco(*to_draco_mesh(mesh), options.draco, nullptr);
    diag.note("Draco stores positions as float32");
    return bytes;
}

}  // namespace meshtex::io
