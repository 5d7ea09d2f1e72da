// Internal to the io module: decoding Draco data from a file the user gave,
// in bounded time and memory. Used by drc.cpp and the glTF reader
// (KHR_draco_mesh_compression), which differ only in how they pick the
// attributes to read.
//
// libdraco trusts counts read from the file: a damaged file of a few hundred
// bytes can keep it decoding for seconds and hundreds of megabytes before it
// fails (issue 21). So the header is checked first (check_draco_header), and
// the decoder runs in a child process under a time and memory budget derived
// from the data's size (draco_budget_for); the child hands back the vertex
// arrays, so good data is decoded once.
#pragma once

#include "draco_mesh.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace meshtex::io {

// What a decode may spend: CPU seconds of the child process up to the last
// byte of its result (CPU, not wall-clock, time: a loaded machine must not
// turn good files into damaged ones; a wall-clock limit of 20 times that
// plus 30 s only catches a child that gets no CPU at all), and the address
// space it may add to what it inherits (0: no limit; not enforced under
// AddressSanitizer, whose shadow memory an address-space limit breaks).
struct DracoBudget {
    double seconds = 0;
    uint64_t memory_bytes = 0;
};

// The budget for `bytes` of Draco data: 0.5 s plus 10 s per MiB, and 1 GiB
// plus 1024 times the data's size (draco_decode.cpp says why these figures
// cover legitimate data).
DracoBudget draco_budget_for(size_t bytes);

// Whether DracoBudget::memory_bytes is enforced: not in a build with
// AddressSanitizer, ThreadSanitizer or MemorySanitizer.
bool draco_memory_limit_applies();

// Checks what can be checked without decoding: the "DRACO" magic, a
// bitstream version this libdraco reads, a triangle mesh (not a point
// cloud), a known method and flags, and, when no metadata precedes them,
// that the connectivity's counts fit the data's size. Error(InvalidInput)
// at `where` otherwise. O(1).
void check_draco_header(std::string_view bytes, const MeshReadOptions& options, const std::string& where);

// Picks the attributes to read from a decoded mesh, and appends to
// `dropped` a description of each attribute it does not read (for a
// warning). Runs in the child process: it must only look at the mesh and
// what it captured, and may throw Error.
using DracoSelector = std::function<DracoAttributes(const draco::Mesh& mesh, std::vector<std::string>& dropped)>;

struct DecodedDraco {
    VertexArrays arrays;               // as vertex_arrays_from_draco returns them
    std::vector<std::string> dropped;  // as the selector described them
};

// Checks the header, decodes `bytes` in a child process within `budget`,
// selects attributes with `select` and converts them with
// vertex_arrays_from_draco. Error(InvalidInput) at `where`, naming
// options.name, for damaged data, a decode over its budget (time or memory)
// or a decoder that crashed; Error(Internal) when no child process can be
// started. The result does not depend on the budget or on timing, only
// whether there is one.
DecodedDraco decode_draco(std::string_view bytes, const DracoSelector& select, const MeshReadOptions& options,
                          const std::string& where, const DracoBudget& budget);

}  // namespace meshtex::io
