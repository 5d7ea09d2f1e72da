// meshtex diff (module check): how far an asset is from a reference, for
// golden tests and CI. Images: per-texel differences and their statistics,
// in the manner of OpenImageIO's idiff. Meshes: the symmetric Hausdorff
// distance between the surfaces, bounded to a stated error, and the
// attribute differences when the two share their topology.
#pragma once

#include <meshtex/core.h>
#include <meshtex/io.h>

#include <string>
#include <vector>

namespace meshtex::diff {

struct ImageDifference {
    double mean = 0;            // mean |a - b| over all texels and channels
    double rms = 0;
    double psnr = HUGE_VAL;     // 10 log10(1 / rms^2), peak 1; infinite when identical
    double max = 0;             // largest |a - b|
    int max_x = 0, max_y = 0, max_channel = 0;   // where (the first in row order)
    size_t over_threshold = 0;  // texels with some channel differing by more than the threshold
    double percent_over = 0;    // of all texels
};

// Error(InvalidInput, name_b) when the sizes or channel counts differ, or a
// texel is not a finite number in either image. Cost O(texels).
ImageDifference compare_images(const Image& a, const Image& b, double threshold, const std::string& name_a,
                               const std::string& name_b);

struct MeshDistance {
    double hausdorff = 0;       // max of the two one-sided distances
    double a_to_b = 0, b_to_a = 0;
    double error_bound = 0;     // the resolution asked for: distances this close count as equal (the larger of the two bounds used)
    double achieved_error = 0;  // each one-sided distance is within this of the exact one (at most error_bound)
    double mean = 0;            // mean distance of both meshes' vertices to the other surface
    double diagonal = 0;        // of the reference's bounding box
    MeshDifference attributes;  // positions, UVs and normals at matching corners (topology_matches)
    size_t vertices_a = 0, vertices_b = 0, faces_a = 0, faces_b = 0;
};

// UVs compared at the same surface point, whatever the two meshes' topology
// (compare_uvs).
struct UvDistance {
    bool measured = false;       // both meshes have UVs
    size_t corners = 0;          // OTHER's corners compared
    double mean = 0, max = 0;    // UV distance (unit square) over those corners
    size_t worst_face = 0;       // OTHER's face holding the largest
    // Corners whose distance exceeds `tolerance` plus what the geometric
    // allowance explains there (the allowed distance times the reference
    // triangle's largest UV stretch): a mesh moved within its allowed
    // distance slides its UVs along the surface by that much.
    size_t over = 0;
};

// For each corner of `other`, the distance between its UV and `reference`'s
// UV interpolated at the closest point of the reference surface. Every
// reference triangle within 1e-6 of the diagonal (float32 rounding) plus
// `allowed` of the closest distance is a candidate (an edge or vertex on a
// UV seam has several); the one whose UV there is nearest to the UV map of
// the reference triangle under the face's centroid, extended to the corner,
// counts. So a corner matches the chart its face lies on, and a face whose
// corners took UVs from both sides of a seam fails.
// tolerance: in the unit square; allowed: the geometric distance that
// passes (as compare_surfaces' caller allows). Not measured when either mesh
// has no UVs. Cost O((corners + triangles) log triangles).
UvDistance compare_uvs(const Mesh& reference, const Mesh& other, double tolerance, double allowed);

// What differs between the two meshes' materials, one line each, by index
// ("material 0 (marble): normal texture missing (bumps.png)", "material 1:
// roughness factor 0.5 -> 0.8", "material 2 (trim) missing"); empty when
// they agree. Factors agree within 1e-6 (float32 formats round them);
// images by their bytes when both were loaded, else by file name.
// Cost O(materials + image bytes).
std::vector<std::string> material_differences(const Mesh& reference, const Mesh& other);

// Surfaces are triangulated first (every face counts, manifold or not).
// Each one-sided distance is refined until its lower and upper bounds are
// within error_bound (absolute, > 0) or 1e-4 of the distance, whichever is
// larger (MeshDistance::error_bound); a_to_b and b_to_a are the lower
// bounds (distances points of the surfaces have) and achieved_error the
// larger gap reached, usually well inside the bound. Cost: O(n log n)
// closest-point queries where the surfaces are apart, near or coincident
// (measured: spot's round trip through meshtex-bake and meshtex-displace,
// 140 000 triangles a side 0.06% of the diagonal apart, 1.5 s for the whole
// meshtex-diff at any error from 1e-4 to 1e-7 of the diagonal; the same
// surface split along its other diagonals, 2 s); more where the farthest
// distance is reached all along a fold of the other surface (a ridge),
// whose pieces refine to O(fold length / sqrt(distance * error)). A
// refinement past its piece budget stops with a warning in diag and a
// larger achieved_error. Coordinates of any finite
// magnitude are compared without overflow (in units of a power of two).
// Error(InvalidInput, name) for a mesh without faces or whose faces have
// no area. `progress` counts triangles whose refinement is done.
MeshDistance compare_surfaces(const Mesh& a, const Mesh& b, double error_bound, const std::string& name_a,
                              const std::string& name_b, Diagnostics& diag, const ProgressSink& progress = {});

}  // namespace meshtex::diff
