#include "core/reconstruction/gap_evidence.h"

#include "core/geometry/triangulation.h"
#include "core/reconstruction/cost_terms.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace swarmtrack {

GapEvidence::GapEvidence(const StereoRig& rig, double radius_px, double max_distance,
                         int frames_kept)
    : rig_(rig),
      radius_px_(radius_px),
      max_distance_(max_distance),
      frames_kept_(static_cast<size_t>(std::max(frames_kept, 1))) {}

void GapEvidence::AddFrame(const FramePairings& frame,
                           const std::vector<int32_t>& pairing_of_slot) {
  if (frames_.size() == frames_kept_) frames_.pop_front();
  Seen& seen = frames_.emplace_back();
  seen.frame = frame.frame;
  seen.blobs[0] = frame.left;
  seen.blobs[1] = frame.right;
  seen.ideal[0] = frame.left_ideal;
  seen.ideal[1] = frame.right_ideal;
  seen.uses[0].assign(frame.left.size(), 0);
  seen.uses[1].assign(frame.right.size(), 0);
  for (const int32_t p : pairing_of_slot) {
    if (p == kDummy) continue;
    ++seen.uses[0][frame.pairings[p].left];
    ++seen.uses[1][frame.pairings[p].right];
  }
}

GapEvidence::Seen* GapEvidence::Find(int64_t frame) {
  if (frames_.empty()) return nullptr;
  const int64_t offset = frame - frames_.front().frame;
  if (offset < 0 || offset >= static_cast<int64_t>(frames_.size())) return nullptr;
  return &frames_[static_cast<size_t>(offset)];
}

int GapEvidence::NearestFree(const Seen& seen, int view, const Eigen::Vector2d& ideal_pixel) const {
  int nearest = -1;
  double best = radius_px_;
  for (size_t i = 0; i < seen.ideal[view].size(); ++i) {
    if (seen.uses[view][i] > 0) continue;
    const double distance = (seen.ideal[view][i] - ideal_pixel).norm();
    if (distance < best) {
      best = distance;
      nearest = static_cast<int>(i);
    }
  }
  return nearest;
}

Eigen::Vector3d GapEvidence::OnRay(const Seen& seen, int view, int blob,
                                   const Eigen::Vector3d& near) const {
  const Camera& camera = rig_.camera(view);
  const Eigen::Vector2d normalized = camera.PixelToNormalizedNoDistortion(seen.ideal[view][blob]);
  const Eigen::Vector3d direction =
      (camera.R.transpose() * Eigen::Vector3d(normalized.x(), normalized.y(), 1.0)).normalized();
  const Eigen::Vector3d centre = camera.Center();
  return centre + direction * (near - centre).dot(direction);
}

bool GapEvidence::Place(TrackPoint* point, const TrackPoint* trimmed) {
  Seen* seen = Find(point->frame);
  if (seen == nullptr || !rig_.HasMetric() || !point->HasPosition()) return false;
  if (trimmed != nullptr) {
    if (trimmed->left_index >= 0 && trimmed->left_index < static_cast<int>(seen->uses[0].size())) {
      --seen->uses[0][trimmed->left_index];
    }
    if (trimmed->right_index >= 0 &&
        trimmed->right_index < static_cast<int>(seen->uses[1].size())) {
      --seen->uses[1][trimmed->right_index];
    }
  }
  const Eigen::Vector3d predicted = point->position;
  int blob[2];
  for (int view = 0; view < 2; ++view) {
    const Camera& camera = rig_.camera(view);
    if (!camera.IsInFront(predicted)) return false;
    const Eigen::Vector3d projected = camera.K * camera.CamFromWorld(predicted);
    blob[view] = NearestFree(*seen, view, projected.head<2>() / projected.z());
  }
  if (blob[0] < 0 && blob[1] < 0) return false;
  const auto pixel = [&](int view, int index) {
    const Detection& detection = seen->blobs[view][index];
    return Eigen::Vector2d(detection.x, detection.y);
  };
  if (blob[0] >= 0 && blob[1] >= 0) {
    const Triangulation both = Triangulate(rig_, pixel(0, blob[0]), pixel(1, blob[1]));
    if (both.ok && (both.point - predicted).norm() <= max_distance_) {
      point->position = both.point;
      point->left = pixel(0, blob[0]);
      point->right = pixel(1, blob[1]);
      point->left_index = blob[0];
      point->right_index = blob[1];
      point->flags = 0;
      ++seen->uses[0][blob[0]];
      ++seen->uses[1][blob[1]];
      return true;
    }
  }
  // One camera: the nearer blob's ray (measured in that camera's pixels).
  int view = blob[0] >= 0 ? 0 : 1;
  if (blob[0] >= 0 && blob[1] >= 0) {
    const auto off = [&](int v) {
      const Camera& camera = rig_.camera(v);
      const Eigen::Vector3d projected = camera.K * camera.CamFromWorld(predicted);
      return (seen->ideal[v][blob[v]] - projected.head<2>() / projected.z()).norm();
    };
    view = off(0) <= off(1) ? 0 : 1;
  }
  const Eigen::Vector3d on_ray = OnRay(*seen, view, blob[view], predicted);
  const int other = 1 - view;
  point->position = on_ray;
  Eigen::Vector2d& seen_pixel = view == 0 ? point->left : point->right;
  Eigen::Vector2d& other_pixel = view == 0 ? point->right : point->left;
  seen_pixel = pixel(view, blob[view]);
  other_pixel = rig_.camera(other).Project(on_ray);
  (view == 0 ? point->left_index : point->right_index) = blob[view];
  (view == 0 ? point->right_index : point->left_index) = -1;
  point->flags = kFlagOneView;
  ++seen->uses[view][blob[view]];
  return true;
}

}  // namespace swarmtrack
