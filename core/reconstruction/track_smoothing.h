#pragma once

#include "core/tracks/track_set.h"

#include <vector>

namespace swarmtrack {

// Lowers the triangulation noise of a trajectory: each 3D position with
// observed (not interpolated) points at both neighbouring frames becomes
// (x_{t-1} + 2 x_t + x_{t+1}) / 4 of the original positions. This removes
// about 40 % of independent per-frame noise and shifts a point by a quarter
// of its frame-to-frame acceleration, which at the protocol's speeds is well
// below the noise. End points, points next to a gap and points without a 3D
// position keep theirs; image positions are not changed (they stay the blobs
// the point was made from).
void SmoothTrackPositions(std::vector<TrackPoint>* points);

}  // namespace swarmtrack
