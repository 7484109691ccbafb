#include "core/tracks/reprojection_error.h"

#include <cmath>
#include <limits>

namespace swarmtrack {

double PointReprojectionError(const TrackPoint& point, const StereoRig& rig) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!point.HasPosition()) return kNaN;
  double sum = 0;
  int count = 0;
  if (point.HasLeft()) {
    sum += (rig.left.Project(point.position) - point.left).norm();
    ++count;
  }
  if (point.HasRight()) {
    sum += (rig.right.Project(point.position) - point.right).norm();
    ++count;
  }
  return count > 0 ? sum / count : kNaN;
}

double MeanReprojectionError(const Track& track, const StereoRig& rig) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!rig.HasMetric()) return kNaN;
  double sum = 0;
  int count = 0;
  for (const TrackPoint& point : track.points) {
    const double error = PointReprojectionError(point, rig);
    if (std::isnan(error)) continue;
    sum += error;
    ++count;
  }
  return count > 0 ? sum / count : kNaN;
}

}  // namespace swarmtrack
