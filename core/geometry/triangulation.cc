#include "core/geometry/triangulation.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack {
namespace {

// Rays closer to parallel than this carry no depth information.
constexpr double kMinRaySine = 1e-9;
constexpr int kMaxRefinementIterations = 30;
// A camera-space depth this small makes the projection blow up.
constexpr double kMinAbsDepth = 1e-12;

struct Residual {
  Eigen::Vector4d value;
  Eigen::Matrix<double, 4, 3> jacobian;
  bool valid = false;
};

Residual EvaluateResidual(const StereoRig& rig, const Eigen::Vector3d& point,
                          const Eigen::Vector2d& left_pixel, const Eigen::Vector2d& right_pixel) {
  Residual residual;
  if (std::abs(rig.left.CamFromWorld(point).z()) < kMinAbsDepth ||
      std::abs(rig.right.CamFromWorld(point).z()) < kMinAbsDepth) {
    return residual;
  }
  Eigen::Matrix<double, 2, 3> left_jacobian, right_jacobian;
  residual.value.head<2>() = rig.left.Project(point, &left_jacobian) - left_pixel;
  residual.value.tail<2>() = rig.right.Project(point, &right_jacobian) - right_pixel;
  residual.jacobian.topRows<2>() = left_jacobian;
  residual.jacobian.bottomRows<2>() = right_jacobian;
  residual.valid = residual.value.allFinite() && residual.jacobian.allFinite();
  return residual;
}

// Levenberg-Marquardt on the 4 reprojection residuals (3 unknowns).
Eigen::Vector3d RefinePoint(const StereoRig& rig, Eigen::Vector3d point,
                            const Eigen::Vector2d& left_pixel, const Eigen::Vector2d& right_pixel) {
  Residual current = EvaluateResidual(rig, point, left_pixel, right_pixel);
  if (!current.valid) return point;
  double cost = current.value.squaredNorm();
  double lambda = 1e-6;
  for (int iteration = 0; iteration < kMaxRefinementIterations; ++iteration) {
    if (cost == 0.0) break;  // exact data: the linear estimate is already optimal
    Eigen::Matrix3d damped = current.jacobian.transpose() * current.jacobian;
    damped.diagonal() *= 1.0 + lambda;
    const Eigen::Vector3d step = -damped.ldlt().solve(current.jacobian.transpose() * current.value);
    // Steps at the rounding floor change nothing; 1e-12 is far below any
    // triangulation noise and still gives 1e-9 relative accuracy.
    if (!step.allFinite() || step.norm() <= 1e-12 * (1.0 + point.norm())) break;
    const Residual candidate = EvaluateResidual(rig, point + step, left_pixel, right_pixel);
    const double candidate_cost =
        candidate.valid ? candidate.value.squaredNorm() : std::numeric_limits<double>::infinity();
    if (candidate_cost < cost) {
      const bool converged = cost - candidate_cost <= 1e-14 * cost;
      point += step;
      current = candidate;
      cost = candidate_cost;
      lambda = std::max(lambda * 0.1, 1e-12);
      if (converged) break;
    } else {
      lambda *= 10.0;
    }
  }
  return point;
}

}  // namespace

bool TriangulateLinear(const StereoRig& rig, const Eigen::Vector2d& left_normalized,
                       const Eigen::Vector2d& right_normalized, Eigen::Vector3d* point) {
  const Eigen::Vector3d left_ray = rig.left.R.transpose() * left_normalized.homogeneous();
  const Eigen::Vector3d right_ray = rig.right.R.transpose() * right_normalized.homogeneous();
  const double sine = left_ray.cross(right_ray).norm() / (left_ray.norm() * right_ray.norm());
  if (!(sine > kMinRaySine)) return false;

  Eigen::Matrix4d design;
  auto add_rows = [&design](int row, const Camera& camera, const Eigen::Vector2d& x) {
    Matrix3x4d cam_from_world;
    cam_from_world << camera.R, camera.t;
    design.row(row) = x.x() * cam_from_world.row(2) - cam_from_world.row(0);
    design.row(row + 1) = x.y() * cam_from_world.row(2) - cam_from_world.row(1);
  };
  add_rows(0, rig.left, left_normalized);
  add_rows(2, rig.right, right_normalized);
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(design, Eigen::ComputeFullV);
  const Eigen::Vector4d homogeneous = svd.matrixV().col(3);
  if (!(std::abs(homogeneous[3]) > 1e-12 * homogeneous.head<3>().norm())) return false;
  *point = homogeneous.head<3>() / homogeneous[3];
  return point->allFinite();
}

Triangulation Triangulate(const StereoRig& rig, const Eigen::Vector2d& left_pixel,
                          const Eigen::Vector2d& right_pixel) {
  Triangulation result;
  if (!rig.HasMetric()) return result;
  Eigen::Vector3d initial;
  if (!TriangulateLinear(rig, rig.left.PixelToNormalized(left_pixel),
                         rig.right.PixelToNormalized(right_pixel), &initial)) {
    return result;
  }
  const Eigen::Vector3d point = RefinePoint(rig, initial, left_pixel, right_pixel);
  const double left_error = (rig.left.Project(point) - left_pixel).norm();
  const double right_error = (rig.right.Project(point) - right_pixel).norm();
  if (!point.allFinite() || !std::isfinite(left_error) || !std::isfinite(right_error)) {
    return result;
  }
  result.point = point;
  result.left_error_px = left_error;
  result.right_error_px = right_error;
  result.behind_camera = !rig.left.IsInFront(point) || !rig.right.IsInFront(point);
  result.ok = true;
  return result;
}

}  // namespace swarmtrack
