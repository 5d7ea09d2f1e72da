// Internal: the meshtex Mesh described to OpenSubdiv, and the refiner built
// from it with every Sdc option set explicitly.
#pragma once

#include <meshtex/subdiv.h>

#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

namespace meshtex::subdiv {

namespace Far = OpenSubdiv::Far;

// The arrays a Far::TopologyDescriptor points into, owned together: movable
// (vector buffers move with them), never copied.
struct Topology {
    Topology() = default;
    Topology(const Topology&) = delete;
    Topology(Topology&&) = default;

    std::vector<int> face_sizes;
    std::vector<Far::Index> face_vertices;
    std::vector<Far::Index> crease_pairs;
    std::vector<float> crease_weights;
    std::vector<Far::Index> corner_vertices;
    std::vector<float> corner_weights;
    std::vector<Far::Index> uv_indices, normal_indices;
    std::vector<Far::TopologyDescriptor::FVarChannel> channels;
    int uv_channel = -1, normal_channel = -1;   // face-varying channel numbers, -1 absent
    std::vector<std::vector<Far::Index>> extra_uv_indices;   // UV sets 1, 2, ... (Mesh::extra_uvs)
    std::vector<int> extra_uv_channels;                       // their face-varying channel numbers
    double max_finite_sharpness = 0;            // largest crease or corner value below infinite
    Far::TopologyDescriptor descriptor;
};

// Throws Error(InvalidInput, name) for input the scheme cannot take (Loop:
// the first non-triangle face). angle_creases counts the edges that
// options.crease_angle_degrees made sharp.
Topology describe_topology(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                           size_t& angle_creases);

// Throws Error(InvalidInput, name, OpenSubdiv's message) when OpenSubdiv
// rejects the topology.
std::unique_ptr<Far::TopologyRefiner> create_refiner(const Topology& topology, const SubdivideOptions& options,
                                                     const std::string& name);

bool has_non_quads(const Mesh& mesh);

// subdivide() with options.tolerance > 0 (tolerance.cpp).
SubdivideResult subdivide_to_tolerance(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                                       Diagnostics& diag);

}  // namespace meshtex::subdiv
