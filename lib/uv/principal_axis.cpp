// The principal axis of a point cloud: the default cylinder axis
// (uv.h, ProjectionOptions::axis).
#include "projection_internal.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace meshtex::uv::detail {

Vec3 principal_axis(const std::vector<Vec3>& positions, Vec3 center) {
    // In units of a power of two near the largest coordinate (the centre's
    // too), so coordinates near 1e200 do not overflow when squared, and every
    // product is the unscaled one times an exact power of two (the same
    // eigenvectors, digit for digit).
    const double unit =
        1 / power_of_two_unit(std::max(largest_coordinate(positions), largest_coordinate({center})));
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
