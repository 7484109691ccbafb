#pragma once

#include "core/tracks/track_set.h"

#include <vector>

namespace swarmtrack {

// The weight w of SmoothTrackPositions for one trajectory, from its second
// differences d_t = x_{t-1} - 2 x_t + x_{t+1} (3D, over runs of observed
// consecutive frames, leaving out every d_t that touches a point marked in
// `unreliable`, e.g. one made from a merged blob: such points are outliers,
// not white noise). White position noise of variance s^2 per axis gives
// C0 = E[d_t . d_t] = 18 s^2 + E|a|^2, C1 = E[d_t . d_{t+1}] = -12 s^2 and
// C2 = E[d_t . d_{t+2}] = 3 s^2; white accelerations a add only to C0. s^2 is
// the least-squares fit (-4 C1 + C2) / 51 of the sample C1 and C2, and w =
// 12 s^2 / C0 (clamped to 2/3, the mean of three frames for pure noise) is
// the weight that minimises the expected error of x_t + (w / 2) d_t. w = 0
// when s^2 is below `min_z` standard errors (so a track whose noise is small
// against its accelerations is left alone) or with fewer than `min_pairs`
// pairs of second differences two frames apart.
double SmoothingWeight(const std::vector<TrackPoint>& points,
                       const std::vector<bool>& unreliable = {}, int min_pairs = 8,
                       double min_z = 3.0);

// The weight w_o of SmoothTrackPositions for the points marked in
// `unreliable` whose neighbours are usable: their second differences r_t
// carry the outlier 4 times beside the accelerations, so w_o = 1 - C0 / E|r|^2
// (clamped to [0, 1]; C0 from the usable points) minimises the expected error
// of x_t + (w_o / 2) r_t. 0 with fewer than 3 such points or fewer than
// `min_pairs` usable second differences.
double OutlierWeight(const std::vector<TrackPoint>& points, const std::vector<bool>& unreliable,
                     int min_pairs = 8);

// Lowers the triangulation noise of a trajectory: each 3D position with
// observed (not interpolated) points at both neighbouring frames becomes
// x_t + (w / 2) d_t of the original positions, w = SmoothingWeight(points,
// unreliable) (estimated without the points marked in `unreliable`, empty =
// none marked); a marked point between two unmarked ones becomes
// x_t + (w_o / 2) d_t, w_o the larger of w and OutlierWeight(points,
// unreliable). End points, points next to a gap and points without a 3D
// position keep theirs; image positions are not changed (they stay the blobs
// the point was made from).
void SmoothTrackPositions(std::vector<TrackPoint>* points,
                          const std::vector<bool>& unreliable = {});

}  // namespace swarmtrack
