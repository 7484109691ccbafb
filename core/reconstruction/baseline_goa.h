#pragma once

#include "core/base/progress.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace swarmtrack {

// A frame-to-frame tracker for point-like objects after Veenman, Reinders and
// Backer's GOA ("Resolving motion correspondence for densely moving points",
// 2001): at each frame, an optimal assignment between the active tracks and
// the new points under Sethi and Jain's smooth-motion cost, where a track may
// take a "missing" option at cost max_cost instead (GOA's virtual points).
// Used by the RT (3D) and TR (2D, z = 0) baselines. Units are those of the
// points: world units per frame in 3D, pixels per frame on an image plane.
struct GoaOptions {
  // Largest step per frame between consecutive points of a track. The
  // default is 1.75 v at the protocol's v = 0.02 m/frame (speeds reach 1.5 v).
  double max_displacement = 0.035;
  // phi_max: a track takes its missing option rather than a point costing more.
  double max_cost = 0.1;
  // Weight w of the direction change in the smooth-motion cost; the rest
  // (1 - w) weighs the speed change.
  double direction_weight = 0.1;
  // Frames a track may go without a point before it ends; gaps are filled
  // by linear interpolation.
  int max_missed_frames = 2;
  // Tracks with fewer observed points are dropped as spurious.
  int min_observed = 3;

  std::vector<std::string> Validate() const;
};

struct GoaPoint {
  FrameIndex frame = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int index = -1;  // index of the point in its frame's input, -1 when interpolated
};

using GoaTrack = std::vector<GoaPoint>;  // sorted by frame, one point per frame

// Sethi and Jain's smooth-motion cost of moving on by `next_step` after
// `previous_step` (both per frame): w (1 - cos angle) / 2 + (1 - w) (1 - 2
// sqrt(|a| |b|) / (|a| + |b|)), in [0, 1].
double SmoothMotionCost(const Eigen::Vector3d& previous_step, const Eigen::Vector3d& next_step,
                        double direction_weight);

// Tracks points_per_frame[f] (the points of frame f). Tracks are returned
// in order of their first frame, then of their first point's index. Throws
// Error(kInvalidArgument) for invalid options and Error(kCancelled) when
// `stop` is requested (checked once per frame).
std::vector<GoaTrack> TrackGoa(const std::vector<std::vector<Eigen::Vector3d>>& points_per_frame,
                               const GoaOptions& options, const StopToken& stop = StopToken());

}  // namespace swarmtrack
