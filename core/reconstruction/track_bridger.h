#pragma once

#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace swarmtrack {

// How trajectories interrupted for a few frames are joined.
struct BridgeSettings {
  int max_gap = 2;     // most missing frames between the two pieces; < 0 = never join
  double gate = 1.0;   // largest mean extrapolation error per frame of the gap + 1
  int min_length = 2;  // fewest points of the ended piece (short pieces are mostly ghosts)
  bool metric = true;  // compare 3D positions; false: both image positions (weak rig)
  // Image sizes (0: unknown). A gap is filled only where the interpolated
  // positions lie inside both images: an object that left a view is not invented.
  int left_width = 0, left_height = 0, right_width = 0, right_height = 0;
};

// Joins a trajectory that ended and one that begins up to max_gap frames later
// when each piece's constant-velocity extrapolation over the gap reaches the
// other: the mean of |p_e + (g + 1) u - q_b| and |q_b - (g + 1) w - p_e|, with
// p_e, u the end point and velocity of the ended piece, q_b, w the first point
// and velocity of the new one and g the missing frames, must not exceed
// gate * (g + 1). The missing frames are filled by cubic Hermite interpolation
// with those velocities and flagged kFlagInterpolated. These interruptions
// are mostly frames where a pairing does not exist (a blob merged with a
// neighbour's in one view moves rho over eps_e) or could not be kept. A gap
// in which the object would lie outside an image is not filled: it left the
// view (the protocol's ground truth also ends a trajectory there).
//
// Streaming: an ended trajectory waits max_gap + 2 frames for a continuation
// (a new piece is judged at its second frame), then goes out. Memory is
// bounded by the trajectories that end within that delay. Deterministic:
// a new piece takes the nearest waiting piece (then the earliest ended).
class TrackBridger {
 public:
  using EmitCallback = std::function<void(std::vector<TrackPoint>&&)>;

  TrackBridger(BridgeSettings settings, EmitCallback on_emit);

  // A trajectory ended (points sorted by frame, at least one).
  void Ended(std::vector<TrackPoint>&& points);
  // A trajectory that has just reached its second frame: when a waiting
  // piece continues into it, that piece and the filled frames are put in
  // front of `points` (which then is the joined trajectory) and true is returned.
  bool Continue(std::vector<TrackPoint>* points);
  // Every frame up to `frame` has been seen: emits the pieces that can no
  // longer be continued.
  void Advance(int64_t frame);
  // Emits everything that waits.
  void Finish();

  int64_t Bridges() const { return bridges_; }               // joins made
  int64_t FilledFrames() const { return filled_; }           // interpolated points added
  int64_t WaitingPoints() const { return waiting_points_; }  // points held right now

 private:
  Eigen::Vector4d Position(const TrackPoint& point) const;
  // The points filling the gap between `end` (after `before_end`) and `first`
  // (before `second`); false when one of them lies outside an image.
  bool Fill(const TrackPoint& before_end, const TrackPoint& end, const TrackPoint& first,
            const TrackPoint& second, std::vector<TrackPoint>* filled) const;
  double Distance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const;

  BridgeSettings settings_;
  EmitCallback on_emit_;
  std::deque<std::vector<TrackPoint>> waiting_;  // ended pieces, in the order they ended
  int64_t bridges_ = 0;
  int64_t filled_ = 0;
  int64_t waiting_points_ = 0;
};

}  // namespace swarmtrack
