#pragma once
// Least-squares rigid motion between corresponding 2-D points by the SVD ([BM92], thesis 2.2.2).
#include <Eigen/Core>

#include "algorithms/common/se2.hpp"

namespace tactus::localization {

// The rotation R and translation t minimizing sum_i |R a_i + t - b_i|^2 over corresponding
// columns of `a` and `b` (2 x N each, N >= 1). R is a proper rotation: when the SVD's U V^T would
// be a reflection (det -1, e.g. for collinear or mirrored sets) the axis of the smallest singular
// value is flipped. With N == 1, or all points coincident, the rotation is the identity.
Se2 rigid_transform_2d(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b);

}  // namespace tactus::localization
