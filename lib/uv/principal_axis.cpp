// The principal axis of a point cloud: the default cylinder axis
// (uv.h, ProjectionOptions::axis).
#include "projection_internal.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace meshtex::uv::detail {

// The largest coordinate magnitude among the points and the centre (0 for
// none): the covariance is computed in units of the power of two nearest
// it, so coordinates near the top of double's range (1e200) do not overflow
// when squared, and every product is the unscaled one times an exact power
// of two (the same eigenvectors, digit for digit).
static double coordinate_scale(const std::vector<Vec3>& positions, Vec3 center) {
    auto largest = [](Vec3 p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); };
    double scale = largest(center);
    for (Vec3 p : positions) scale = std::max(scale, largest(p));
    return scale;
}

Vec3 principal_axis(const std::vector<Vec3>& positions, Vec3 center) {
    const double scale = coordinate_scale(positions, center);
    const double unit = scale > 0 && std::isfinite(scale) ? std::ldexp(1.0, -std::ilogb(scale)) : 1;
    auto relative = [&](Vec3 p) {
        return Eigen::Vector3d(p.x * unit - center.x * unit, p.y * unit - center.y * unit, p.z * unit - center.z * unit);
    };
    // Two passes relative to the centre: the mean, then the covariance about
    // it, so a mesh 1e6 away from the origin keeps all its digits.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (Vec3 p : positions) mean += relative(p);
    mean /= double(positions.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (Vec3 p : positions) {
        Eigen::Vector3d d = relative(p) - mean;
        covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d axis = solver.eigenvectors().col(2);   // eigenvalues ascend
    // An eigenvector's sign is arbitrary: fix it so the result is the same
    // whatever the solver returns.
    int largest = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(axis[i]) > std::abs(axis[largest])) largest = i;
    if (axis[largest] < 0) axis = -axis;
    return {axis.x(), axis.y(), axis.z()};
}

}  // namespace meshtex::uv::detail
