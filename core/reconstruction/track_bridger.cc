#include "core/reconstruction/track_bridger.h"

#include "core/base/error.h"
#include "core/geometry/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace swarmtrack {
namespace {

// Cubic Hermite point at s in [0, 1] between a (tangent ta) and b (tangent tb).
template <typename Vector>
Vector Hermite(const Vector& a, const Vector& ta, const Vector& b, const Vector& tb, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * a + (s3 - 2 * s2 + s) * ta + (-2 * s3 + 3 * s2) * b +
         (s3 - s2) * tb;
}

}  // namespace

TrackBridger::TrackBridger(BridgeSettings settings, EmitCallback on_emit, GapEvidence evidence)
    : settings_(settings), on_emit_(std::move(on_emit)), evidence_(std::move(evidence)) {}

Eigen::Vector4d TrackBridger::Position(const TrackPoint& point) const {
  if (settings_.metric) {
    return Eigen::Vector4d(point.position.x(), point.position.y(), point.position.z(), 0.0);
  }
  return Eigen::Vector4d(point.left.x(), point.left.y(), point.right.x(), point.right.y());
}

double TrackBridger::Distance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) const {
  if (settings_.metric) return (a - b).norm();
  return (a.head<2>() - b.head<2>()).norm() + (a.tail<2>() - b.tail<2>()).norm();
}

void TrackBridger::Ended(std::vector<TrackPoint>&& points) {
  ST_CHECK(!points.empty(), "an ended trajectory has points");
  if (settings_.max_gap < 0) {
    on_emit_(std::move(points));
    return;
  }
  waiting_points_ += static_cast<int64_t>(points.size());
  waiting_.push_back(std::move(points));
}

// A candidate join: the ended piece's points up to `end` (inclusive), the
// new piece's from `first` on.
struct TrackBridger::Join {
  size_t end = 0;    // index of the ended piece's last kept point
  size_t first = 0;  // index of the new piece's first kept point
  Eigen::Vector4d end_velocity = Eigen::Vector4d::Zero();
  Eigen::Vector4d first_velocity = Eigen::Vector4d::Zero();
  double error = std::numeric_limits<double>::infinity();  // per frame of the gap + 1
  double score = std::numeric_limits<double>::infinity();  // error, trims charged
};

namespace {

// The slope over up to three points of a piece ending (forward = false) or
// starting (forward = true) at index i; NaN when a position is missing.
template <typename Position>
Eigen::Vector4d Velocity(const std::vector<TrackPoint>& points, size_t i, bool forward,
                         const Position& position) {
  const size_t available = forward ? points.size() - 1 - i : i;
  const size_t span = available >= 2 ? 2 : 1;
  const size_t a = forward ? i : i - span;
  const size_t b = forward ? i + span : i;
  return (position(points[b]) - position(points[a])) /
         static_cast<double>(points[b].frame - points[a].frame);
}

}  // namespace

bool TrackBridger::BestJoin(const std::vector<TrackPoint>& piece,
                            const std::vector<TrackPoint>& points, Join* join) const {
  const auto position = [this](const TrackPoint& point) { return Position(point); };
  bool found = false;
  for (int trim_end = 0; trim_end <= settings_.max_trim; ++trim_end) {
    if (piece.size() < static_cast<size_t>(trim_end + 2) ||
        static_cast<int>(piece.size()) - trim_end < settings_.min_length) {
      break;
    }
    const size_t end = piece.size() - 1 - trim_end;
    for (int trim_first = 0; trim_first <= settings_.max_trim; ++trim_first) {
      if (points.size() < static_cast<size_t>(trim_first + 2)) break;
      const size_t first = static_cast<size_t>(trim_first);
      const int64_t gap = static_cast<int64_t>(points[first].frame) - piece[end].frame - 1;
      if (gap < 0 || gap > settings_.max_gap + trim_end + trim_first) continue;
      const Eigen::Vector4d p = Position(piece[end]);
      const Eigen::Vector4d q = Position(points[first]);
      const Eigen::Vector4d u = Velocity(piece, end, false, position);
      const Eigen::Vector4d w = Velocity(points, first, true, position);
      if (p.hasNaN() || q.hasNaN() || u.hasNaN() || w.hasNaN()) continue;
      const double steps = static_cast<double>(gap + 1);
      const double error = 0.5 * (Distance(p + steps * u, q) + Distance(q - steps * w, p)) / steps;
      const double score = error * std::pow(settings_.trim_gain, trim_end + trim_first);
      if (!(score < join->score)) continue;
      join->end = end;
      join->first = first;
      join->end_velocity = u;
      join->first_velocity = w;
      join->error = error;
      join->score = score;
      found = true;
    }
  }
  return found;
}

