#include "core/reconstruction/reconstruction_controller.h"

#include "core/base/error.h"
#include "core/geometry/triangulation.h"
#include "core/reconstruction/cost_terms.h"
#include "core/reconstruction/joint_optimizer.h"
#include "core/reconstruction/local_refiner.h"
#include "core/reconstruction/track_smoothing.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

namespace swarmtrack {
namespace {

// Points a new trajectory has when the bridger judges whether it continues
// one that ended: three give its velocity from a slope, not from two noisy points.
constexpr size_t kBridgeJudgeLength = 3;

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string JoinProblems(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& problem : problems) text += (text.empty() ? "" : "; ") + problem;
  return text;
}

// N from the detections: the most blobs one view shows in a frame, plus margins.
int EstimateSlots(const ReconstructionOptions& options, const std::vector<FramePairings>& frames) {
  if (options.num_slots > 0) return options.num_slots;
  size_t most = 0;
  for (const FramePairings& frame : frames) {
    most = std::max({most, frame.left.size(), frame.right.size()});
  }
  return static_cast<int>(std::ceil(most * (1.0 + options.slot_margin_ratio))) +
         options.slot_margin;
}

// The joint search followed by the local refinement (unless refine_depth is
// 0): frames go in, and each frame comes out once with its final slots.
struct RefinedSearch {
  RefinedSearch(const ReconstructionOptions& options, const CostParameters& parameters,
                int num_slots, LocalRefiner::EmitCallback on_frame)
      : refine(options.refine_depth > 0),
        emit(std::move(on_frame)),
        refiner(parameters, RefinerSettings::FromOptions(options), emit),
        optimizer(
            parameters, OptimizerSettings::FromOptions(options, num_slots),
            [this](const std::shared_ptr<const FramePairings>& frame, const SlotPairings& slots) {
              if (refine) {
                refiner.Push(frame, slots);
              } else {
                emit(*frame, slots);
              }
            }) {}
  void Finish() {
    optimizer.Finish();
    refiner.Finish();
  }

  const bool refine;
  const LocalRefiner::EmitCallback emit;
  LocalRefiner refiner;
  JointOptimizer optimizer;
};

// The configuration at the first frame found by solving the first `frames`
// frames backwards in time: there the first frame is the last one, reached
// with the objects' motion known, while forwards it has only epipolar
// distances to go by (two objects near one epipolar line pair crosswise).
SlotPairings ReverseStartConfiguration(const ReconstructionOptions& options,
                                       const CostParameters& parameters,
                                       const std::vector<FramePairings>& window, int frames,
                                       const StopToken& stop) {
  frames = std::min(frames, static_cast<int>(window.size()));
  const int64_t first_frame = frames - 1;  // the first frame, last in reverse
  SlotPairings first_frame_slots;
  RefinedSearch search(options, parameters, EstimateSlots(options, window),
                       [&](const FramePairings& frame, const SlotPairings& slots) {
                         if (frame.frame == first_frame) first_frame_slots = slots;
                       });
  for (int k = 0; k < frames; ++k) {
    if (stop.StopRequested()) return {};  // the forward pass sees the stop too
    FramePairings reversed = window[frames - 1 - k];
    reversed.frame = k;
    search.optimizer.AddFrame(std::move(reversed));
  }
  search.Finish();
  return first_frame_slots;
}

}  // namespace

