#pragma once

#include "core/geometry/camera.h"

#include <Eigen/Core>

namespace swarmtrack {

// Splits P ~ K [R|t] by RQ decomposition: K upper triangular with positive
// focal lengths and K(2,2) = 1, det R = +1. P is defined up to a scale of any
// sign; the sign is chosen so that det(R) = +1. Returns false when the left
// 3x3 block of P is singular or P is not finite.
bool DecomposeProjectionMatrix(const Matrix3x4d& P, Eigen::Matrix3d* K, Eigen::Matrix3d* R,
                               Eigen::Vector3d* t);

}  // namespace swarmtrack
