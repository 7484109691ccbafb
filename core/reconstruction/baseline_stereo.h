#pragma once

#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/reconstruction/baseline_goa.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace swarmtrack {

// Pieces shared by the TR and TRS baselines.

// A 2D track on one image over the contiguous frames first .. first + size - 1.
struct ImageTrack {
  FrameIndex first = 0;
  std::vector<Eigen::Vector2d> pixels;  // as detected (distorted)
  std::vector<Eigen::Vector2d> ideal;   // undistorted, for pairing costs
  std::vector<int> indices;             // detection index, -1 when interpolated

  int size() const { return static_cast<int>(pixels.size()); }
  FrameIndex last() const { return first + size() - 1; }
};

// A left and a right 2D track matched over the frames first .. last.
struct ImageTrackPair {
  int left = 0;
  int right = 0;
  FrameIndex first = 0;
  FrameIndex last = 0;
  double cost = 0;  // mean pairing cost over first .. last, px
};

// Throws Error(kInvalidArgument) unless the rig has metric cameras.
void RequireMetricRig(const StereoRig& rig, const std::string& method);
// Throws Error(kCancelled) when stop is requested.
void ThrowIfStopped(const StopToken& stop, const std::string& method);

// The detections of each frame as points (x, y, 0) for TrackGoa.
std::vector<std::vector<Eigen::Vector3d>> DetectionPoints(const DetectionSequence& detections);
// GOA tracks (contiguous: gaps interpolated) as image tracks.
std::vector<ImageTrack> ToImageTracks(const std::vector<GoaTrack>& tracks, const Camera& camera);

// Matches left to right tracks by epipolar consistency: each round is an
// optimal assignment on the mean pairing cost over the longest run of
// frames the two share and neither has used in an earlier round; a pair
// needs min_overlap such frames and a mean cost below gate_px, and leaving a
// left track unmatched costs gate_px. rounds = 1 is a plain one-to-one matching.
std::vector<ImageTrackPair> MatchImageTracks(const std::vector<ImageTrack>& left,
                                             const std::vector<ImageTrack>& right,
                                             const StereoRig& rig, double gate_px, int min_overlap,
                                             int rounds);

// The 3D points of a matched pair: triangulated per frame (frames whose
// triangulation fails are left out); a frame where either side was
// interpolated is flagged interpolated.
std::vector<TrackPoint> TriangulatePair(const ImageTrack& left, const ImageTrack& right,
                                        FrameIndex first, FrameIndex last, const StereoRig& rig);

// Tracks with ids 0, 1, ... in order of first frame (stable), empty ones dropped.
TrackSet NumberTracks(std::vector<std::vector<TrackPoint>> tracks);

}  // namespace swarmtrack
