#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <vector>

namespace swarmtrack {

// A potential stereo correspondence: one left and one right blob whose
// epipolar cost rho(p) = (L1 + L2) / 2 is below eps_e.
struct Pairing {
  int left = -1;    // left detection index in its frame
  int right = -1;   // right detection index in its frame
  double cost = 0;  // rho(p), ideal pixels
  // Linear triangulation of the two blobs; NaN in a weak rig.
  Eigen::Vector3d point = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

// The blobs of one stereo frame, undistorted once, and all of its pairings.
struct FramePairings {
  int64_t frame = 0;
  std::vector<Detection> left, right;                    // as detected
  std::vector<Eigen::Vector2d> left_ideal, right_ideal;  // undistorted pixels
  std::vector<Pairing> pairings;                         // sorted by (left, right)

  int BlobCount() const { return static_cast<int>(left.size() + right.size()); }
};

// Finds every pairing with rho < eps_e. Right blobs are bucketed in a grid
// and only the cells within 2 eps_e of each left blob's epipolar line are
// visited (rho < eps_e implies L2 < 2 eps_e), so the work grows with the
// number of pairings rather than with S1 x S2. Pairings whose 3D point lies
// behind a camera are dropped (metric rigs only).
//
// A blob marked merged stands for objects whose centres lie up to
// `merged_margin_px` from it, so the gate of a pairing with a merged blob is
// widened to eps_e + merged_margin_px, and its cost is rho scaled to that gate:
// rho eps_e / (eps_e + merged_margin_px), below eps_e like every other.
FramePairings FindPairings(const StereoRig& rig, int64_t frame, std::vector<Detection> left,
                           std::vector<Detection> right, double epipolar_threshold_px,
                           double merged_margin_px = 0.0);

}  // namespace swarmtrack
