#include "core/reconstruction/track_smoothing.h"

#include <algorithm>

namespace swarmtrack {
namespace {

bool Observed(const TrackPoint& point) {
  return point.HasPosition() && !point.HasFlag(kFlagInterpolated);
}

// d_i for inner points with observed consecutive neighbours; `valid` marks them.
void SecondDifferences(const std::vector<TrackPoint>& track, std::vector<Eigen::Vector3d>* d,
                       std::vector<bool>* valid) {
  d->assign(track.size(), Eigen::Vector3d::Zero());
  valid->assign(track.size(), false);
  for (size_t i = 1; i + 1 < track.size(); ++i) {
    const TrackPoint& before = track[i - 1];
    const TrackPoint& after = track[i + 1];
    if (!Observed(before) || !Observed(track[i]) || !Observed(after) ||
        before.frame + 1 != track[i].frame || track[i].frame + 1 != after.frame) {
      continue;
    }
    (*d)[i] = before.position - 2.0 * track[i].position + after.position;
    (*valid)[i] = true;
  }
}

double WeightOf(const std::vector<Eigen::Vector3d>& d, const std::vector<bool>& valid,
                int min_pairs) {
  double c0 = 0, c1 = 0;
  int n0 = 0, n1 = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (!valid[i]) continue;
    c0 += d[i].squaredNorm();
    ++n0;
    if (i + 1 < d.size() && valid[i + 1]) {
      c1 += d[i].dot(d[i + 1]);
      ++n1;
    }
  }
  if (n1 < min_pairs || !(c0 > 0)) return 0.0;
  return std::clamp(-(c1 / n1) / (c0 / n0), 0.0, 2.0 / 3.0);
}

}  // namespace

double SmoothingWeight(const std::vector<TrackPoint>& points, int min_pairs) {
  std::vector<Eigen::Vector3d> d;
  std::vector<bool> valid;
  SecondDifferences(points, &d, &valid);
  return WeightOf(d, valid, min_pairs);
}

void SmoothTrackPositions(std::vector<TrackPoint>* points) {
  std::vector<Eigen::Vector3d> d;
  std::vector<bool> valid;
  SecondDifferences(*points, &d, &valid);
  const double w = WeightOf(d, valid, 8);
  if (w == 0) return;
  for (size_t i = 0; i < points->size(); ++i) {
    if (valid[i]) (*points)[i].position += 0.5 * w * d[i];
  }
}

}  // namespace swarmtrack
