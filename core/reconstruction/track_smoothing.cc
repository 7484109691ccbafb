#include "core/reconstruction/track_smoothing.h"

namespace swarmtrack {

void SmoothTrackPositions(std::vector<TrackPoint>* points) {
  std::vector<TrackPoint>& track = *points;
  if (track.size() < 3) return;
  const auto observed = [](const TrackPoint& point) {
    return point.HasPosition() && !point.HasFlag(kFlagInterpolated);
  };
  // Runs over the originals: the previous original is kept aside.
  Eigen::Vector3d previous = track[0].position;
  for (size_t i = 1; i + 1 < track.size(); ++i) {
    const Eigen::Vector3d original = track[i].position;
    const TrackPoint& before = track[i - 1];
    const TrackPoint& after = track[i + 1];
    if (observed(track[i]) && observed(before) && observed(after) &&
        before.frame + 1 == track[i].frame && track[i].frame + 1 == after.frame) {
      track[i].position = 0.25 * (previous + 2.0 * original + after.position);
    }
    previous = original;
  }
}

}  // namespace swarmtrack
