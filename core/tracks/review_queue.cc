#include "core/tracks/review_queue.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace swarmtrack {
namespace {

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string Ids(const std::vector<TrackId>& ids) {
  std::string text;
  for (TrackId id : ids) text += (text.empty() ? "" : " and ") + std::to_string(id);
  return text;
}

// Distance in px from a pixel to the nearest border of its image.
double BorderDistance(const Camera& camera, const Eigen::Vector2d& pixel) {
  return std::min({pixel.x() + 0.5, camera.width - 0.5 - pixel.x(), pixel.y() + 0.5,
                   camera.height - 0.5 - pixel.y()});
}

// How far inside (in margins) a point is; +inf when nothing is known.
double InsideScore(const TrackPoint& point, const StereoRig* rig, const Eigen::Vector3d& lo,
                   const Eigen::Vector3d& hi, const ReviewOptions& options) {
  double score = std::numeric_limits<double>::infinity();
  if (rig != nullptr) {
    if (point.HasLeft()) {
      score = std::min(score, BorderDistance(rig->left, point.left) / options.border_margin_px);
    }
    if (point.HasRight()) {
      score = std::min(score, BorderDistance(rig->right, point.right) / options.border_margin_px);
    }
  }
  if (point.HasPosition() && !lo.hasNaN() && !hi.hasNaN()) {
    const double to_face =
        std::min((point.position - lo).minCoeff(), (hi - point.position).minCoeff());
    score = std::min(score, to_face / options.volume_margin);
  }
  return score;
}

// Kinetic deviation at points[i] (the paper's E_k), in units of its eps_k; NaN when undefined.
double KineticScore(const Track& track, size_t i, const ReviewOptions& options, bool* in_image) {
  *in_image = false;
  const int needed = options.kinetic_model == ReviewKineticModel::kNearestNeighbor ? 1 : 2;
  if (i < static_cast<size_t>(needed)) return std::nan("");
  for (int j = 1; j <= needed; ++j) {
    if (track.points[i - j].frame != track.points[i].frame - j) return std::nan("");
  }
  const TrackPoint& p0 = track.points[i];
  const TrackPoint& p1 = track.points[i - 1];
  const TrackPoint& p2 = track.points[needed == 2 ? i - 2 : i - 1];
  const auto deviation = [&](const auto& x0, const auto& x1, const auto& x2) {
    return needed == 1 ? (x0 - x1).norm() : (2 * x1 - x2 - x0).norm();
  };
  if (p0.HasPosition() && p1.HasPosition() && p2.HasPosition()) {
    return deviation(p0.position, p1.position, p2.position) / options.eps_k;
  }
  double score = std::nan("");
  *in_image = true;
  if (p0.HasLeft() && p1.HasLeft() && p2.HasLeft()) {
    score = deviation(p0.left, p1.left, p2.left) / options.eps_k_px;
  }
  if (p0.HasRight() && p1.HasRight() && p2.HasRight()) {
    const double right = deviation(p0.right, p1.right, p2.right) / options.eps_k_px;
    score = std::isnan(score) ? right : std::max(score, right);
  }
  return score;
}

// A per-frame finding before runs are merged; described only if it survives.
struct RawItem {
  ReviewKind kind;
  FrameIndex frame;
  TrackId a, b;   // b = a for one-track items
  double score;   // the rank
  double value;   // what was measured: deviation, error (px) or distance
  bool in_image;  // value is in pixels (points without 3D)
};

// Keeps the worst item of each run of consecutive frames with the same kind and tracks.
std::vector<RawItem> MergeRuns(std::vector<RawItem> items) {
  std::sort(items.begin(), items.end(), [](const RawItem& x, const RawItem& y) {
    return std::tie(x.kind, x.a, x.b, x.frame) < std::tie(y.kind, y.a, y.b, y.frame);
  });
  std::vector<RawItem> merged;
  FrameIndex run_end = 0;
  for (const RawItem& item : items) {
    if (!merged.empty() && merged.back().kind == item.kind && merged.back().a == item.a &&
        merged.back().b == item.b && item.frame == run_end + 1) {
      run_end = item.frame;
      if (item.score > merged.back().score) merged.back() = item;
      continue;
    }
    run_end = item.frame;
    merged.push_back(item);
  }
  return merged;
}

ReviewItem Describe(const RawItem& raw) {
  ReviewItem item;
  item.kind = raw.kind;
  item.frame = raw.frame;
  item.score = raw.score;
  item.track_ids =
      raw.a == raw.b ? std::vector<TrackId>{raw.a} : std::vector<TrackId>{raw.a, raw.b};
  const std::string name = "track " + std::to_string(raw.a);
  const char* unit = raw.in_image ? " px" : "";
  switch (raw.kind) {
    case ReviewKind::kKineticOutlier:
      item.description = name + " jumps " + Format("%.3g", raw.value) + unit + " (" +
                         Format("%.2f", raw.score) + " x eps_k) at frame " +
                         std::to_string(raw.frame);
      break;
    case ReviewKind::kReprojectionError:
      item.description = name + " reprojects " + Format("%.2f", raw.value) +
                         " px from its image positions at frame " + std::to_string(raw.frame);
      break;
    case ReviewKind::kCloseApproach:
      item.description = "tracks " + Ids(item.track_ids) + " come within " +
                         Format("%.3g", raw.value) + unit + " at frame " +
                         std::to_string(raw.frame) + ": a possible identity swap";
      break;
    default:
      break;
  }
  return item;
}

// An entry of one frame's sweep: a track's point and its sort key.
struct Present {
  TrackId id;
  const TrackPoint* point;
  double key;  // x of the 3D point, or of the left image position
};

// Pairs closer than `threshold` among `present` (sorted by key): a sweep
// over the key, so each frame costs O(n log n + close pairs in the window).
template <typename Distance, typename Report>
void SweepPairs(std::vector<Present>* present, double threshold, Distance distance, Report report) {
  std::sort(present->begin(), present->end(),
            [](const Present& a, const Present& b) { return a.key < b.key; });
  for (size_t i = 0; i < present->size(); ++i) {
    for (size_t j = i + 1; j < present->size() && (*present)[j].key - (*present)[i].key < threshold;
         ++j) {
      const double d = distance(*(*present)[i].point, *(*present)[j].point);
      if (d < threshold) report((*present)[i], (*present)[j], d);
    }
  }
}

bool Stopped(const StopToken* stop) { return stop != nullptr && stop->StopRequested(); }

// False when stopped.
bool FindCloseApproaches(const TrackSet& tracks, const ReviewOptions& options,
                         const StopToken* stop, std::vector<RawItem>* items) {
  const FrameIndex last = tracks.MaxFrame();
  if (last < 0) return true;
  std::vector<std::vector<Present>> in_3d(static_cast<size_t>(last) + 1);
  std::vector<std::vector<Present>> in_2d(static_cast<size_t>(last) + 1);
  for (const Track& track : tracks.tracks()) {
    for (const TrackPoint& point : track.points) {
      if (point.HasPosition()) {
        in_3d[point.frame].push_back({track.id, &point, point.position.x()});
      } else if (point.HasLeft() && point.HasRight()) {
        in_2d[point.frame].push_back({track.id, &point, point.left.x()});
      }
    }
  }
  for (FrameIndex frame = 0; frame <= last; ++frame) {
    if (Stopped(stop)) return false;
    const auto report = [&](bool in_image, double threshold) {
      return [=](const Present& p, const Present& q, double distance) {
        items->push_back({ReviewKind::kCloseApproach, frame, std::min(p.id, q.id),
                          std::max(p.id, q.id), threshold / std::max(distance, 1e-3 * threshold),
                          distance, in_image});
      };
    };
    SweepPairs(
        &in_3d[frame], options.close_distance,
        [](const TrackPoint& p, const TrackPoint& q) { return (p.position - q.position).norm(); },
        report(false, options.close_distance));
    // Points without 3D: close in both images.
    SweepPairs(
        &in_2d[frame], options.close_distance_px,
        [](const TrackPoint& p, const TrackPoint& q) {
          return std::max((p.left - q.left).norm(), (p.right - q.right).norm());
        },
        report(true, options.close_distance_px));
  }
  return true;
}

}  // namespace

