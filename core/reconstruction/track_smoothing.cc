#include "core/reconstruction/track_smoothing.h"

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

constexpr int kMinPairs = 8;     // SmoothingWeight's default min_pairs
constexpr double kMinZ = 3.0;    // SmoothingWeight's default min_z
constexpr int kMinOutliers = 3;  // fewest repairable unreliable points for OutlierWeight

bool Observed(const TrackPoint& point) {
  return point.HasPosition() && !point.HasFlag(kFlagInterpolated);
}

// d_i at the inner points whose neighbours are observed at consecutive frames
// (`observed` marks them), and which of those are `reliable` (no point of the
// three marked unreliable) or an `outlier` (marked, its neighbours not).
struct SecondDifferences {
  std::vector<Eigen::Vector3d> d;
  std::vector<bool> observed, reliable, outlier;

  SecondDifferences(const std::vector<TrackPoint>& track, const std::vector<bool>& unreliable)
      : d(track.size(), Eigen::Vector3d::Zero()),
        observed(track.size(), false),
        reliable(track.size(), false),
        outlier(track.size(), false) {
    const auto marked = [&](size_t i) { return !unreliable.empty() && unreliable[i]; };
    for (size_t i = 1; i + 1 < track.size(); ++i) {
      if (!Observed(track[i - 1]) || !Observed(track[i]) || !Observed(track[i + 1]) ||
          track[i - 1].frame + 1 != track[i].frame || track[i].frame + 1 != track[i + 1].frame) {
        continue;
      }
      d[i] = track[i - 1].position - 2.0 * track[i].position + track[i + 1].position;
      observed[i] = true;
      const bool neighbours_marked = marked(i - 1) || marked(i + 1);
      reliable[i] = !marked(i) && !neighbours_marked;
      outlier[i] = marked(i) && !neighbours_marked;
    }
  }
};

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

// With outlier variance S^2 at the unreliable points, E|r|^2 = C0 + 4 S^2
// (C0 of the usable points, which also holds the accelerations), and the
// weight minimising the expected error of x_i + (w / 2) r_i is
// S^2 / (S^2 + C0 / 4) = 1 - C0 / E|r|^2.
double OutlierWeightOf(const SecondDifferences& differences, int min_pairs) {
  const LagMoment c0 = Moment(differences.d, differences.reliable, 0);
  const LagMoment outliers = Moment(differences.d, differences.outlier, 0);
  if (c0.count < min_pairs || outliers.count < kMinOutliers || !(outliers.mean > 0)) return 0.0;
  return std::clamp(1.0 - c0.mean / outliers.mean, 0.0, 1.0);
}

}  // namespace

double OutlierWeight(const std::vector<TrackPoint>& points, const std::vector<bool>& unreliable,
                     int min_pairs) {
  return OutlierWeightOf(SecondDifferences(points, unreliable), min_pairs);
}

double SmoothingWeight(const std::vector<TrackPoint>& points, const std::vector<bool>& unreliable,
                       int min_pairs, double min_z) {
  const SecondDifferences differences(points, unreliable);
  return WeightOf(differences.d, differences.reliable, min_pairs, min_z);
}

void SmoothTrackPositions(std::vector<TrackPoint>* points, const std::vector<bool>& unreliable) {
  const SecondDifferences differences(*points, unreliable);
  const double w = WeightOf(differences.d, differences.reliable, kMinPairs, kMinZ);
  const double w_outlier = std::max(w, OutlierWeightOf(differences, kMinPairs));
  // The weights come from the reliable points only; the corrections, from the
  // original positions, apply to every point between two observed ones.
  for (size_t i = 0; i < points->size(); ++i) {
    if (!differences.observed[i]) continue;
    const double weight = differences.outlier[i] ? w_outlier : w;
    if (weight > 0) (*points)[i].position += 0.5 * weight * differences.d[i];
  }
}

}  // namespace swarmtrack
