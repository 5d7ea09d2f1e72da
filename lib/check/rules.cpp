// The rule table of meshtex-check: codes, default severities, message
// templates and descriptions, in the order --list-rules and the man page
// give them. A code never changes meaning once released; retire it instead.
#include <meshtex/check.h>

#include <cctype>

namespace meshtex::check {

namespace {

using S = Severity;
using T = Subject;

const std::vector<Rule> kRules = {
    // Meshes ---------------------------------------------------------------
    {"MESH_UNREADABLE", S::Error, T::Mesh, "{reason}",
     "The file could not be read as a mesh: missing, truncated, not a mesh format, or invalid."},
    {"MESH_NON_FINITE", S::Error, T::Mesh, "{reason}",
     "A coordinate, UV, normal or tangent is NaN or infinite (no reader admits such values)."},
    {"MESH_EMPTY", S::Error, T::Mesh, "the mesh has no faces", "The file holds no faces."},
    {"MESH_IMPORT_CHANGED", S::Warning, T::Mesh, "{reason}",
     "The reader had to change geometry, topology or attributes on import (faces skipped or split, "
     "UVs filled in, vertices dropped)."},
    {"MESH_IMPORT_UNMODELLED", S::Info, T::Mesh, "{reason}",
     "The reader dropped data meshtex does not model (groups, materials, colours, unknown attributes)."},
    {"MESH_DEGENERATE_FACE", S::Warning, T::Mesh, "face {face} has zero area",
     "A face whose area is below 1e-12 of the squared bounding-box diagonal."},
    {"MESH_DUPLICATE_FACE", S::Warning, T::Mesh, "face {face} uses the same vertices as face {first}",
     "A face over the same set of vertices as an earlier face (either winding)."},
    {"MESH_NON_MANIFOLD_EDGE", S::Error, T::Mesh, "edge ({v0}, {v1}) is shared by {faces} faces",
     "An edge used by more than two faces: subdivision and tangent frames are undefined there."},
    {"MESH_NON_MANIFOLD_VERTEX", S::Warning, T::Mesh,
     "vertex {vertex} joins {fans} separate fans of faces",
     "A vertex whose faces do not form one fan (a bow tie), on a manifold edge set."},
    {"MESH_INCONSISTENT_ORIENTATION", S::Warning, T::Mesh,
     "faces {first} and {face} run edge ({v0}, {v1}) in the same direction",
     "Two faces beside one edge are wound the same way, so one of them faces the other way."},
    {"MESH_BOUNDARY_EDGE", S::Error, T::Mesh, "edge ({v0}, {v1}) is used by one face only",
     "Runs with --closed: an edge on the boundary of a mesh that should be closed (watertight)."},
    {"MESH_ISOLATED_VERTEX", S::Info, T::Mesh, "vertex {vertex} is used by no face",
     "A vertex no face refers to."},
    {"MESH_TINY_COMPONENT", S::Warning, T::Mesh,
     "component of {faces} faces from face {face} has {fraction:.3g} of the surface area",
     "A connected component whose area is below --tiny-component of the whole surface (debris)."},
    // UVs ------------------------------------------------------------------
    {"UV_MISSING", S::Warning, T::Uv, "the mesh has no texture coordinates",
     "No UV channel: nothing can be texture mapped."},
    {"UV_OUT_OF_RANGE", S::Warning, T::Uv, "uv {index} ({u:.6g}, {v:.6g}) is outside [0, 1]",
     "A UV outside the unit square; off with --allow-tiling, where repeating textures are meant."},
    {"UV_ZERO_AREA_FACE", S::Warning, T::Uv, "face {face} has zero area in UV space",
     "A face of positive surface area whose UVs are collinear: it gets no texels."},
    {"UV_FLIPPED_FACE", S::Warning, T::Uv,
     "face {face} is mirrored in UV space against the rest of its chart {chart}",
     "A face whose UV winding is opposite to its chart's net winding: the texture is mirrored on it."},
    {"UV_SPANS_HALF_TEXTURE", S::Warning, T::Uv, "face {face} spans {extent:.3g} of the texture in {axis}",
     "A face wider than half the texture in u or v, the sign of a seam that was not split."},
    {"UV_OVERLAP", S::Warning, T::Uv,
     "face {face} overlaps earlier faces in UV space ({texels} texels at {resolution}, the first face {first})",
     "A face covering texel centres that earlier faces cover at --resolution (repeat-wrapped): they share texels."},
    {"UV_STRETCH", S::Warning, T::Uv, "face {face} has L2 stretch {stretch:.3g} (limit {limit:.3g})",
     "Per-face L2 stretch (Sander et al. 2001) over --max-stretch, 1 being the mesh's mean density."},
    {"UV_TEXEL_DENSITY_RANGE", S::Warning, T::Uv,
     "face {face} has {density:.4g} texels per unit at {resolution} (range {min:.4g}:{max:.4g})",
     "Runs with --texel-density MIN:MAX: a face's texel density outside the range at --resolution."},
    {"UV_TEXEL_DENSITY_VARIATION", S::Warning, T::Uv,
     "face {face} has {ratio:.3g} times the median texel density (limit {limit:.3g})",
     "A face whose texel density differs from the area-weighted median by more than --max-density-ratio."},
    // Normals and tangents -------------------------------------------------
    {"NORMAL_MISSING", S::Info, T::Normal, "the mesh has no normals",
     "No normal channel: renderers and bakers will compute their own."},
    {"NORMAL_NOT_UNIT", S::Warning, T::Normal, "normal {index} has length {length:.6g}",
     "A normal whose length differs from 1 by more than --vector-tolerance."},
    {"NORMAL_AGAINST_FACE", S::Warning, T::Normal,
     "the normal at corner {corner} of face {face} points against the face",
     "A corner normal with a negative dot product with its face's geometric normal."},
    {"TANGENT_MISSING", S::Hint, T::Tangent, "the mesh has UVs and normals but no tangents",
     "Normal mapping will need MikkTSpace tangents (meshtex-normalmap --write-tangents)."},
    {"TANGENT_NOT_UNIT", S::Warning, T::Tangent, "tangent {index} has length {length:.6g}",
     "A tangent whose xyz length differs from 1 by more than --vector-tolerance."},
    {"TANGENT_BAD_SIGN", S::Error, T::Tangent, "tangent {index} has handedness {w:.6g}, not +1 or -1",
     "The fourth component of a tangent must be +1 or -1 (glTF, MikkTSpace)."},
    {"TANGENT_NOT_ORTHOGONAL", S::Warning, T::Tangent,
     "the tangent at corner {corner} of face {face} is at {angle:.3g} degrees to the normal",
     "A corner tangent whose angle cosine with the corner normal exceeds --orthogonality."},
    {"TANGENT_HANDEDNESS_MIXED", S::Warning, T::Tangent,
     "face {face} has handedness {w:+g} against the rest of its chart {chart}",
     "A face whose tangent handedness differs from the majority of its UV chart."},
    {"TANGENT_NOT_MIKKTSPACE", S::Warning, T::Tangent,
     "{count} corner(s) differ from MikkTSpace by more than {limit:.3g} degrees, the most {angle:.3g} degrees at face {face}",
     "On faces whose material binds a normal map: the stored tangent frames differ from the MikkTSpace frames "
     "recomputed from the mesh by more than --tangent-angle (opposite handedness counts as 180), so the map, "
     "baked in MikkTSpace, shades wrongly there. Reported once, at the face of the largest angle."},
    {"NORMAL_MAP_GREEN_FLIPPED", S::Warning, T::Normal,
     "the normal map of material {material} is a height field's gradient with green down, not up "
     "(curl correlation {correlation:.2f})",
     "A bound normal map whose green channel points down (DirectX) where glTF and meshtex mean up (OpenGL): "
     "read with green flipped, the map is integrable (curl-free) and as stored it is not: the correlation of "
     "its cross derivatives, +1 for a height field's gradient, is -(--green-correlation) or lower. Flat, "
     "noisy and other maps that do not tell stay silent. Repack with meshtex-pack --normal-y-down, which "
     "flips it."},
    // Images ---------------------------------------------------------------
    {"IMAGE_UNREADABLE", S::Error, T::Image, "{reason}",
     "The file could not be read as an image: missing, truncated or not an image format."},
    {"IMAGE_NON_FINITE", S::Error, T::Image, "{count} texel values are NaN or infinite, the first at ({x}, {y})",
     "Texels that are not finite numbers."},
    {"IMAGE_TOO_LARGE", S::Warning, T::Image, "the image is {width}x{height}, over the limit of {limit}",
     "A width or height over --max-image-size."},
    {"IMAGE_NOT_POWER_OF_TWO", S::Info, T::Image, "the image is {width}x{height}, not a power of two",
     "A width or height that is not a power of two: some engines and mip chains resample it."},
    {"IMAGE_HEIGHT_LOW_BIT_DEPTH", S::Warning, T::Image, "the height map stores {bits}-bit samples",
     "A height map of 8-bit integers: 256 levels band visibly in normals and displacement."},
    {"IMAGE_DATA_SRGB", S::Warning, T::Image, "the {role} map is tagged sRGB",
     "A data map (height, normal, data) tagged as sRGB colour, which viewers will decode."},
    {"IMAGE_NORMAL_NOT_UNIT", S::Warning, T::Image,
     "{count} texels decode to normals off unit length by more than {limit:.3g}, the first at ({x}, {y})",
     "A normal map whose texels, decoded as 2c - 1, are far from unit length."},
    {"IMAGE_NORMAL_NEGATIVE_Z", S::Warning, T::Image,
     "{count} texels decode to normals with negative z, the first at ({x}, {y})",
     "A tangent-space normal map with texels pointing into the surface."},
    {"IMAGE_UNPADDED", S::Warning, T::Image,
     "{count} gutter texels within {padding} of the UV layout are background, the first at ({x}, {y})",
     "Runs with --mesh: texels just outside the mesh's UV charts hold the background value, so filtering "
     "and mip levels bleed it into the charts."},
    // glTF documents: the Khronos glTF-Validator's codes and severities (its
    // docs/ISSUES.md), at JSON pointers into the file --------------------
    {"IO_ERROR", S::Error, T::Gltf, "cannot read {uri}: {reason}",
     "glTF-Validator's code: a buffer or image file the asset names cannot be read."},
    {"INVALID_URI", S::Error, T::Gltf, "the data: URI declares {declared} but holds {found}",
     "glTF-Validator's code, for an image data: URI whose media type does not match its content."},
    {"UNRESOLVED_REFERENCE", S::Error, T::Gltf, "unresolved reference: /{array}/{index} does not exist",
     "glTF-Validator's code: an index (a primitive's material or accessors, a texture, its image or sampler, "
     "a buffer view, a node ...) past the end of its array."},
    {"ACCESSOR_MIN_MISMATCH", S::Error, T::Gltf,
     "declared minimum {declared} of component {component} is not the actual minimum {actual}",
     "glTF-Validator's code: accessor.min differs from the data's minimum (float components compared in float32)."},
    {"ACCESSOR_MAX_MISMATCH", S::Error, T::Gltf,
     "declared maximum {declared} of component {component} is not the actual maximum {actual}",
     "glTF-Validator's code: accessor.max differs from the data's maximum (float components compared in float32)."},
    {"ACCESSOR_ELEMENT_OUT_OF_MIN_BOUND", S::Error, T::Gltf,
     "{count} element(s) are below the declared minimum {declared} of component {component}",
     "glTF-Validator's code: data below accessor.min (engines cull and quantise by the bounds)."},
    {"ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", S::Error, T::Gltf,
     "{count} element(s) are above the declared maximum {declared} of component {component}",
     "glTF-Validator's code: data above accessor.max."},
    {"MESH_PRIMITIVE_TOO_FEW_TEXCOORDS", S::Error, T::Gltf,
     "texture binding {binding} needs TEXCOORD_{set}, which the primitive does not have",
     "glTF-Validator's code: a material's texture samples a UV set (texCoord) its primitive lacks."},
    {"IMAGE_MIME_TYPE_INVALID", S::Error, T::Gltf, "the image is {found}, declared {declared}",
     "glTF-Validator's code: an image in a buffer view whose mimeType is not its format."},
    {"IMAGE_UNRECOGNIZED_FORMAT", S::Warning, T::Gltf, "the image is not PNG, JPEG, WebP or KTX2",
     "glTF-Validator's code: image bytes in no format glTF knows."},
    {"IMAGE_UNEXPECTED_EOS", S::Error, T::Gltf, "the {type} image ends inside its header",
     "glTF-Validator's code: an image truncated before its size is known."},
    {"GLTF_IMAGE_UNDECODABLE", S::Error, T::Gltf, "{reason}",
     "A PNG or JPEG image whose header is sound but which does not decode (a broken or truncated data stream): "
     "the validator reads headers only, and viewers show no texture."},
};

}  // namespace

const std::vector<Rule>& rules() { return kRules; }

const Rule* find_rule(std::string_view code) {
    for (const Rule& rule : kRules)
        if (code == rule.code) return &rule;
    return nullptr;
}

ImageRole image_role_for(const std::string& path) {
    std::string name = path.substr(path.find_last_of('/') + 1);
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    auto has = [&](const char* word) { return name.find(word) != std::string::npos; };
    if (has("normal") || has("nrm") || has("_n.")) return ImageRole::Normal;
    if (has("height") || has("bump") || has("disp")) return ImageRole::Height;
    if (has("albedo") || has("color") || has("colour") || has("diffuse") || has("basecolor"))
        return ImageRole::Color;
    return ImageRole::Unknown;
}

bool FileReport::fails(Severity fail_on) const {
    for (Severity s : kSeverities)
        if (s <= fail_on && counts[s]) return true;
    return false;
}

}  // namespace meshtex::check
