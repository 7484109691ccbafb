#include "core/reconstruction/track_bridger.h"

#include "core/base/error.h"
#include "core/geometry/camera.h"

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

TrackBridger::TrackBridger(BridgeSettings settings, EmitCallback on_emit)
    : settings_(settings), on_emit_(std::move(on_emit)) {}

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

bool TrackBridger::Continue(std::vector<TrackPoint>* points) {
  if (settings_.max_gap < 0 || points->size() < 2 || waiting_.empty()) return false;
  const TrackPoint& first = (*points)[0];
  const TrackPoint& second = (*points)[1];
  const Eigen::Vector4d q = Position(first);
  const Eigen::Vector4d w = Position(second) - q;
  if (q.hasNaN() || w.hasNaN()) return false;
  size_t best = waiting_.size();
  double best_error = std::numeric_limits<double>::infinity();
  std::vector<TrackPoint> filled, best_filled;
  for (size_t i = 0; i < waiting_.size(); ++i) {
    const std::vector<TrackPoint>& piece = waiting_[i];
    if (piece.size() < 2 || static_cast<int>(piece.size()) < settings_.min_length) continue;
    const int64_t gap = static_cast<int64_t>(first.frame) - piece.back().frame - 1;
    if (gap < 0 || gap > settings_.max_gap) continue;
    const Eigen::Vector4d p = Position(piece.back());
    const Eigen::Vector4d u = p - Position(piece[piece.size() - 2]);
    if (p.hasNaN() || u.hasNaN()) continue;
    const double steps = static_cast<double>(gap + 1);
    const double error = 0.5 * (Distance(p + steps * u, q) + Distance(q - steps * w, p)) / steps;
    if (!(error <= settings_.gate && error < best_error)) continue;
    if (!Fill(piece[piece.size() - 2], piece.back(), first, second, &filled)) continue;
    best_error = error;
    best = i;
    best_filled.swap(filled);
  }
  if (best == waiting_.size()) return false;

  std::vector<TrackPoint> joined = std::move(waiting_[best]);
  waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(best));
  waiting_points_ -= static_cast<int64_t>(joined.size());
  joined.insert(joined.end(), best_filled.begin(), best_filled.end());
  filled_ += static_cast<int64_t>(best_filled.size());
  joined.insert(joined.end(), points->begin(), points->end());
  *points = std::move(joined);
  ++bridges_;
  return true;
}

bool TrackBridger::Fill(const TrackPoint& before_end, const TrackPoint& end,
                        const TrackPoint& first, const TrackPoint& second,
                        std::vector<TrackPoint>* filled) const {
  filled->clear();
  const int64_t gap = static_cast<int64_t>(first.frame) - end.frame - 1;
  const double steps = static_cast<double>(gap + 1);
  // Tangents in units of the whole gap, for the parameter s in [0, 1].
  const Eigen::Vector3d pu = steps * (end.position - before_end.position);
  const Eigen::Vector3d pw = steps * (second.position - first.position);
  const Eigen::Vector2d lu = steps * (end.left - before_end.left);
  const Eigen::Vector2d lw = steps * (second.left - first.left);
  const Eigen::Vector2d ru = steps * (end.right - before_end.right);
  const Eigen::Vector2d rw = steps * (second.right - first.right);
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
  // e + max_gap + 1, judged at its second frame e + max_gap + 2. Pieces wait
  // in the order they ended, which is the order of their last frames.
  while (!waiting_.empty() && waiting_.front().back().frame + settings_.max_gap + 2 <= frame) {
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
