#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <cstdint>

namespace swarmtrack {

// Tracks moved to another rig: each point's 3D position made again from its
// two image positions.
struct Retriangulation {
  TrackSet tracks;           // ids, labels, frames, pixels, indices and flags as before
  int64_t triangulated = 0;  // points with both image positions, placed by the new rig
  // Points with both image positions that do not triangulate in front of both
  // cameras (or a weakly calibrated rig): their position is now unknown (NaN).
  int64_t failed = 0;
  // Points without both image positions (e.g. imported 3D points): position kept.
  int64_t kept = 0;
};

// Re-triangulates every point that has a left and a right image position
// with `rig` (Triangulate: distorted pixels, reprojection refinement).
Retriangulation RetriangulateTracks(const TrackSet& tracks, const StereoRig& rig);

}  // namespace swarmtrack
