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
  // Points a new piece has when it is judged (its caller calls Continue then,
  // or when it ends shorter); its velocity comes from its first three points.
  int judge_length = 2;
  // A join must be this many times better than the new piece's next
  // candidate (another waiting piece); 1 = take the best, as long as it
  // passes the gate.
  double ambiguity_ratio = 1.0;
  // Points that may be dropped from each side of a join: the last points of
  // the ended piece and the first of the new one are where a ghost pairing
  // sits when the object was lost in one view (its blob paired with a
  // neighbour's). A trimmed join must beat the untrimmed one by this factor
  // per point trimmed; the dropped frames are filled like the gap.
  int max_trim = 0;
  double trim_gain = 2.0;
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
// gate * (g + 1). Velocities are the slope over the last (first) three
// points, or two when a piece has no more. The missing frames are filled by
// cubic Hermite interpolation with those velocities and flagged
// kFlagInterpolated; a GapEvidence callback may then place a filled point
// on what one camera saw there (flag kFlagOneView). These interruptions
// are mostly frames where a pairing does not exist (a blob merged with a
// neighbour's in one view moves rho over eps_e) or could not be kept. A gap
// in which the object would lie outside an image is not filled: it left the
// view (the protocol's ground truth also ends a trajectory there).
//
// Streaming: an ended trajectory waits max_gap + judge_length frames for a
// continuation (a new piece is judged at its judge_length-th frame), then goes out. Memory is
// bounded by the trajectories that end within that delay. Deterministic:
// a new piece takes the nearest waiting piece (then the earliest ended).
class TrackBridger {
 public:
  using EmitCallback = std::function<void(std::vector<TrackPoint>&&)>;
  // Called for each point that fills a gap, after interpolation: may move it
  // onto a blob that one camera saw there (and set kFlagOneView), given the
  // point removed from that frame by a trim (or null). Returns false to keep
  // the interpolated point.
  using GapEvidence = std::function<bool(TrackPoint* filled, const TrackPoint* trimmed)>;

  TrackBridger(BridgeSettings settings, EmitCallback on_emit, GapEvidence evidence = {});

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
  int64_t FilledFrames() const { return filled_; }           // points added in gaps
  int64_t OneViewFrames() const { return one_view_; }        // of those, placed on one view's blob
  int64_t TrimmedPoints() const { return trimmed_; }         // points dropped by trims
  int64_t WaitingPoints() const { return waiting_points_; }  // points held right now

 private:
  Eigen::Vector4d Position(const TrackPoint& point) const;
  struct Join;
  // The best join of `piece` into `points` over the allowed trims.
  bool BestJoin(const std::vector<TrackPoint>& piece, const std::vector<TrackPoint>& points,
                Join* join) const;
  // The interpolated points filling the gap of a join (before any evidence);
  // false when one of them lies outside an image.
  bool Fill(const std::vector<TrackPoint>& piece, const std::vector<TrackPoint>& points,
            const Join& join, std::vector<TrackPoint>* filled) const;
  double Distance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const;

  BridgeSettings settings_;
  EmitCallback on_emit_;
  GapEvidence evidence_;
  std::deque<std::vector<TrackPoint>> waiting_;  // ended pieces, in the order they ended
  int64_t bridges_ = 0;
  int64_t filled_ = 0;
  int64_t one_view_ = 0;
  int64_t trimmed_ = 0;
  int64_t waiting_points_ = 0;
};

}  // namespace swarmtrack
