// compare_meshes (placeholder until implemented).
#include <meshtex/io.h>

namespace meshtex {
MeshDifference compare_meshes(const Mesh&, const Mesh&) { return {}; }
}  // namespace meshtex
