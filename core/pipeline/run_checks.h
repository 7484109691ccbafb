#pragma once

#include "core/geometry/stereo_rig.h"
#include "core/io/detections.h"
#include "core/tracks/track_set.h"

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
  // Frames, evenly spread, on which the epipolar checks run.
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

// Checks of two cameras' detections: the typical count per frame against the
// expected objects (when known), and counts that jump between frames. With
// a metric or weak rig, also the candidate pairings per blob and blobs far
// from every epipolar line (eps_e: the epipolar gate in pixels).
std::vector<RunWarning> CheckDetections(const DetectionSequence& left,
                                        const DetectionSequence& right, const StereoRig* rig,
                                        double epipolar_gate_px, const RunCheckOptions& options);

// Checks of a reconstruction: the detection checks, blobs per frame against
// the objects tracked for at least short_track_points frames (when no count
// is expected), short tracks, and a median reprojection error above the gate.
std::vector<RunWarning> CheckReconstruction(const DetectionSequence& left,
                                            const DetectionSequence& right, const TrackSet& tracks,
                                            const StereoRig& rig, double epipolar_gate_px,
                                            const RunCheckOptions& options);

// "warning: <message>" lines, one per warning, for the command line.
std::string FormatRunWarnings(const std::vector<RunWarning>& warnings);

}  // namespace swarmtrack