bool TrackBridger::Continue(std::vector<TrackPoint>* points) {
  if (settings_.max_gap < 0 || points->size() < 2 || waiting_.empty()) return false;
  size_t best = waiting_.size();
  Join best_join;
  double second_score = std::numeric_limits<double>::infinity();
  std::vector<TrackPoint> filled, best_filled;
  for (size_t i = 0; i < waiting_.size(); ++i) {
    Join join;
    if (!BestJoin(waiting_[i], *points, &join) || !(join.error <= settings_.gate)) continue;
    if (!Fill(waiting_[i], *points, join, &filled)) continue;
    if (join.score < best_join.score) {
      second_score = best_join.score;
      best_join = join;
      best = i;
      best_filled.swap(filled);
    } else {
      second_score = std::min(second_score, join.score);
    }
  }
  if (best == waiting_.size()) return false;
  if (second_score < settings_.ambiguity_ratio * best_join.score) return false;

  std::vector<TrackPoint> joined = std::move(waiting_[best]);
  waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(best));
  waiting_points_ -= static_cast<int64_t>(joined.size());
  trimmed_ += static_cast<int64_t>(joined.size() - 1 - best_join.end + best_join.first);
  // Only the join made consults the evidence: it marks the blobs it takes as used.
  if (evidence_) {
    for (TrackPoint& point : best_filled) {
      const TrackPoint* trimmed = nullptr;
      for (size_t i = best_join.end + 1; i < joined.size() && trimmed == nullptr; ++i) {
        if (joined[i].frame == point.frame) trimmed = &joined[i];
      }
      for (size_t i = 0; i < best_join.first && trimmed == nullptr; ++i) {
        if ((*points)[i].frame == point.frame) trimmed = &(*points)[i];
      }
      evidence_(&point, trimmed);
    }
  }
  joined.resize(best_join.end + 1);
  joined.insert(joined.end(), best_filled.begin(), best_filled.end());
  filled_ += static_cast<int64_t>(best_filled.size());
  for (const TrackPoint& point : best_filled) one_view_ += point.HasFlag(kFlagOneView) ? 1 : 0;
  joined.insert(joined.end(), points->begin() + static_cast<std::ptrdiff_t>(best_join.first),
                points->end());
  *points = std::move(joined);
  ++bridges_;
  return true;
}

bool TrackBridger::Fill(const std::vector<TrackPoint>& piece, const std::vector<TrackPoint>& points,
                        const Join& join, std::vector<TrackPoint>* filled) const {
  filled->clear();
  const TrackPoint& end = piece[join.end];
  const TrackPoint& first = points[join.first];
  const int64_t gap = static_cast<int64_t>(first.frame) - end.frame - 1;
  const double steps = static_cast<double>(gap + 1);
  // Tangents in units of the whole gap, for the parameter s in [0, 1].
  const auto velocity = [&](bool forward, auto position) {
    return forward ? Velocity(points, join.first, true, position)
                   : Velocity(piece, join.end, false, position);
  };
  const auto world = [](const TrackPoint& point) {
    return Eigen::Vector4d(point.position.x(), point.position.y(), point.position.z(), 0.0);
  };
  const auto images = [](const TrackPoint& point) {
    return Eigen::Vector4d(point.left.x(), point.left.y(), point.right.x(), point.right.y());
  };
  const Eigen::Vector3d pu = steps * velocity(false, world).head<3>();
  const Eigen::Vector3d pw = steps * velocity(true, world).head<3>();
  const Eigen::Vector4d iu = steps * velocity(false, images);
  const Eigen::Vector4d iw = steps * velocity(true, images);
  const Eigen::Vector2d lu = iu.head<2>(), lw = iw.head<2>(), ru = iu.tail<2>(), rw = iw.tail<2>();
  const auto inside = [](const Eigen::Vector2d& pixel, int width, int height) {
    return width <= 0 || height <= 0 || pixel.hasNaN() || IsInImage(pixel, width, height);
  };
  for (int64_t k = 1; k <= gap; ++k) {
    const double s = static_cast<double>(k) / steps;
    TrackPoint point;
    point.frame = static_cast<FrameIndex>(end.frame + k);
    point.position = Hermite<Eigen::Vector3d>(end.position, pu, first.position, pw, s);
    point.left = Hermite<Eigen::Vector2d>(end.left, lu, first.left, lw, s);
    point.right = Hermite<Eigen::Vector2d>(end.right, ru, first.right, rw, s);
    point.flags = kFlagInterpolated;
    if (!inside(point.left, settings_.left_width, settings_.left_height) ||
        !inside(point.right, settings_.right_width, settings_.right_height)) {
      return false;
    }
    filled->push_back(point);
  }
  return true;
}

void TrackBridger::Advance(int64_t frame) {
  // A piece that ended at e can be continued by one that begins at most at
  // e + max_gap + 1, judged at its judge_length-th frame. Pieces wait in the
  // order they ended, which is the order of their last frames.
  const int wait = settings_.max_gap + std::max(settings_.judge_length, 2);
  while (!waiting_.empty() && waiting_.front().back().frame + wait <= frame) {
    waiting_points_ -= static_cast<int64_t>(waiting_.front().size());
    std::vector<TrackPoint> piece = std::move(waiting_.front());
    waiting_.pop_front();
    on_emit_(std::move(piece));
  }
}

void TrackBridger::Finish() {
  while (!waiting_.empty()) {
    waiting_points_ -= static_cast<int64_t>(waiting_.front().size());
    std::vector<TrackPoint> piece = std::move(waiting_.front());
    waiting_.pop_front();
    on_emit_(std::move(piece));
  }
}

}  // namespace swarmtrack
