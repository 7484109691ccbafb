#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/reconstruction/stereo_detection_source.h"
#include "core/tracks/track_set.h"

#include <array>
#include <cstdint>
#include <optional>

#include <string>
#include <vector>

namespace swarmtrack {

// Thresholds of the sanity checks run after detection and reconstruction.
struct RunCheckOptions {
  // Objects the user expects in view; 0 = unknown (the tracks stand in).
  int expected_objects = 0;
  // Warn when a camera's typical blob count per frame is more than this many
  // times the expected or tracked objects per frame (or less than 1/this).
  double blob_excess_ratio = 2.0;
  // A blob is faint when its mean contrast is below this fraction of the
  // contrast that 90 % of the camera's blobs stay under; warn when faint
  // blobs make the count blob_excess_ratio times the bright ones.
  double faint_contrast_fraction = 0.15;
  // A frame's blob count "jumps" when it differs by more than this fraction
  // from the median of the 11 frames around it.
  double count_jump_fraction = 0.5;
  // Warn when more than this fraction of a camera's frames jump.
  double jumping_frames_fraction = 0.05;
  // Tracks with fewer points than this are short.
  int short_track_points = 5;
  // Warn when more than this fraction of the tracks are short.
  double short_tracks_fraction = 0.5;
  // Warn when a left blob has more right blobs than this within the
  // epipolar gate, on average.
  double candidates_per_blob = 5.0;
  // Warn when more than this fraction of left blobs have no right blob
  // within the epipolar gate (in frames where the right camera saw any).
  double unpaired_blobs_fraction = 0.5;
  // Frames on which the epipolar checks run: the first this many in which
  // both cameras saw blobs (spread evenly when the whole recording is known).
  int sample_frames = 50;

  // Problems in words; empty when valid.
  std::vector<std::string> Validate() const;
};

// One finding, in words a user can act on: what was seen, the likely cause
// and the option to try.
struct RunWarning {
  std::string check;    // stable id: "blob_count", "count_jumps", "short_tracks", ...
  std::string message;  // one sentence or two, for the warnings panel and the CLI
};

// Gathers what the checks need while a run streams its frames and tracks,
// in memory that does not grow with the recording (a count per frame, a
// histogram of reprojection errors), then says what looks wrong.
class RunChecker {
 public:
  // `rig` (may be null: no epipolar checks) must outlive the checker;
  // epipolar_gate_px is eps_e. frame_count, when known, spreads the sampled
  // frames over the recording.
  RunChecker(const StereoRig* rig, double epipolar_gate_px, const RunCheckOptions& options,
             int64_t frame_count = -1);

  // Frames in order, from 0.
  void AddFrame(const std::vector<Detection>& left, const std::vector<Detection>& right);
  void AddTrack(const Track& track);

  // Checks of the detections: the typical count per frame against the
  // expected objects (when known), counts that jump between frames, and with
  // a rig the candidate pairings per blob and blobs far from every epipolar line.
  std::vector<RunWarning> DetectionWarnings() const;
  // The detection checks, then blobs per frame against the objects tracked
  // for at least short_track_points frames (when no count is expected),
  // mostly short tracks, and a median reprojection error above the gate.
  std::vector<RunWarning> ReconstructionWarnings() const;

 private:
  void SampleEpipolar(const std::vector<Detection>& left, const std::vector<Detection>& right);

  const StereoRig* rig_;
  double gate_;
  RunCheckOptions options_;
  int64_t sample_stride_ = 1;
  std::array<std::vector<int>, 2> counts_;  // blobs per frame, left and right
  int sampled_frames_ = 0;
  int64_t sampled_left_blobs_ = 0, candidates_ = 0, unpaired_ = 0;
  int64_t tracks_ = 0, short_tracks_ = 0, long_track_points_ = 0;
  std::vector<int64_t> error_histogram_;  // reprojection errors in 0.01 px bins
  std::array<std::vector<int64_t>, 2> contrast_histograms_;  // blob intensity in 0.001 bins
};

// A source that passes its frames through a checker on their way to the
// reconstruction.
class CheckedDetectionSource : public StereoDetectionSource {
 public:
  // Both must outlive this source.
  CheckedDetectionSource(StereoDetectionSource* source, RunChecker* checker)
      : source_(source), checker_(checker) {}
  int64_t FrameCount() const override { return source_->FrameCount(); }
  bool Next(StereoFrame* frame) override;

 private:
  StereoDetectionSource* source_;
  RunChecker* checker_;
};

// The checks on whole sequences (a RunChecker fed with them).
std::vector<RunWarning> CheckDetections(const DetectionSequence& left,
                                        const DetectionSequence& right, const StereoRig* rig,
                                        double epipolar_gate_px, const RunCheckOptions& options);
std::vector<RunWarning> CheckReconstruction(const DetectionSequence& left,
                                            const DetectionSequence& right, const TrackSet& tracks,
                                            const StereoRig& rig, double epipolar_gate_px,
                                            const RunCheckOptions& options);

// "warning: <message>" lines, one per warning, for the command line.
std::string FormatRunWarnings(const std::vector<RunWarning>& warnings);

}  // namespace swarmtrack