std::optional<double> MeanNearestPairingDistance(KineticModel model,
                                                 const std::vector<FramePairings>& frames) {
  double sum = 0;
  int64_t count = 0;
  std::vector<KineticPosition> next;
  for (size_t t = 0; t + 1 < frames.size(); ++t) {
    const FramePairings& now = frames[t];
    const FramePairings& later = frames[t + 1];
    if (now.pairings.empty() || later.pairings.empty()) continue;
    next.clear();
    for (int p = 0; p < static_cast<int>(later.pairings.size()); ++p) {
      next.push_back(KineticPositionOf(model, later, p));
    }
    // Sorted on the first coordinate, whose difference bounds both distances.
    std::sort(next.begin(), next.end(),
              [](const KineticPosition& a, const KineticPosition& b) { return a.x() < b.x(); });
    for (int p = 0; p < static_cast<int>(now.pairings.size()); ++p) {
      const KineticPosition query = KineticPositionOf(model, now, p);
      const auto start =
          std::lower_bound(next.begin(), next.end(), query.x(),
                           [](const KineticPosition& a, double x) { return a.x() < x; });
      double best = std::numeric_limits<double>::infinity();
      for (auto it = start; it != next.end() && it->x() - query.x() < best; ++it) {
        best = std::min(best, KineticDistance(model, *it, query));
      }
      for (auto it = start; it != next.begin();) {
        --it;
        if (query.x() - it->x() >= best) break;
        best = std::min(best, KineticDistance(model, *it, query));
      }
      sum += best;
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

ReconstructionController::ReconstructionController(StereoRig rig, ReconstructionOptions options,
                                                   StereoDetectionSource* source)
    : rig_(std::move(rig)), options_(std::move(options)), source_(source) {}

void ReconstructionController::SetProgressCallback(ReconstructionProgressCallback callback) {
  progress_ = std::move(callback);
}

void ReconstructionController::SetTrackCallback(TrackCallback callback) {
  on_track_ = std::move(callback);
}

void ReconstructionController::SetStopToken(StopToken token) { stop_ = std::move(token); }

RunStatus ReconstructionController::Run() {
  const Clock::time_point start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  tracks_ = TrackSet();
  stats_ = ReconstructionStats();
  open_tracks_.clear();
  open_points_ = 0;
  bridger_.reset();
  next_track_id_ = 0;
  error_message_.clear();
  try {
    const std::vector<std::string> problems = options_.Validate();
    if (!problems.empty()) {
      throw Error(ErrorCode::kInvalidArgument,
                  "invalid reconstruction options: " + JoinProblems(problems));
    }
    if (IsMetricModel(options_.kinetic_model) && !rig_.HasMetric()) {
      throw Error(ErrorCode::kInvalidArgument,
                  std::string("kinetic model ") + KineticModelName(options_.kinetic_model) +
                      " needs 3D points, but the rig is weakly calibrated (F only); use imnn "
                      "or imsm");
    }
    ST_CHECK(source_ != nullptr, "a frame source is required");
    const int threads =
        options_.num_threads > 0 ? options_.num_threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([this] { RunFrames(); });
    // Trajectories that ended before the stop are finished: hand them over.
    if (status_ == RunStatus::kCancelled && bridger_) bridger_->Finish();
  } catch (const Error& error) {
    status_ = RunStatus::kFailed;
    error_message_ = error.what();
    error_code_ = error.code();
  } catch (const std::exception& error) {
    status_ = RunStatus::kFailed;
    error_message_ = error.what();
    error_code_ = ErrorCode::kInternal;
  }
  stats_.seconds = SecondsSince(start);
  stats_.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return status_;
}

void ReconstructionController::RunFrames() {
  const int64_t total = std::max<int64_t>(0, source_->FrameCount());
  const double eps_e = options_.epipolar_threshold_px;

  // Read ahead to estimate eps_k and N from the detections.
  std::vector<FramePairings> window;
  StereoFrame input;
  int64_t next_frame = 0;
  while (static_cast<int>(window.size()) < options_.estimation_frames) {
    if (stop_.StopRequested()) {
      status_ = RunStatus::kCancelled;
      return;
    }
    if (!source_->Next(&input)) break;
    window.push_back(FindPairings(rig_, next_frame++, std::move(input.left), std::move(input.right),
                                  eps_e, options_.merged_epipolar_margin_px));
  }
  double kinetic_threshold = options_.kinetic_threshold;
  if (!(kinetic_threshold > 0)) {
    // Without two consecutive frames with pairings nothing can move, so any
    // positive gate gives the same result.
    kinetic_threshold = options_.kinetic_threshold_ratio *
                        MeanNearestPairingDistance(options_.kinetic_model, window).value_or(1.0);
  }
  stats_.kinetic_threshold = kinetic_threshold;

  const CostParameters cost_parameters = CostParameters::FromOptions(options_, kinetic_threshold);
  BridgeSettings bridge;
  bridge.max_gap = options_.bridge_max_gap;
  bridge.gate = options_.bridge_gate_ratio * kinetic_threshold;
  bridge.min_length = options_.bridge_min_length;
  bridge.judge_length = kBridgeJudgeLength;
  bridge.max_trim = options_.bridge_max_trim;
  bridge.ambiguity_ratio = options_.bridge_ambiguity_ratio;
  bridge.metric = IsMetricModel(options_.kinetic_model);
  bridge.left_width = rig_.left.width;
  bridge.left_height = rig_.left.height;
  bridge.right_width = rig_.right.width;
  bridge.right_height = rig_.right.height;
  TrackBridger::GapEvidence place;
  evidence_.reset();
  if (bridge.max_gap >= 0 && bridge.metric && rig_.HasMetric()) {
    // The frames a join can reach back to: the gap, the trims and the new
    // piece's judged points.
    const int kept = bridge.max_gap + 2 * bridge.max_trim + kBridgeJudgeLength + 2;
    evidence_ = std::make_unique<GapEvidence>(rig_, 2 * eps_e, kinetic_threshold, kept);
    place = [this](TrackPoint* point, const TrackPoint* trimmed) {
      return evidence_->Place(point, trimmed);
    };
  }
  bridger_ = std::make_unique<TrackBridger>(
      bridge, [this](std::vector<TrackPoint>&& points) { EmitTrack(std::move(points)); },
      std::move(place));
  SlotPairings start_slots;
  if (options_.reverse_start_frames > 1 && window.size() >= 2) {
    start_slots = ReverseStartConfiguration(options_, cost_parameters, window,
                                            options_.reverse_start_frames, stop_);
  }
  RefinedSearch search(
      options_, cost_parameters, EstimateSlots(options_, window),
      [this](const FramePairings& frame, const SlotPairings& slots) { EmitFrame(frame, slots); });
  JointOptimizer& optimizer = search.optimizer;
  const LocalRefiner& refiner = search.refiner;
  if (!start_slots.empty()) optimizer.SeedFirstFrame(start_slots);
  const auto solve = [&](FramePairings frame) {
    const Clock::time_point frame_start = Clock::now();
    stats_.pairings += static_cast<int64_t>(frame.pairings.size());
    stats_.blobs += frame.BlobCount();
    optimizer.AddFrame(std::move(frame));
    ++stats_.frames;
    stats_.max_frame_seconds = std::max(stats_.max_frame_seconds, SecondsSince(frame_start));
    if (progress_) {
      progress_({stats_.frames, total, optimizer.LiveConfigurations(), stats_.tracks});
    }
  };
  for (FramePairings& frame : window) {
    if (stop_.StopRequested()) {
      status_ = RunStatus::kCancelled;
      return;
    }
    solve(std::move(frame));
  }
  window.clear();
  window.shrink_to_fit();
  while (true) {
    if (stop_.StopRequested()) {
      status_ = RunStatus::kCancelled;
      return;
    }
    if (!source_->Next(&input)) break;
    solve(FindPairings(rig_, next_frame++, std::move(input.left), std::move(input.right), eps_e,
                       options_.merged_epipolar_margin_px));
  }
  search.Finish();
  CloseAllTracks();
  bridger_->Finish();
  stats_.bridges = bridger_->Bridges();
  stats_.interpolated_points = bridger_->FilledFrames();
  stats_.one_view_points = bridger_->OneViewFrames();
  stats_.refine_moves = refiner.AcceptedMoves();
  stats_.refine_cost_reduction = refiner.CostReduction();
  stats_.num_slots = optimizer.NumSlots();
  stats_.peak_live_nodes = optimizer.PeakLiveNodes();
  stats_.forced_commits = optimizer.ForcedCommits();
  status_ = RunStatus::kSuccess;
}

void ReconstructionController::EmitFrame(const FramePairings& frame, const SlotPairings& slots) {
  if (evidence_) evidence_->AddFrame(frame, slots);
  if (open_tracks_.size() < slots.size()) open_tracks_.resize(slots.size());
  for (size_t s = 0; s < open_tracks_.size(); ++s) {
    const int32_t p = SlotAt(slots, s);
    if (p == kDummy) {
      if (!open_tracks_[s].empty()) CloseTrack(s);
      continue;
    }
    const Pairing& pairing = frame.pairings[p];
    const Detection& left = frame.left[pairing.left];
    const Detection& right = frame.right[pairing.right];
    TrackPoint point;
    point.frame = static_cast<FrameIndex>(frame.frame);
    point.left = Eigen::Vector2d(left.x, left.y);
    point.right = Eigen::Vector2d(right.x, right.y);
    point.left_index = pairing.left;
    point.right_index = pairing.right;
    if (rig_.HasMetric()) {
      const Triangulation triangulation = Triangulate(rig_, point.left, point.right);
      point.position = triangulation.ok ? triangulation.point : pairing.point;
    }
    if (options_.smooth_positions && (left.merged || right.merged)) {
      ++merged_points_[{frame.frame, pairing.left, pairing.right}];
    }
    open_tracks_[s].push_back(point);
    ++open_points_;
    if (open_tracks_[s].size() == kBridgeJudgeLength) {
      const size_t before = open_tracks_[s].size();
      if (bridger_->Continue(&open_tracks_[s])) {
        open_points_ += static_cast<int64_t>(open_tracks_[s].size() - before);
      }
    }
  }
  bridger_->Advance(frame.frame);
  stats_.peak_open_points =
      std::max(stats_.peak_open_points, open_points_ + bridger_->WaitingPoints());
}

void ReconstructionController::CloseTrack(size_t slot) {
  open_points_ -= static_cast<int64_t>(open_tracks_[slot].size());
  std::vector<TrackPoint> points = std::move(open_tracks_[slot]);
  open_tracks_[slot].clear();
  // A piece that ends before it was judged may still continue one that waits.
  if (points.size() >= 2 && points.size() < kBridgeJudgeLength) bridger_->Continue(&points);
  bridger_->Ended(std::move(points));
}

void ReconstructionController::EmitTrack(std::vector<TrackPoint>&& points) {
  Track track;
  track.id = next_track_id_++;
  track.points = std::move(points);
  if (options_.smooth_positions) {
    std::vector<bool> merged(track.points.size(), false);
    for (size_t i = 0; i < track.points.size(); ++i) {
      const TrackPoint& point = track.points[i];
      const auto it = merged_points_.find({point.frame, point.left_index, point.right_index});
      if (it == merged_points_.end()) continue;
      merged[i] = true;
      if (--it->second == 0) merged_points_.erase(it);
    }
    SmoothTrackPositions(&track.points, merged);
  }
  ++stats_.tracks;
  if (on_track_) {
    on_track_(std::move(track));
  } else {
    tracks_.Add(std::move(track));
  }
}

void ReconstructionController::CloseAllTracks() {
  for (size_t s = 0; s < open_tracks_.size(); ++s) {
    if (!open_tracks_[s].empty()) CloseTrack(s);
  }
}

}  // namespace swarmtrack
