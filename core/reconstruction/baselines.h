#pragma once

#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/reconstruction/baseline_goa.h"
#include "core/tracks/track_set.h"

#include <string>
#include <vector>

namespace swarmtrack {

// The three methods the paper compares with ("Methods for comparison"). Each
// takes the same detections and metric rig as ours and returns tracks in the
// tracks format (3D positions, the 2D points they came from, detection
// indices; filled-in frames are flagged interpolated), ids 0, 1, ... in
// order of first frame. The defaults suit the protocol scenario at v = 0.02
// (speed up to 0.03 m/frame, about 25 px/frame) and were chosen by a small
// sweep there (N = 50, theta = 0.7, seeds 1-3); scale the displacement gates
// (tracker.max_displacement, search_radius_px, stitch gates) with the speed.
// Each throws Error(kInvalidArgument) for invalid options or
// a weak rig, and Error(kCancelled) when `stop` is requested (checked once
// per frame and stage).

// The GOA defaults on an image plane, in pixels.
GoaOptions ImagePlaneGoaOptions();

// Reconstruction-Tracking: per frame, stereo matching by a linear assignment
// minimising the total epipolar pairing cost, triangulation, then GOA in 3D.
struct RtOptions {
  // eps_e: largest pairing cost (mean of both epipolar distances, px) of a match;
  // also the cost of leaving a left detection unmatched.
  double epipolar_gate_px = 4.0;
  // The 3D tracker, in world units (metres per frame).
  GoaOptions tracker;
  // Largest reprojection error of a triangulated match, px.
  double max_reprojection_px = 3.0;

  std::vector<std::string> Validate() const;
};

TrackSet ReconstructRt(const DetectionSequence& left, const DetectionSequence& right,
                       const StereoRig& rig, const RtOptions& options,
                       const StopToken& stop = StopToken());

// Tracking-Reconstruction: GOA with the smooth-motion model on each image,
// then an optimal assignment of left to right 2D tracks on their mean
// pairing cost over the frames they share, then triangulation of each pair.
struct TrOptions {
  // The 2D tracker, in pixels per frame.
  GoaOptions tracker = ImagePlaneGoaOptions();
  // Largest mean pairing cost (px) of two matched 2D tracks over their overlap;
  // also the cost of leaving a left track unmatched.
  double track_gate_px = 4.0;
  // Fewest shared frames for two 2D tracks to be matched.
  int min_overlap = 3;

  std::vector<std::string> Validate() const;
};

TrackSet ReconstructTr(const DetectionSequence& left, const DetectionSequence& right,
                       const StereoRig& rig, const TrOptions& options,
                       const StopToken& stop = StopToken());

// Tracking-Reconstruction-Stitching: 2D tracking only while unambiguous, so
// tracks are cut into segments wherever another detection comes close;
// segment matching by epipolar consistency; triangulation; then stitching of
// the 3D segments across gaps of up to max_gap frames (extrapolation from
// both sides, optimal assignment), the gaps filled by cubic interpolation.
struct TrsOptions {
  // Where a one-point segment looks for its next point, px per frame.
  double search_radius_px = 25.0;
  // A longer segment continues only when exactly one detection lies this
  // close to its constant-velocity prediction, px.
  double ambiguity_radius_px = 10.0;
  // Segments with fewer points are not matched (too short to disambiguate).
  int min_segment_length = 3;
  // Largest mean pairing cost (px) of two matched 2D segments.
  double segment_gate_px = 3.0;
  // Assignment rounds: later rounds match the parts of segments still unpaired.
  int matching_rounds = 3;
  // Longest gap, in frames, that stitching bridges (paper: 10).
  int max_gap = 10;
  // Largest extrapolation error of a stitch across a one-frame gap, world units.
  double stitch_gate = 0.02;
  // Added to stitch_gate per further missing frame, world units.
  double stitch_gate_per_frame = 0.004;

  std::vector<std::string> Validate() const;
};

TrackSet ReconstructTrs(const DetectionSequence& left, const DetectionSequence& right,
                        const StereoRig& rig, const TrsOptions& options,
                        const StopToken& stop = StopToken());

}  // namespace swarmtrack
