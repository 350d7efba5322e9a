#pragma once
// Linear-algebra vocabulary shared by every libhamilton component.

#include <Eigen/Core>

namespace hamilton {

using Index = Eigen::Index;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// Read-only views accept any Eigen expression that can be viewed without copying.
using VectorView = Eigen::Ref<const Vector>;
using MatrixView = Eigen::Ref<const Matrix>;
/// Writable views into caller-owned storage: components never allocate.
using VectorOut = Eigen::Ref<Vector>;
using MatrixOut = Eigen::Ref<Matrix>;

}  // namespace hamilton
