// EXT_meshopt_compression buffer views (the extension's README, sections
// "Mode" and "Filters"): decoded with libmeshoptimizer's decoders, which
// reject malformed data with a negative status rather than reading out of
// bounds, once the parameters their asserts guard have been checked here.
#include "gltf_meshopt.h"

#include "formats.h"

#include <fmt/format.h>
#include <meshoptimizer.h>

namespace meshtex::io::gltf {

// Codec parameters the extension allows, checked before the library's
// asserts see them.
static void check_layout(const MeshoptView& view, const MeshReadOptions& options, const std::string& where) {
    if (view.count == 0) fail(options, "count must be at least 1", where + "/count");
    if (view.mode == "ATTRIBUTES") {
        if (view.stride == 0 || view.stride % 4 || view.stride > 256)
            fail(options, fmt::format("ATTRIBUTES byteStride {} is not a multiple of 4 in 4..256", view.stride),
                 where + "/byteStride");
    } else if (view.mode == "TRIANGLES" || view.mode == "INDICES") {
        if (view.stride != 2 && view.stride != 4)
            fail(options, fmt::format("{} byteStride {} is not 2 or 4", view.mode, view.stride), where + "/byteStride");
        if (view.mode == "TRIANGLES" && view.count % 3)
            fail(options, fmt::format("TRIANGLES count {} is not a multiple of 3", view.count), where + "/count");
    } else {
        throw Error(ExitStatus::Unsupported, options.name,
                    fmt::format("EXT_meshopt_compression mode '{}' is not supported", view.mode), where + "/mode");
    }
    if (view.filter == "NONE") return;
    if (view.mode != "ATTRIBUTES")
        fail(options, fmt::format("filter {} on a {} view (filters apply to ATTRIBUTES only)", view.filter, view.mode),
             where + "/filter");
    bool stride_ok;
    if (view.filter == "OCTAHEDRAL")
        stride_ok = view.stride == 4 || view.stride == 8;
    else if (view.filter == "QUATERNION")
        stride_ok = view.stride == 8;
    else if (view.filter == "EXPONENTIAL")
        stride_ok = true;  // any multiple of 4, checked above
    else
        throw Error(ExitStatus::Unsupported, options.name,
                    fmt::format("EXT_meshopt_compression filter '{}' is not supported", view.filter),
                    where + "/filter");
    if (!stride_ok)
        fail(options, fmt::format("filter {} does not allow byteStride {}", view.filter, view.stride),
             where + "/byteStride");
}

std::string decode_meshopt(const MeshoptView& view, const MeshReadOptions& options, const std::string& where) {
    check_layout(view, options, where);
    // count <= 2^53 and stride <= 256 (checked above): the product cannot overflow.
    const uint64_t size = view.count * view.stride;
    if (size > kMeshoptMaxRatio * view.source.size() + 4096)
        fail(options,
             fmt::format("{} elements of {} bytes cannot come from {} compressed bytes", view.count, view.stride,
                         view.source.size()),
             where);
    std::string out(size, '\0');
    const auto* src = reinterpret_cast<const unsigned char*>(view.source.data());
    int status = 0;
    if (view.mode == "ATTRIBUTES")
        status = meshopt_decodeVertexBuffer(out.data(), view.count, view.stride, src, view.source.size());
    else if (view.mode == "TRIANGLES")
        status = meshopt_decodeIndexBuffer(out.data(), view.count, view.stride, src, view.source.size());
    else
        status = meshopt_decodeIndexSequence(out.data(), view.count, view.stride, src, view.source.size());
    if (status != 0)
        fail(options,
             fmt::format("EXT_meshopt_compression: the {} bytes of {} data do not decode ({})", view.source.size(),
                         view.mode, status == -1 ? "unsupported codec version" : "malformed or truncated"),
             where);
    if (view.filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), view.count, view.stride);
    if (view.filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), view.count, view.stride);
    if (view.filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), view.count, view.stride);
    return out;
}

std::string encode_meshopt_attributes(const void* data, size_t count, size_t stride) {
    std::string out(meshopt_encodeVertexBufferBound(count, stride), '\0');
    out.resize(
        meshopt_encodeVertexBuffer(reinterpret_cast<unsigned char*>(out.data()), out.size(), data, count, stride));
    return out;
}

std::string encode_meshopt_triangles(const std::vector<uint32_t>& indices, size_t vertex_count) {
    std::string out(meshopt_encodeIndexBufferBound(indices.size(), vertex_count), '\0');
    out.resize(meshopt_encodeIndexBuffer(reinterpret_cast<unsigned char*>(out.data()), out.size(), indices.data(),
                                         indices.size()));
    return out;
}

std::string encode_meshopt_sequence(const std::vector<uint32_t>& indices, size_t vertex_count) {
    std::string out(meshopt_encodeIndexSequenceBound(indices.size(), vertex_count), '\0');
    out.resize(meshopt_encodeIndexSequence(reinterpret_cast<unsigned char*>(out.data()), out.size(), indices.data(),
                                           indices.size()));
    return out;
}

}  // namespace meshtex::io::gltf
