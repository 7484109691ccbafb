#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/reconstruction/frame_pairings.h"
#include "core/tracks/track_set.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace swarmtrack {

// What the cameras saw in the frames that a joined trajectory's gap spans:
// the blobs of the last few frames and how many emitted points use each.
// A point interpolated across the gap is moved onto the nearest unused blob
// that one camera saw within `radius_px` of its projection: onto that
// camera's ray, at the ray's point nearest to the interpolated position
// (flag kFlagOneView); where both cameras saw such a blob, onto the two
// blobs' triangulation when it lies within `max_distance` of the
// interpolation (no flag: an ordinary point the joint search left out).
// Metric rigs only; memory is bounded by `frames_kept`.
class GapEvidence {
 public:
  GapEvidence(const StereoRig& rig, double radius_px, double max_distance, int frames_kept);

  // The next emitted frame and the pairing of each slot there (kDummy for none).
  void AddFrame(const FramePairings& frame, const std::vector<int32_t>& pairing_of_slot);
  // Moves `point` (interpolated, at a frame still kept) onto what the
  // cameras saw; `trimmed` is the point a join removed from that frame, whose
  // blobs are free again. True when the point was moved.
  bool Place(TrackPoint* point, const TrackPoint* trimmed);

 private:
  struct Seen {
    int64_t frame = 0;
    std::vector<Detection> blobs[2];        // as detected (distorted pixels)
    std::vector<Eigen::Vector2d> ideal[2];  // undistorted
    std::vector<int> uses[2];               // emitted points per blob
  };
  Seen* Find(int64_t frame);
  // The nearest unused blob of `view` within the radius of `ideal_pixel`, or -1.
  int NearestFree(const Seen& seen, int view, const Eigen::Vector2d& ideal_pixel) const;
  // The point of `view`'s ray through blob `blob` nearest to `near`.
  Eigen::Vector3d OnRay(const Seen& seen, int view, int blob, const Eigen::Vector3d& near) const;

  const StereoRig& rig_;
  double radius_px_;
  double max_distance_;
  size_t frames_kept_;
  std::deque<Seen> frames_;  // oldest first
};

}  // namespace swarmtrack
