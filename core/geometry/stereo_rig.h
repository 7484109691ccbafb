#pragma once

#include "core/geometry/camera.h"

#include <Eigen/Core>

#include <string>

namespace swarmtrack {

// Two cameras, left first. A metric rig has full cameras; a weak rig only
// knows F (and the image sizes), so it supports epipolar distances but no 3D.
struct StereoRig {
  std::string units = "m";  // world unit of t and of triangulated points
  Camera left, right;       // in weak calibration only name/width/height are meaningful
  bool weak = false;        // true: only F is known, no 3D
  // x_right^T F x_left = 0 on ideal (undistorted) pixels; Frobenius norm 1.
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();

  bool HasMetric() const { return !weak; }
  void UpdateFundamental();           // F from the two cameras (E is Essential())
  Eigen::Matrix3d Essential() const;  // x_right_n^T E x_left_n = 0 on normalized points
  // right_from_left relative pose: x_right_cam = R_rel * x_left_cam + t_rel.
  Eigen::Matrix3d RelativeRotation() const;
  Eigen::Vector3d RelativeTranslation() const;
  double Baseline() const;  // distance between the camera centres

  const Camera& camera(int index) const { return index == 0 ? left : right; }
  Camera& camera(int index) { return index == 0 ? left : right; }
};

enum class View { kLeft = 0, kRight = 1 };

inline View OtherView(View view) { return view == View::kLeft ? View::kRight : View::kLeft; }
inline const Camera& CameraOf(const StereoRig& rig, View view) {
  return view == View::kLeft ? rig.left : rig.right;
}

// Fundamental matrix of two metric cameras (x_right^T F x_left = 0), Frobenius norm 1.
Eigen::Matrix3d FundamentalFromCameras(const Camera& left, const Camera& right);

}  // namespace swarmtrack
