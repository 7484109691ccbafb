#include "core/geometry/camera.h"

#include "core/base/error.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <utility>

namespace swarmtrack {
namespace {

// Newton on the distortion converges in a few steps for realistic lenses; the
// cap only matters for points far outside the calibrated field.
constexpr int kMaxUndistortIterations = 50;
// Normalized units: with f ~ 1e3..1e4 px this is far below 1e-6 px.
constexpr double kUndistortTolerance = 1e-15;

Eigen::Matrix2d PixelFromNormalizedJacobian(const Eigen::Matrix3d& K) {
  Eigen::Matrix2d jacobian;
  jacobian << K(0, 0), K(0, 1), 0.0, K(1, 1);
  return jacobian;
}

}  // namespace

Eigen::Vector3d Camera::Center() const { return -R.transpose() * t; }

Eigen::Vector3d Camera::CamFromWorld(const Eigen::Vector3d& world) const { return R * world + t; }

Eigen::Vector2d Camera::Project(const Eigen::Vector3d& world) const {
  return Project(world, nullptr);
}

Eigen::Vector2d Camera::Project(const Eigen::Vector3d& world,
                                Eigen::Matrix<double, 2, 3>* jacobian) const {
  const Eigen::Vector3d cam = CamFromWorld(world);
  const double inv_z = 1.0 / cam.z();
  const Eigen::Vector2d normalized = cam.head<2>() * inv_z;
  Eigen::Matrix2d distortion_jacobian;
  const Eigen::Vector2d distorted =
      DistortNormalized(normalized, jacobian != nullptr ? &distortion_jacobian : nullptr);
  if (jacobian != nullptr) {
    Eigen::Matrix<double, 2, 3> normalized_from_cam;
    normalized_from_cam << inv_z, 0.0, -normalized.x() * inv_z, 0.0, inv_z, -normalized.y() * inv_z;
    *jacobian = PixelFromNormalizedJacobian(K) * distortion_jacobian * normalized_from_cam * R;
  }
  return NormalizedToPixel(distorted);
}

bool Camera::IsInFront(const Eigen::Vector3d& world) const { return CamFromWorld(world).z() > 0.0; }

bool IsInImage(const Eigen::Vector2d& pixel, int width, int height) {
  return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width - 0.5 &&
         pixel.y() < height - 0.5;
}

bool Camera::IsInImage(const Eigen::Vector2d& pixel) const {
  return swarmtrack::IsInImage(pixel, width, height);
}

bool Camera::HasDistortion() const { return (dist.array() != 0.0).any(); }

Eigen::Vector2d Camera::DistortNormalized(const Eigen::Vector2d& undistorted,
                                          Eigen::Matrix2d* jacobian) const {
  const double k1 = dist[0], k2 = dist[1], p1 = dist[2], p2 = dist[3], k3 = dist[4];
  const double x = undistorted.x(), y = undistorted.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const Eigen::Vector2d distorted(x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
                                  y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y);
  if (jacobian != nullptr) {
    const double dradial_dr2 = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
    const double cross = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
    *jacobian << radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1 * y + 6.0 * p2 * x, cross, cross,
        radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1 * y + 2.0 * p2 * x;
  }
  return distorted;
}

Eigen::Vector2d Camera::UndistortNormalized(const Eigen::Vector2d& distorted) const {
  if (!HasDistortion()) return distorted;
  // Newton with step halving: the plain fixed-point iteration OpenCV uses
  // stalls well above 1e-6 px near the image corners of wide lenses.
  Eigen::Vector2d undistorted = distorted;
  Eigen::Matrix2d jacobian;
  Eigen::Vector2d residual = DistortNormalized(undistorted, &jacobian) - distorted;
  double residual_norm = residual.norm();
  for (int iteration = 0; iteration < kMaxUndistortIterations; ++iteration) {
    if (residual_norm <= kUndistortTolerance) break;
    const double det = jacobian.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-300) break;
    const Eigen::Vector2d step = jacobian.inverse() * residual;
    double scale = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const Eigen::Vector2d candidate = undistorted - scale * step;
      Eigen::Matrix2d candidate_jacobian;
      const Eigen::Vector2d candidate_residual =
          DistortNormalized(candidate, &candidate_jacobian) - distorted;
      if (candidate_residual.norm() < residual_norm) {
        undistorted = candidate;
        jacobian = candidate_jacobian;
        residual = candidate_residual;
        residual_norm = candidate_residual.norm();
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return undistorted;
}

Eigen::Vector2d Camera::NormalizedToPixel(const Eigen::Vector2d& normalized) const {
  return Eigen::Vector2d(K(0, 0) * normalized.x() + K(0, 1) * normalized.y() + K(0, 2),
                         K(1, 1) * normalized.y() + K(1, 2));
}

Eigen::Vector2d Camera::PixelToNormalizedNoDistortion(const Eigen::Vector2d& pixel) const {
  const double y = (pixel.y() - K(1, 2)) / K(1, 1);
  const double x = (pixel.x() - K(0, 2) - K(0, 1) * y) / K(0, 0);
  return Eigen::Vector2d(x, y);
}

Eigen::Vector2d Camera::UndistortPixel(const Eigen::Vector2d& pixel) const {
  if (!HasDistortion()) return pixel;
  return NormalizedToPixel(UndistortNormalized(PixelToNormalizedNoDistortion(pixel)));
}

Eigen::Vector2d Camera::DistortPixel(const Eigen::Vector2d& ideal_pixel) const {
  if (!HasDistortion()) return ideal_pixel;
  return NormalizedToPixel(DistortNormalized(PixelToNormalizedNoDistortion(ideal_pixel)));
}

Eigen::Vector2d Camera::PixelToNormalized(const Eigen::Vector2d& pixel) const {
  return UndistortNormalized(PixelToNormalizedNoDistortion(pixel));
}

Matrix3x4d Camera::ProjectionMatrix() const {
  Matrix3x4d cam_from_world;
  cam_from_world << R, t;
  return K * cam_from_world;
}

Camera Camera::LookAt(std::string name, int width, int height, double focal_px,
                      Eigen::Vector2d principal_point, const Eigen::Vector3d& center,
                      const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = (target - center).normalized();
  const Eigen::Vector3d right_unnormalized = forward.cross(up);
  ST_CHECK(right_unnormalized.norm() > 1e-12 * up.norm(),
           "LookAt: the up direction is parallel to the viewing direction");
  const Eigen::Vector3d right = right_unnormalized.normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Camera camera;
  camera.name = std::move(name);
  camera.width = width;
  camera.height = height;
  camera.K << focal_px, 0.0, principal_point.x(), 0.0, focal_px, principal_point.y(), 0.0, 0.0, 1.0;
  camera.R.row(0) = right.transpose();
  camera.R.row(1) = down.transpose();
  camera.R.row(2) = forward.transpose();
  camera.t = -camera.R * center;
  return camera;
}

}  // namespace swarmtrack
