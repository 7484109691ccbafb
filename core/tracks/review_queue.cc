#include "core/tracks/review_queue.h"

#include "core/io/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <unordered_map>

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
double KineticScore(const Track& track, size_t i, const ReviewOptions& options) {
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
  if (p0.HasLeft() && p1.HasLeft() && p2.HasLeft()) {
    score = deviation(p0.left, p1.left, p2.left) / options.eps_k_px;
  }
  if (p0.HasRight() && p1.HasRight() && p2.HasRight()) {
    const double right = deviation(p0.right, p1.right, p2.right) / options.eps_k_px;
    score = std::isnan(score) ? right : std::max(score, right);
  }
  return score;
}

// Keeps the worst item of each run of consecutive frames with the same kind and tracks.
std::vector<ReviewItem> MergeRuns(std::vector<ReviewItem> items) {
  std::sort(items.begin(), items.end(), [](const ReviewItem& a, const ReviewItem& b) {
    return std::tie(a.kind, a.track_ids, a.frame) < std::tie(b.kind, b.track_ids, b.frame);
  });
  std::vector<ReviewItem> merged;
  FrameIndex run_end = 0;
  for (ReviewItem& item : items) {
    if (!merged.empty() && merged.back().kind == item.kind &&
        merged.back().track_ids == item.track_ids && item.frame == run_end + 1) {
      run_end = item.frame;
      if (item.score > merged.back().score) merged.back() = std::move(item);
      continue;
    }
    run_end = item.frame;
    merged.push_back(std::move(item));
  }
  return merged;
}

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x * 73856093) ^ static_cast<size_t>(k.y * 19349663) ^
           static_cast<size_t>(k.z * 83492791);
  }
};

// An entry of one frame's spatial grid.
struct Present {
  TrackId id;
  const TrackPoint* point;
};

void FindCloseApproaches(const TrackSet& tracks, const ReviewOptions& options,
                         std::vector<ReviewItem>* items) {
  const FrameIndex last = tracks.MaxFrame();
  if (last < 0) return;
  std::vector<std::vector<Present>> frames(static_cast<size_t>(last) + 1);
  for (const Track& track : tracks.tracks()) {
    for (const TrackPoint& point : track.points) frames[point.frame].push_back({track.id, &point});
  }
  const auto report = [&](const Present& a, const Present& b, FrameIndex frame, double distance,
                          double threshold, const char* unit) {
    ReviewItem item;
    item.kind = ReviewKind::kCloseApproach;
    item.frame = frame;
    item.track_ids = {std::min(a.id, b.id), std::max(a.id, b.id)};
    item.score = threshold / std::max(distance, 1e-3 * threshold);
    item.description = "tracks " + Ids(item.track_ids) + " come within " +
                       Format("%.3g", distance) + unit + ": a possible identity swap";
    items->push_back(std::move(item));
  };
  std::unordered_map<CellKey, std::vector<size_t>, CellHash> grid;
  for (FrameIndex frame = 0; frame <= last; ++frame) {
    const std::vector<Present>& present = frames[frame];
    grid.clear();
    const double cell = options.close_distance;
    // 3D points through the grid.
    for (size_t i = 0; i < present.size(); ++i) {
      const TrackPoint& p = *present[i].point;
      if (!p.HasPosition()) continue;
      const CellKey key{static_cast<int64_t>(std::floor(p.position.x() / cell)),
                        static_cast<int64_t>(std::floor(p.position.y() / cell)),
                        static_cast<int64_t>(std::floor(p.position.z() / cell))};
      for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
          for (int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
            if (it == grid.end()) continue;
            for (size_t j : it->second) {
              const double distance = (present[j].point->position - p.position).norm();
              if (distance < options.close_distance) {
                report(present[j], present[i], frame, distance, options.close_distance, "");
              }
            }
          }
        }
      }
      grid[key].push_back(i);
    }
    // Points without 3D: close in both images (left-image grid).
    grid.clear();
    const double cell_px = options.close_distance_px;
    for (size_t i = 0; i < present.size(); ++i) {
      const TrackPoint& p = *present[i].point;
      if (p.HasPosition() || !p.HasLeft() || !p.HasRight()) continue;
      const CellKey key{static_cast<int64_t>(std::floor(p.left.x() / cell_px)),
                        static_cast<int64_t>(std::floor(p.left.y() / cell_px)), 0};
      for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
          const auto it = grid.find({key.x + dx, key.y + dy, 0});
          if (it == grid.end()) continue;
          for (size_t j : it->second) {
            const TrackPoint& q = *present[j].point;
            const double distance = std::max((q.left - p.left).norm(), (q.right - p.right).norm());
            if (distance < options.close_distance_px) {
              report(present[j], present[i], frame, distance, options.close_distance_px, " px");
            }
          }
        }
      }
      grid[key].push_back(i);
    }
  }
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

std::vector<ReviewItem> BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                                         const ReviewOptions& options) {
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

  std::vector<ReviewItem> runs;    // merged per run of frames
  std::vector<ReviewItem> single;  // one per track
  const bool metric = rig != nullptr && rig->HasMetric();
  for (const Track& track : tracks.tracks()) {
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
      const double kinetic = KineticScore(track, i, options);
      if (kinetic > 1) {
        add(&runs, ReviewKind::kKineticOutlier, point.frame, kinetic,
            name + " jumps " + Format("%.2f", kinetic) + " x eps_k at frame " +
                std::to_string(point.frame));
      }
      if (metric && point.HasPosition() && !point.HasFlag(kFlagInterpolated) &&
          rig->left.IsInFront(point.position) && rig->right.IsInFront(point.position)) {
        double error = 0;
        if (point.HasLeft()) error = (rig->left.Project(point.position) - point.left).norm();
        if (point.HasRight()) {
          error = std::max(error, (rig->right.Project(point.position) - point.right).norm());
        }
        if (error > options.max_reprojection_px) {
          add(&runs, ReviewKind::kReprojectionError, point.frame,
              error / options.max_reprojection_px,
              name + " reprojects " + Format("%.2f", error) + " px from its image positions");
        }
      }
    }
  }
  FindCloseApproaches(tracks, options, &runs);
  std::vector<ReviewItem> items = MergeRuns(std::move(runs));
  items.insert(items.end(), std::make_move_iterator(single.begin()),
               std::make_move_iterator(single.end()));
  std::sort(items.begin(), items.end(), [](const ReviewItem& a, const ReviewItem& b) {
    return std::make_tuple(-a.score, a.frame, a.kind, a.track_ids) <
           std::make_tuple(-b.score, b.frame, b.kind, b.track_ids);
  });
  if (options.max_items > 0 && static_cast<int>(items.size()) > options.max_items) {
    items.resize(options.max_items);
  }
  return items;
}

}  // namespace swarmtrack
