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
  kTrackStart,         // a track starts inside the volume, no track ended there just before
  kTrackEnd,           // a track ends inside the volume, no track starts there just after
  kKineticOutlier,     // a jump beyond eps_k (paper's f_E deviation)
  kReprojectionError,  // the 3D point reprojects far from its image positions
  kCloseApproach,      // two tracks come close: a likely identity swap
  kShortTrack,         // fewer points than min_track_length
  kBrokenTrack,        // a track ends and another starts close by, soon after: one object in two
};

// English name ("track start", "broken track", ...); docshots' --review-kind.
const char* ReviewKindName(ReviewKind kind);

// One suspicious place. Runs of frames with the same kind and tracks are
// reported once, at the worst frame; a track end and the start that likely
// continues it are one kBrokenTrack item.
struct ReviewItem {
  ReviewKind kind = ReviewKind::kShortTrack;  // why it is suspicious
  FrameIndex frame = 0;                       // where to look
  std::vector<TrackId> track_ids;             // tracks involved, sorted (kBrokenTrack: sorted too)
  // The estimated probability that this place holds a tracking error, 0..1:
  // the share of the queue's places of the same kind and measure that were at
  // a real error on the training recordings (ReviewErrorProbability). The
  // queue's rank.
  double score = 0;
  std::string description;  // one line in English (the GUI words it from the fields below)

  // What was measured, for the words of the GUI.
  double value = 0;           // distance (close approach, broken track), jump, reprojection
                              // error, distance to the nearest image border or volume face
                              // (start, end) or points (short track)
  std::string unit;           // value's unit: "px", "mm", the rig's world unit, or "" (a count)
  FrameIndex last_frame = 0;  // last frame concerned: the run's end, or the frame where a
                              // broken track's continuation starts (may precede `frame`)
  TrackId ended = 0;          // kBrokenTrack: the track that ends at `frame`
  TrackId started = 0;        // kBrokenTrack: the track that starts at `last_frame`
  // The unit-free measure the score is calibrated on (ReviewErrorProbability).
  double measure = 0;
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
  // Two tracks closer than this in 3D at the same frame are reported (world
  // units). 0.04 (4 object diameters in the protocol) rather than 0.02: on the
  // training seeds several swaps happened 20 to 40 mm apart.
  double close_distance = 0.04;
  // Same on image planes (px, both views), for points without 3D.
  double close_distance_px = 4.0;
  // Tracks with fewer points are reported.
  int min_track_length = 10;
  // A track that starts at most this many frames after another ended (or up
  // to link_max_overlap frames before) ...
  int link_max_gap = 10;
  int link_max_overlap = 3;
  // ... within this distance of where the ended one would be by then
  // (constant velocity) continues it: one kBrokenTrack item (world units).
  double link_distance = 0.05;
  // Same on image planes (px, both views), for points without 3D.
  double link_distance_px = 15.0;
  // Places whose estimated error probability is below this are left out
  // (0..1). 0.05, chosen on the training seeds, drops the reprojection errors
  // under 4 px (1.6 % of them were at an error; with 1 px detection noise they
  // are everywhere) and no place of any other kind.
  double min_score = 0.05;
  // At most this many items, best first; 0 = all.
  int max_items = 0;

  std::vector<std::string> Validate() const;
};

// The estimated probability that a place of `kind` with `measure` holds an
// error. The measure is unit-free: for a close approach the distance over
// close_distance, for a broken track the distance from the predicted position
// over link_distance, for a start or end its distance to the nearest border in
// margins, for a jump or a reprojection error how many times its threshold,
// for a short track its points. The probabilities are a table measured with
// `swarmtrack review --truth ... --calibration-csv` on simulated training recordings
// (review_queue.cc says which; docs/benchmarks.md has the command).
double ReviewErrorProbability(ReviewKind kind, double measure);

// The bins of ReviewErrorProbability for `kind`: measures up to
// (*upper_edges)[i] fall in bin i; the last edge is +inf.
void ReviewCalibrationBins(ReviewKind kind, std::vector<double>* upper_edges);

// Finds the suspicious places, ranked by score (highest first; ties by
// frame, then kind). The rig (may be null) gives image borders, reprojection
// errors and the world unit. Throws Error(kInvalidArgument) for invalid
// options. Cost: linear in the points, plus a per-frame sweep for close
// approaches.
std::vector<ReviewItem> BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                                         const ReviewOptions& options);

// The same, stoppable (the GUI rebuilds in a worker thread and drops stale
// builds): checks `stop` once per track and once per frame of the sweep.
// Returns kCancelled with *items empty when stopped, else kSuccess.
RunStatus BuildReviewQueue(const TrackSet& tracks, const StereoRig* rig,
                           const ReviewOptions& options, const StopToken& stop,
                           std::vector<ReviewItem>* items);

// "1 point", "3 points": English plurals for the core's descriptions.
std::string CountWords(long long count, const char* singular, const char* plural);

// A length in words with its unit: metres below 1 m as mm ("0.8 mm", "15 mm",
// "1.2 m"), other units as they are ("0.8 cm"), none when `unit` is empty.
// Sets *shown_value and *shown_unit to what it wrote.
std::string FormatLength(double value, const std::string& unit, double* shown_value = nullptr,
                         std::string* shown_unit = nullptr);

}  // namespace swarmtrack