const char* ReviewKindName(ReviewKind kind) {
  switch (kind) {
    case ReviewKind::kTrackStart:
      return "track start";
    case ReviewKind::kTrackEnd:
      return "track end";
    case ReviewKind::kKineticOutlier:
      return "jump";
    case ReviewKind::kReprojectionError:
      return "reprojection error";
    case ReviewKind::kCloseApproach:
      return "close approach";
    case ReviewKind::kShortTrack:
      return "short track";
  }
  return "?";
}

std::vector<std::string> ReviewOptions::Validate() const {
  std::vector<std::string> problems;
  const auto positive = [&](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value)) {
      problems.push_back(std::string(name) + " must be a positive number, got " +
                         Format("%g", value));
    }
  };
  positive(border_margin_px, "border_margin_px");
  positive(volume_margin, "volume_margin");
  positive(eps_k, "eps_k");
  positive(eps_k_px, "eps_k_px");
  positive(max_reprojection_px, "max_reprojection_px");
  positive(close_distance, "close_distance");
  positive(close_distance_px, "close_distance_px");
  if (min_track_length < 0) problems.push_back("min_track_length must be >= 0");
  if (max_items < 0) problems.push_back("max_items must be >= 0 (0 = all)");
  if (volume_min.hasNaN() != volume_max.hasNaN() ||
      (!volume_min.hasNaN() && !volume_min.allFinite()) ||
      (!volume_max.hasNaN() && !volume_max.allFinite())) {
    problems.push_back("volume_min and volume_max must both be finite, or both unset (NaN)");
  } else if (!volume_min.hasNaN() && (volume_max - volume_min).minCoeff() <= 0) {
    problems.push_back("volume_max must exceed volume_min on every axis");
  }
  return problems;
}

