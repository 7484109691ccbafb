#pragma once

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/geometry/stereo_rig.h"
#include "core/reconstruction/frame_pairings.h"
#include "core/reconstruction/gap_evidence.h"
#include "core/reconstruction/reconstruction_options.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/reconstruction/track_bridger.h"
#include "core/tracks/track_set.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace swarmtrack {

// Reported once per solved frame.
struct ReconstructionProgress {
  int64_t frame = 0;            // frames solved so far
  int64_t total = 0;            // frames in the recording, 0 when unknown
  int live_configurations = 0;  // configurations kept after this frame
  int64_t tracks = 0;           // trajectories finished so far
};

using ReconstructionProgressCallback = std::function<void(const ReconstructionProgress&)>;
// Receives each finished trajectory, ids increasing, points sorted by frame.
using TrackCallback = std::function<void(Track&&)>;

// Figures of one run, for --stats and the benchmarks.
struct ReconstructionStats {
  int64_t frames = 0;                // frames solved
  int num_slots = 0;                 // N at the end (estimated, grown when needed)
  double kinetic_threshold = 0;      // eps_k used (given or automatic)
  int64_t pairings = 0;              // pairings over all frames
  int64_t blobs = 0;                 // left plus right detections over all frames
  int64_t tracks = 0;                // trajectories emitted
  int64_t peak_live_nodes = 0;       // most configuration nodes alive at once
  int64_t forced_commits = 0;        // frames committed by the delay L, not by agreement
  int64_t peak_open_points = 0;      // most points held at once in unfinished tracks
  int64_t refine_moves = 0;          // moves the local refinement accepted
  int64_t bridges = 0;               // interrupted trajectories joined (TrackBridger)
  int64_t interpolated_points = 0;   // frames those joins filled
  int64_t one_view_points = 0;       // of those, placed on what one camera saw
  double refine_cost_reduction = 0;  // total cost E those moves removed
  double seconds = 0;                // wall time of Run()
  double cpu_seconds = 0;            // process CPU time of Run() (all threads)
  double max_frame_seconds = 0;      // slowest frame
};

// The paper's joint stereo matching and tracking, as a controller: reads
// frames from a StereoDetectionSource, streams finished trajectories out, runs in
// bounded memory, can be stopped between frames, and gives the same tracks
// for the same input and options whatever the thread count.
class ReconstructionController {
 public:
  // `source` must outlive the controller.
  ReconstructionController(StereoRig rig, ReconstructionOptions options,
                           StereoDetectionSource* source);

  void SetProgressCallback(ReconstructionProgressCallback callback);
  // With a track callback, tracks are handed over and not kept in tracks().
  void SetTrackCallback(TrackCallback callback);
  void SetStopToken(StopToken token);

  // Runs to the end, until stopped (checked before every frame) or until an
  // error (kFailed, message in error_message()). Invalid options fail.
  RunStatus Run();

  RunStatus status() const { return status_; }
  const std::string& error_message() const { return error_message_; }
  // Category of the failure (kInvalidArgument for bad options, kParse for a
  // bad input file, ...); meaningful when status() is kFailed.
  ErrorCode error_code() const { return error_code_; }
  // The finished trajectories (unless a track callback took them).
  const TrackSet& tracks() const { return tracks_; }
  TrackSet TakeTracks() { return std::move(tracks_); }
  const ReconstructionStats& stats() const { return stats_; }

 private:
  void RunFrames();
  void EmitFrame(const FramePairings& frame, const std::vector<int32_t>& slots);
  void CloseTrack(size_t slot);
  void CloseAllTracks();
  void EmitTrack(std::vector<TrackPoint>&& points);

  StereoRig rig_;
  ReconstructionOptions options_;
  StereoDetectionSource* source_;
  ReconstructionProgressCallback progress_;
  TrackCallback on_track_;
  StopToken stop_;
  RunStatus status_ = RunStatus::kFailed;
  std::string error_message_;
  ErrorCode error_code_ = ErrorCode::kInternal;
  TrackSet tracks_;
  ReconstructionStats stats_;
  std::vector<std::vector<TrackPoint>> open_tracks_;  // per slot, the trajectory in progress
  int64_t open_points_ = 0;                           // points in open_tracks_
  // Points made from a merged blob (frame, left index, right index -> how many
  // open tracks hold it), kept only while smoothing is on and the point is not
  // yet emitted: SmoothTrackPositions treats them as outliers.
  std::map<std::tuple<int64_t, int, int>, int> merged_points_;
  std::unique_ptr<TrackBridger> bridger_;  // ended trajectories waiting for a join
  std::unique_ptr<GapEvidence> evidence_;  // the blobs of the frames a join may fill
  TrackId next_track_id_ = 0;
};

// Mean over the pairings of each frame of the distance to the nearest pairing
// of the next frame, with the nearest-neighbour distance of `model` (3D for
// NN/SM, the sum of both image distances for IMNN/IMSM). nullopt when no two
// consecutive frames have pairings.
std::optional<double> MeanNearestPairingDistance(KineticModel model,
                                                 const std::vector<FramePairings>& frames);

}  // namespace swarmtrack
