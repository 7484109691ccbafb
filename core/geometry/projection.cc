#include "core/geometry/projection.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace swarmtrack {

bool DecomposeProjectionMatrix(const Matrix3x4d& P, Eigen::Matrix3d* K, Eigen::Matrix3d* R,
                               Eigen::Vector3d* t) {
  if (!P.allFinite()) return false;
  Matrix3x4d projection = P / P.norm();
  Eigen::Matrix3d M = projection.leftCols<3>();
  const Eigen::Vector3d singular_values = Eigen::JacobiSVD<Eigen::Matrix3d>(M).singularValues();
  if (!(singular_values[2] > 1e-12 * singular_values[0])) return false;
  const double det = M.determinant();
  // P and -P project alike; pick the sign that makes det R = +1.
  if (det < 0.0) {
    projection = -projection;
    M = -M;
  }
  // RQ from QR: with E reversing rows, (E M)^T = Q U gives M = (E U^T E)(E Q^T).
  Eigen::Matrix3d reverse = Eigen::Matrix3d::Zero();
  reverse(0, 2) = reverse(1, 1) = reverse(2, 0) = 1.0;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((reverse * M).transpose());
  const Eigen::Matrix3d q = qr.householderQ();
  const Eigen::Matrix3d u = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d upper = reverse * u.transpose() * reverse;
  Eigen::Matrix3d rotation = reverse * q.transpose();
  // Make the diagonal of K positive; D = diag(signs) satisfies D * D = I.
  const Eigen::Vector3d signs = upper.diagonal().cwiseSign();
  upper = upper * signs.asDiagonal();
  rotation = signs.asDiagonal() * rotation;
  const Eigen::Vector3d translation = upper.inverse() * projection.col(3);
  *K = upper / upper(2, 2);
  (*K)(1, 0) = (*K)(2, 0) = (*K)(2, 1) = 0.0;
  (*K)(2, 2) = 1.0;
  *R = rotation;
  *t = translation;
  return true;
}

}  // namespace swarmtrack
