#include "core/reconstruction/track_smoothing.h"

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr int kMinPairs = 8;     // SmoothingWeight's default min_pairs
constexpr double kMinZ = 3.0;    // SmoothingWeight's default min_z
constexpr int kMinOutliers = 3;  // fewest repairable unreliable points for OutlierWeight

bool Usable(const std::vector<TrackPoint>& track, const std::vector<bool>& unreliable, size_t i) {
  const TrackPoint& point = track[i];
  return point.HasPosition() && !point.HasFlag(kFlagInterpolated) &&
         (unreliable.empty() || !unreliable[i]);
}

// d_i for inner points with usable consecutive neighbours; `valid` marks them.
void SecondDifferences(const std::vector<TrackPoint>& track, const std::vector<bool>& unreliable,
                       std::vector<Eigen::Vector3d>* d, std::vector<bool>* valid) {
  d->assign(track.size(), Eigen::Vector3d::Zero());
  valid->assign(track.size(), false);
  for (size_t i = 1; i + 1 < track.size(); ++i) {
    if (!Usable(track, unreliable, i - 1) || !Usable(track, unreliable, i) ||
        !Usable(track, unreliable, i + 1) || track[i - 1].frame + 1 != track[i].frame ||
        track[i].frame + 1 != track[i + 1].frame) {
      continue;
    }
    (*d)[i] = track[i - 1].position - 2.0 * track[i].position + track[i + 1].position;
    (*valid)[i] = true;
  }
}

// Mean and variance of the mean of d_i . d_{i + lag} over the valid pairs.
struct LagMoment {
  double mean = 0;
  double variance_of_mean = 0;
  int count = 0;
};

LagMoment Moment(const std::vector<Eigen::Vector3d>& d, const std::vector<bool>& valid,
                 size_t lag) {
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (size_t i = 0; i + lag < d.size(); ++i) {
    if (!valid[i] || !valid[i + lag]) continue;
    const double product = d[i].dot(d[i + lag]);
    sum += product;
    sum_sq += product * product;
    ++n;
  }
  LagMoment moment;
  moment.count = n;
  if (n == 0) return moment;
  moment.mean = sum / n;
  moment.variance_of_mean = std::max(0.0, sum_sq / n - moment.mean * moment.mean) / n;
  return moment;
}

double WeightOf(const std::vector<Eigen::Vector3d>& d, const std::vector<bool>& valid,
                int min_pairs, double min_z) {
  const LagMoment c0 = Moment(d, valid, 0);
  const LagMoment c1 = Moment(d, valid, 1);
  const LagMoment c2 = Moment(d, valid, 2);
  if (c2.count < min_pairs || !(c0.mean > 0)) return 0.0;
  const double noise = (-4.0 * c1.mean + c2.mean) / 51.0;
  const double noise_error = std::sqrt(16.0 * c1.variance_of_mean + c2.variance_of_mean) / 51.0;
  if (!(noise > min_z * noise_error) || !(noise > 0)) return 0.0;
  return std::min(12.0 * noise / c0.mean, 2.0 / 3.0);
}

// Second differences r_i at the unreliable points whose two neighbours are
// usable and consecutive; `at` marks them.
void OutlierDifferences(const std::vector<TrackPoint>& track, const std::vector<bool>& unreliable,
                        std::vector<Eigen::Vector3d>* r, std::vector<bool>* at) {
  r->assign(track.size(), Eigen::Vector3d::Zero());
  at->assign(track.size(), false);
  if (unreliable.empty()) return;
  for (size_t i = 1; i + 1 < track.size(); ++i) {
    const TrackPoint& point = track[i];
    if (!unreliable[i] || !point.HasPosition() || point.HasFlag(kFlagInterpolated) ||
        !Usable(track, unreliable, i - 1) || !Usable(track, unreliable, i + 1) ||
        track[i - 1].frame + 1 != point.frame || point.frame + 1 != track[i + 1].frame) {
      continue;
    }
    (*r)[i] = track[i - 1].position - 2.0 * point.position + track[i + 1].position;
    (*at)[i] = true;
  }
}

// With outlier variance S^2 at the unreliable points, E|r|^2 = C0 + 4 S^2
// (C0 of the usable points, which also holds the accelerations), and the
// weight minimising the expected error of x_i + (w / 2) r_i is
// S^2 / (S^2 + C0 / 4) = 1 - C0 / E|r|^2.
double OutlierWeightOf(const std::vector<Eigen::Vector3d>& d, const std::vector<bool>& valid,
                       const std::vector<Eigen::Vector3d>& r, const std::vector<bool>& at,
                       int min_pairs) {
  const LagMoment c0 = Moment(d, valid, 0);
  const LagMoment outliers = Moment(r, at, 0);
  if (c0.count < min_pairs || outliers.count < kMinOutliers || !(outliers.mean > 0)) return 0.0;
  return std::clamp(1.0 - c0.mean / outliers.mean, 0.0, 1.0);
}

}  // namespace

double OutlierWeight(const std::vector<TrackPoint>& points, const std::vector<bool>& unreliable,
                     int min_pairs) {
  std::vector<Eigen::Vector3d> d, r;
  std::vector<bool> valid, at;
  SecondDifferences(points, unreliable, &d, &valid);
  OutlierDifferences(points, unreliable, &r, &at);
  return OutlierWeightOf(d, valid, r, at, min_pairs);
}

double SmoothingWeight(const std::vector<TrackPoint>& points, const std::vector<bool>& unreliable,
                       int min_pairs, double min_z) {
  std::vector<Eigen::Vector3d> d;
  std::vector<bool> valid;
  SecondDifferences(points, unreliable, &d, &valid);
  return WeightOf(d, valid, min_pairs, min_z);
}

void SmoothTrackPositions(std::vector<TrackPoint>* points, const std::vector<bool>& unreliable) {
  std::vector<Eigen::Vector3d> d;
  std::vector<bool> valid;
  SecondDifferences(*points, unreliable, &d, &valid);
  std::vector<Eigen::Vector3d> r;
  std::vector<bool> at;
  OutlierDifferences(*points, unreliable, &r, &at);
  const double w = WeightOf(d, valid, kMinPairs, kMinZ);
  const double w_outlier = std::max(w, OutlierWeightOf(d, valid, r, at, kMinPairs));
  // The weights come from the reliable points only; the corrections, from the
  // original positions, apply to every point between two observed ones.
  std::vector<Eigen::Vector3d> all;
  std::vector<bool> observed;
  SecondDifferences(*points, {}, &all, &observed);
  for (size_t i = 0; i < points->size(); ++i) {
    if (!observed[i]) continue;
    const double weight = at[i] ? w_outlier : w;
    if (weight > 0) (*points)[i].position += 0.5 * weight * all[i];
  }
}

}  // namespace swarmtrack