namespace {

// False when stopped; then *out is left empty.
bool Build(const TrackSet& tracks, const StereoRig* rig, const ReviewOptions& options,
           const StopToken* stop, std::vector<ReviewItem>* out) {
  out->clear();
  const std::vector<std::string> problems = options.Validate();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front());
  Eigen::Vector3d lo = options.volume_min, hi = options.volume_max;
  FrameIndex first_frame = std::numeric_limits<FrameIndex>::max(), last_frame = -1;
  if (lo.hasNaN()) {
    lo.setConstant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Track& track : tracks.tracks()) {
      for (const TrackPoint& point : track.points) {
        if (!point.HasPosition()) continue;
        lo = lo.cwiseMin(point.position);
        hi = hi.cwiseMax(point.position);
      }
    }
    if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Constant(ReviewOptions::kNaN);
  }
  for (const Track& track : tracks.tracks()) {
    if (track.empty()) continue;
    first_frame = std::min(first_frame, track.FirstFrame());
    last_frame = std::max(last_frame, track.LastFrame());
  }

  std::vector<RawItem> runs;       // merged per run of frames
  std::vector<ReviewItem> single;  // one per track
  const bool metric = rig != nullptr && rig->HasMetric();
  for (const Track& track : tracks.tracks()) {
    if (Stopped(stop)) return false;
    if (track.empty()) continue;
    const std::string name = "track " + std::to_string(track.id);
    const auto add = [&](std::vector<ReviewItem>* list, ReviewKind kind, FrameIndex frame,
                         double score, std::string description) {
      list->push_back({kind, frame, {track.id}, score, std::move(description)});
    };
    // An object present from the first frame, or to the last, was there all along.
    if (track.FirstFrame() > first_frame) {
      const double score = InsideScore(track.points.front(), rig, lo, hi, options);
      if (score > 1 && std::isfinite(score)) {
        add(&single, ReviewKind::kTrackStart, track.FirstFrame(), score,
            name + " starts inside the volume, " + Format("%.1f", score) +
                " margins from a border");
      }
    }
    if (track.LastFrame() < last_frame) {
      const double score = InsideScore(track.points.back(), rig, lo, hi, options);
      if (score > 1 && std::isfinite(score)) {
        add(&single, ReviewKind::kTrackEnd, track.LastFrame(), score,
            name + " ends inside the volume, " + Format("%.1f", score) + " margins from a border");
      }
    }
    if (static_cast<int>(track.size()) < options.min_track_length) {
      add(&single, ReviewKind::kShortTrack, track.FirstFrame(),
          static_cast<double>(options.min_track_length) / static_cast<double>(track.size()),
          name + " has only " + std::to_string(track.size()) + " points");
    }
    for (size_t i = 0; i < track.size(); ++i) {
      const TrackPoint& point = track.points[i];
      bool in_image = false;
      const double kinetic = KineticScore(track, i, options, &in_image);
      if (kinetic > 1) {
        runs.push_back({ReviewKind::kKineticOutlier, point.frame, track.id, track.id, kinetic,
                        kinetic * (in_image ? options.eps_k_px : options.eps_k), in_image});
      }
      if (metric && point.HasPosition() && !point.HasFlag(kFlagInterpolated) &&
          rig->left.IsInFront(point.position) && rig->right.IsInFront(point.position)) {
        double error = 0;
        if (point.HasLeft()) error = (rig->left.Project(point.position) - point.left).norm();
        if (point.HasRight()) {
          error = std::max(error, (rig->right.Project(point.position) - point.right).norm());
        }
        if (error > options.max_reprojection_px) {
          runs.push_back({ReviewKind::kReprojectionError, point.frame, track.id, track.id,
                          error / options.max_reprojection_px, error, true});
        }
      }
    }
  }
  if (!FindCloseApproaches(tracks, options, stop, &runs)) return false;
  std::vector<ReviewItem> items;
  for (const RawItem& raw : MergeRuns(std::move(runs))) items.push_back(Describe(raw));
  items.insert(items.end(), std::make_move_iterator(single.begin()),
               std::make_move_iterator(single.end()));
  std::sort(items.begin(), items.end(), [](const ReviewItem& a, const ReviewItem& b) {
    return std::make_tuple(-a.score, a.frame, a.kind, a.track_ids) <
           std::make_tuple(-b.score, b.frame, b.kind, b.track_ids);
  });
  if (options.max_items > 0 && static_cast<int>(items.size()) > options.max_items) {
    items.resize(options.max_items);
  }
  *out = std::move(items);
  return true;
}

}  // namespace

std::vector<ReviewItem> BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                                         const ReviewOptions& options) {
  std::vector<ReviewItem> items;
  Build(tracks, rig, options, nullptr, &items);
  return items;
}

RunStatus BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                           const ReviewOptions& options, const StopToken& stop,
                           std::vector<ReviewItem>* items) {
  if (Build(tracks, rig, options, &stop, items)) return RunStatus::kSuccess;
  items->clear();
  return RunStatus::kCancelled;
}

}  // namespace swarmtrack
