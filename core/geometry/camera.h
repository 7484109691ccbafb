#pragma once

#include <Eigen/Core>

#include <string>

namespace swarmtrack {

using Vector5d = Eigen::Matrix<double, 5, 1>;
using Matrix3x4d = Eigen::Matrix<double, 3, 4>;

// Whether a pixel lies in a width x height image: inside [-0.5, width - 0.5) x
// [-0.5, height - 0.5), the centre of the top-left pixel being (0, 0).
bool IsInImage(const Eigen::Vector2d& pixel, int width, int height);

// Pinhole camera with OpenCV's 5-parameter distortion (k1 k2 p1 p2 k3).
// x_cam = R * x_world + t (cam_from_world), then K and dist. Pixels follow
// OpenCV: the centre of the top-left pixel is (0, 0). "Ideal" pixels are
// K * (undistorted normalized point), i.e. what a distortion-free camera with
// the same K would see.
struct Camera {
  std::string name;                                 // "left", "right" or the user's name
  int width = 0, height = 0;                        // image size in pixels
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  // intrinsics, upper triangular, K(2,2) = 1
  Vector5d dist = Vector5d::Zero();                 // k1 k2 p1 p2 k3
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // cam_from_world rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // cam_from_world translation

  Eigen::Vector3d Center() const;  // world position
  Eigen::Vector3d CamFromWorld(const Eigen::Vector3d& world) const;
  Eigen::Vector2d Project(const Eigen::Vector3d& world) const;  // distorted pixel
  // Project with the 2x3 Jacobian d(pixel)/d(world).
  Eigen::Vector2d Project(const Eigen::Vector3d& world,
                          Eigen::Matrix<double, 2, 3>* jacobian) const;
  bool IsInFront(const Eigen::Vector3d& world) const;  // positive depth
  // Inside [-0.5, width - 0.5) x [-0.5, height - 0.5): centre of top-left px is (0,0).
  bool IsInImage(const Eigen::Vector2d& pixel) const;
  bool HasDistortion() const;
  // Distorted -> ideal pixel (iterative, 1e-6 px inside the image).
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d DistortPixel(const Eigen::Vector2d& ideal_pixel) const;
  // Distorted pixel -> undistorted normalized image point (x/z, y/z).
  Eigen::Vector2d PixelToNormalized(const Eigen::Vector2d& pixel) const;
  Matrix3x4d ProjectionMatrix() const;  // K [R|t], maps world to ideal pixels

  // Distortion on normalized image points, with the optional 2x2 Jacobian.
  Eigen::Vector2d DistortNormalized(const Eigen::Vector2d& undistorted,
                                    Eigen::Matrix2d* jacobian = nullptr) const;
  Eigen::Vector2d UndistortNormalized(const Eigen::Vector2d& distorted) const;
  Eigen::Vector2d NormalizedToPixel(const Eigen::Vector2d& normalized) const;  // applies K only
  Eigen::Vector2d PixelToNormalizedNoDistortion(const Eigen::Vector2d& pixel) const;

  // A distortion-free camera at `center` looking at `target`; `up` points
  // up in the image (its projection is -y).
  static Camera LookAt(std::string name, int width, int height, double focal_px,
                       Eigen::Vector2d principal_point, const Eigen::Vector3d& center,
                       const Eigen::Vector3d& target, const Eigen::Vector3d& up);
};

}  // namespace swarmtrack
