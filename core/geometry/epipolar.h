#pragma once

#include "core/geometry/stereo_rig.h"

#include <Eigen/Core>

#include <vector>

namespace swarmtrack {

// Epipolar geometry for metric and weak rigs alike: everything here uses F
// and the lens distortion only. Pixels passed in are distorted (as detected);
// in a weak rig the distortion is zero.

// Homogeneous line (a,b,c), a^2+b^2=1, in IDEAL pixels of the other view.
Eigen::Vector3d EpipolarLine(const StereoRig& rig, View from, const Eigen::Vector2d& pixel);
// Distance in px of a (distorted) pixel in view `to` to the epipolar line of
// `pixel` in `from` (both undistorted first).
double EpipolarDistance(const StereoRig& rig, View from, const Eigen::Vector2d& from_pixel,
                        const Eigen::Vector2d& to_pixel);
// The paper's pairing cost rho(p) = (L1 + L2) / 2 in pixels.
double PairingCost(const StereoRig& rig, const Eigen::Vector2d& left_pixel,
                   const Eigen::Vector2d& right_pixel);
// Same, on already-undistorted (ideal) pixels: the fast path for thousands of pairs.
double PairingCostIdeal(const Eigen::Matrix3d& F, const Eigen::Vector2d& left_ideal,
                        const Eigen::Vector2d& right_ideal);
// The epipolar curve with lens distortion applied, sampled as a polyline in the
// distorted pixel coordinates of the other view, clipped to its image. Empty
// when the line misses the image.
std::vector<Eigen::Vector2d> EpipolarCurve(const StereoRig& rig, View from,
                                           const Eigen::Vector2d& pixel, double step_px = 4.0);

}  // namespace swarmtrack
