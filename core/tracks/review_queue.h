#pragma once

#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "core/tracks/track_set.h"

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace swarmtrack {

// What makes a place worth a look during proofreading.
enum class ReviewKind {
  kTrackStart,         // a track starts inside the volume: objects do not appear from nowhere
  kTrackEnd,           // a track ends inside the volume
  kKineticOutlier,     // a jump beyond eps_k (paper's f_E deviation)
  kReprojectionError,  // the 3D point reprojects far from its image positions
  kCloseApproach,      // two tracks come close: a likely identity swap
  kShortTrack,         // fewer points than min_track_length
};

const char* ReviewKindName(ReviewKind kind);

// One suspicious place. Runs of consecutive frames with the same kind and
// tracks are reported once, at the worst frame.
struct ReviewItem {
  ReviewKind kind = ReviewKind::kShortTrack;  // why it is suspicious
  FrameIndex frame = 0;                       // where to look
  std::vector<TrackId> track_ids;             // tracks involved, sorted
  double score = 0;         // how far beyond its threshold (1 = at it); the queue's rank
  std::string description;  // one line for the GUI list
};

// Kinetic models of the paper (section "Kinetic coherency").
enum class ReviewKineticModel {
  kNearestNeighbor,  // deviation |x_t - x_{t-1}|
  kSmoothMotion,     // deviation |2 x_{t-1} - x_{t-2} - x_t|
};

struct ReviewOptions {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // Starts/ends within this distance of an image border are expected (px).
  double border_margin_px = 20.0;
  // Volume of interest; NaN corners mean the bounding box of all 3D points.
  Eigen::Vector3d volume_min = Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d volume_max = Eigen::Vector3d::Constant(kNaN);
  // Starts/ends within this distance of the volume's faces are expected (world units).
  double volume_margin = 0.05;
  // Kinetic model for jumps.
  ReviewKineticModel kinetic_model = ReviewKineticModel::kSmoothMotion;
  // eps_k in world units: a larger 3D deviation is a jump.
  double eps_k = 0.05;
  // eps_k on image planes (px), used for points without 3D.
  double eps_k_px = 15.0;
  // Reprojection errors above this are reported (px).
  double max_reprojection_px = 2.0;
  // Two tracks closer than this in 3D at the same frame are reported (world units).
  double close_distance = 0.02;
  // Same on image planes (px, both views), for points without 3D.
  double close_distance_px = 4.0;
  // Tracks with fewer points are reported.
  int min_track_length = 10;
  // At most this many items, best first; 0 = all.
  int max_items = 0;

  std::vector<std::string> Validate() const;
};

// Finds the suspicious places, ranked by score (highest first; ties by
// frame, then kind). The rig (may be null) gives image borders and
// reprojection errors. Throws Error(kInvalidArgument) for invalid options.
// Cost: linear in the points, plus a per-frame sweep for close approaches.
std::vector<ReviewItem> BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                                         const ReviewOptions& options);

// The same, stoppable (the GUI rebuilds in a worker thread and drops stale
// builds): checks `stop` once per track and once per frame of the sweep.
// Returns kCancelled with *items empty when stopped, else kSuccess.
RunStatus BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                           const ReviewOptions& options, const StopToken& stop,
                           std::vector<ReviewItem>* items);

}  // namespace swarmtrack
