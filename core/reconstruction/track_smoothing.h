#pragma once

#include "core/tracks/track_set.h"

#include <vector>

namespace swarmtrack {

// The weight w of SmoothTrackPositions for one trajectory, from its second
// differences d_t = x_{t-1} - 2 x_t + x_{t+1} (3D, over runs of observed
// consecutive frames): w = -C1 / C0 clamped to [0, 2/3], with C0 the mean of
// d_t . d_t and C1 the mean of d_t . d_{t+1}. With white position noise of
// variance s^2 per axis and white accelerations a, C0 = 18 s^2 + E|a|^2 and
// C1 = -12 s^2, and w = 12 s^2 / C0 is the weight that minimises the
// expected error of x_t + (w / 2) d_t: 2/3 (the mean of three frames) for
// pure noise, 0 when the points are exact. 0 with fewer than `min_pairs`
// consecutive pairs of second differences.
double SmoothingWeight(const std::vector<TrackPoint>& points, int min_pairs = 8);

// Lowers the triangulation noise of a trajectory: each 3D position with
// observed (not interpolated) points at both neighbouring frames becomes
// x_t + (w / 2) d_t of the original positions, w = SmoothingWeight(points).
// End points, points next to a gap and points without a 3D position keep
// theirs; image positions are not changed (they stay the blobs the point was
// made from).
void SmoothTrackPositions(std::vector<TrackPoint>* points);

}  // namespace swarmtrack
