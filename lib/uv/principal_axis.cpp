// The principal axis of a point cloud: the default cylinder axis
// (uv.h, ProjectionOptions::axis).
#include "projection_internal.h"

#include <Eigen/Eigenvalues>

namespace meshtex::uv::detail {

Vec3 principal_axis(const std::vector<Vec3>& positions, Vec3 center) {
    // Two passes relative to the centre: the mean, then the covariance about
    // it, so a mesh 1e6 away from the origin keeps all its digits.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (Vec3 p : positions) mean += Eigen::Vector3d(p.x - center.x, p.y - center.y, p.z - center.z);
    mean /= double(positions.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (Vec3 p : positions) {
        Eigen::Vector3d d = Eigen::Vector3d(p.x - center.x, p.y - center.y, p.z - center.z) - mean;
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
