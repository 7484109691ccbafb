#pragma once

#include "core/geometry/stereo_rig.h"

#include <Eigen/Core>

#include <limits>

namespace swarmtrack {

struct Triangulation {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d point = Eigen::Vector3d::Constant(kNaN);  // world point
  double left_error_px = kNaN, right_error_px = kNaN;       // reprojection errors
  bool behind_camera = false;  // the point is behind at least one camera
  bool ok = false;             // false for weak rigs or degenerate rays
};

// DLT initial estimate, then Gauss-Newton/LM refinement of reprojection error
// (with distortion). Pixels are distorted, as detected.
Triangulation Triangulate(const StereoRig& rig, const Eigen::Vector2d& left_pixel,
                          const Eigen::Vector2d& right_pixel);

// Linear (DLT) triangulation on undistorted normalized points; false for
// parallel rays or a point at infinity.
bool TriangulateLinear(const StereoRig& rig, const Eigen::Vector2d& left_normalized,
                       const Eigen::Vector2d& right_normalized, Eigen::Vector3d* point);

}  // namespace swarmtrack
