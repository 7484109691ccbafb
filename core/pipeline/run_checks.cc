#include "core/pipeline/run_checks.h"

#include "core/geometry/epipolar.h"
#include "core/tracks/reprojection_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace swarmtrack {
namespace {

constexpr int kJumpWindow = 5;      // frames on each side of the local median
constexpr int kMinJumpBlobs = 3;    // a change of fewer blobs is never a jump
constexpr int kMinFramesForJumps = 11;

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string Percent(double fraction) { return Fixed(100.0 * fraction, 0) + " %"; }

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle),
                   values.end());
  return values[middle];
}

std::vector<double> CountsPerFrame(const DetectionSequence& detections) {
  std::vector<double> counts;
  counts.reserve(detections.frames.size());
  for (const auto& frame : detections.frames) counts.push_back(static_cast<double>(frame.size()));
  return counts;
}

void RequireFraction(double value, const char* name, std::vector<std::string>* problems) {
  if (!(std::isfinite(value) && value > 0.0 && value <= 1.0)) {
    problems->push_back(std::string(name) + " must be in (0, 1], got " + Fixed(value, 3));
  }
}

void CheckJumps(const std::vector<double>& counts, const char* camera,
                const RunCheckOptions& options, std::vector<RunWarning>* warnings) {
  const int frames = static_cast<int>(counts.size());
  if (frames < kMinFramesForJumps) return;
  int jumping = 0;
  int first_jump = -1;
  for (int f = 0; f < frames; ++f) {
    const int begin = std::max(0, f - kJumpWindow);
    const int end = std::min(frames, f + kJumpWindow + 1);
    const double local =
        Median(std::vector<double>(counts.begin() + begin, counts.begin() + end));
    const double change = std::abs(counts[f] - local);
    if (change >= kMinJumpBlobs && change > options.count_jump_fraction * local) {
      ++jumping;
      if (first_jump < 0) first_jump = f;
    }
  }
  const double fraction = static_cast<double>(jumping) / frames;
  if (fraction <= options.jumping_frames_fraction) return;
  warnings->push_back(
      {"count_jumps",
       std::string("the ") + camera + " camera's blob count jumps in " + std::to_string(jumping) +
           " of " + std::to_string(frames) + " frames (first at frame " +
           std::to_string(first_jump) + ") by more than " +
           Percent(options.count_jump_fraction) +
           " from the frames around it: flicker, dropped frames or a changing light? Open the "
           "detection preview on those frames; more Background frames or a lower Noise factor "
           "may help."});
}

// `objects`: expected or followed objects per frame, in `objects_words`.
// Fewer blobs than objects is reported only when the objects are expected
// ones (followed objects cannot outnumber blobs).
void CheckCountAgainst(const std::vector<double>& counts, const char* camera, double objects,
                       const std::string& objects_words, bool report_fewer,
                       const RunCheckOptions& options, std::vector<RunWarning>* warnings) {
  if (counts.empty()) return;
  const double typical = Median(counts);
  if (objects <= 0.0) {
    if (typical > 0.0) {
      warnings->push_back(
          {"blob_count", std::string("the ") + camera + " camera has about " + Fixed(typical, 0) +
                             " blobs per frame, but there are no " + objects_words +
                             ": false blobs, or the wrong rig for these videos? Open the "
                             "detection preview, and check the rig."});
    }
    return;
  }
  const double ratio = typical / objects;
  if (ratio > options.blob_excess_ratio) {
    warnings->push_back(
        {"blob_count",
         "about " + Fixed(ratio, 1) + "x more blobs per frame in the " + camera + " camera (" +
             Fixed(typical, 0) + ") than " + objects_words + " (" + Fixed(objects, 0) +
             "): compression artefacts or noise seen as objects? Raise Noise factor or Min area, "
             "or open the detection preview."});
  } else if (report_fewer && ratio < 1.0 / options.blob_excess_ratio) {
    warnings->push_back(
        {"blob_count",
         "about " + Fixed(1.0 / ratio, 1) + "x fewer blobs per frame in the " + camera +
             " camera (" + Fixed(typical, 0) + ") than " + objects_words + " (" +
             Fixed(objects, 0) +
             "): objects missed? Lower Noise factor or Min area, or check Polarity in the "
             "detection preview."});
  }
}

// Frames spread evenly over both cameras' common frames.
std::vector<size_t> SampleFrames(size_t frames, int samples) {
  std::vector<size_t> chosen;
  if (frames == 0) return chosen;
  const size_t count = std::min(frames, static_cast<size_t>(samples));
  for (size_t i = 0; i < count; ++i) {
    chosen.push_back(count == 1 ? 0 : i * (frames - 1) / (count - 1));
  }
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

void CheckEpipolar(const DetectionSequence& left, const DetectionSequence& right,
                   const StereoRig& rig, double gate, const RunCheckOptions& options,
                   std::vector<RunWarning>* warnings) {
  const size_t frames = std::min(left.frames.size(), right.frames.size());
  int64_t left_blobs = 0;
  int64_t candidates = 0;
  int64_t unpaired = 0;
  for (const size_t f : SampleFrames(frames, options.sample_frames)) {
    const auto& right_frame = right.frames[f];
    if (right_frame.empty()) continue;
    std::vector<Eigen::Vector2d> right_ideal;
    right_ideal.reserve(right_frame.size());
    for (const Detection& d : right_frame) {
      right_ideal.push_back(rig.right.UndistortPixel({d.x, d.y}));
    }
    for (const Detection& d : left.frames[f]) {
      const Eigen::Vector2d left_ideal = rig.left.UndistortPixel({d.x, d.y});
      int within = 0;
      for (const Eigen::Vector2d& r : right_ideal) {
        if (PairingCostIdeal(rig.F, left_ideal, r) < gate) ++within;
      }
      ++left_blobs;
      candidates += within;
      if (within == 0) ++unpaired;
    }
  }
  if (left_blobs == 0) return;
  const double unpaired_fraction = static_cast<double>(unpaired) / left_blobs;
  if (unpaired_fraction > options.unpaired_blobs_fraction) {
    warnings->push_back(
        {"rig_fit", Percent(unpaired_fraction) +
                        " of the left camera's blobs have no right blob within the epipolar "
                        "gate (" + Fixed(gate, 1) +
                        " px): the rig does not seem to fit these videos (another rig, cameras "
                        "swapped, or frames out of sync?). Check the rig, or the cameras' frame "
                        "offsets."});
    return;  // the pairing count means nothing with a wrong rig
  }
  const double per_blob = static_cast<double>(candidates) / left_blobs;
  if (per_blob > options.candidates_per_blob) {
    warnings->push_back(
        {"candidates", "each left blob has " + Fixed(per_blob, 1) +
                           " right blobs within the epipolar gate (" + Fixed(gate, 1) +
                           " px) on average: the matching is ambiguous (false blobs, a very "
                           "dense swarm, or a gate too wide). Lower Epipolar threshold, raise "
                           "Noise factor, or add a camera."});
  }
}

}  // namespace

std::vector<std::string> RunCheckOptions::Validate() const {
  std::vector<std::string> problems;
  if (expected_objects < 0) {
    problems.push_back("expected_objects must be >= 0 (0 = unknown), got " +
                       std::to_string(expected_objects));
  }
  if (!(std::isfinite(blob_excess_ratio) && blob_excess_ratio > 1.0)) {
    problems.push_back("blob_excess_ratio must be a number > 1, got " +
                       Fixed(blob_excess_ratio, 3));
  }
  if (!(std::isfinite(count_jump_fraction) && count_jump_fraction > 0.0)) {
    problems.push_back("count_jump_fraction must be a positive number, got " +
                       Fixed(count_jump_fraction, 3));
  }
  RequireFraction(jumping_frames_fraction, "jumping_frames_fraction", &problems);
  if (short_track_points < 1 || short_track_points > 1000) {
    problems.push_back("short_track_points must be in [1, 1000], got " +
                       std::to_string(short_track_points));
  }
  RequireFraction(short_tracks_fraction, "short_tracks_fraction", &problems);
  if (!(std::isfinite(candidates_per_blob) && candidates_per_blob > 0.0)) {
    problems.push_back("candidates_per_blob must be a positive number, got " +
                       Fixed(candidates_per_blob, 3));
  }
  RequireFraction(unpaired_blobs_fraction, "unpaired_blobs_fraction", &problems);
  if (sample_frames < 1 || sample_frames > 100000) {
    problems.push_back("sample_frames must be in [1, 100000], got " +
                       std::to_string(sample_frames));
  }
  return problems;
}

std::vector<RunWarning> CheckDetections(const DetectionSequence& left,
                                        const DetectionSequence& right, const StereoRig* rig,
                                        double epipolar_gate_px, const RunCheckOptions& options) {
  std::vector<RunWarning> warnings;
  const std::vector<double> left_counts = CountsPerFrame(left);
  const std::vector<double> right_counts = CountsPerFrame(right);
  if (options.expected_objects > 0) {
    CheckCountAgainst(left_counts, "left", options.expected_objects, "the objects expected",
                      /*report_fewer=*/true, options, &warnings);
    CheckCountAgainst(right_counts, "right", options.expected_objects, "the objects expected",
                      /*report_fewer=*/true, options, &warnings);
  }
  CheckJumps(left_counts, "left", options, &warnings);
  CheckJumps(right_counts, "right", options, &warnings);
  if (rig != nullptr && epipolar_gate_px > 0.0) {
    CheckEpipolar(left, right, *rig, epipolar_gate_px, options, &warnings);
  }
  return warnings;
}

std::vector<RunWarning> CheckReconstruction(const DetectionSequence& left,
                                            const DetectionSequence& right, const TrackSet& tracks,
                                            const StereoRig& rig, double epipolar_gate_px,
                                            const RunCheckOptions& options) {
  std::vector<RunWarning> warnings =
      CheckDetections(left, right, &rig, epipolar_gate_px, options);
  // Objects followed per frame: points of tracks that are not short.
  const size_t frames = std::max(left.frames.size(), right.frames.size());
  int64_t long_track_points = 0;
  int64_t short_tracks = 0;
  for (const Track& track : tracks.tracks()) {
    if (static_cast<int>(track.size()) < options.short_track_points) {
      ++short_tracks;
    } else {
      long_track_points += static_cast<int64_t>(track.size());
    }
  }
  if (options.expected_objects == 0 && frames > 0) {
    const double followed = static_cast<double>(long_track_points) / static_cast<double>(frames);
    const std::string words = "objects followed for " + std::to_string(options.short_track_points) +
                              " frames or more";
    CheckCountAgainst(CountsPerFrame(left), "left", followed, words, /*report_fewer=*/false,
                      options, &warnings);
    CheckCountAgainst(CountsPerFrame(right), "right", followed, words, /*report_fewer=*/false,
                      options, &warnings);
  }
  if (!tracks.empty()) {
    const double fraction = static_cast<double>(short_tracks) / static_cast<double>(tracks.size());
    if (fraction > options.short_tracks_fraction) {
      warnings.push_back(
          {"short_tracks",
           Percent(fraction) + " of the " + std::to_string(tracks.size()) +
               " tracks are shorter than " + std::to_string(options.short_track_points) +
               " frames: false blobs (raise Noise factor), or motion faster than the kinetic "
               "gate (raise Kinetic threshold)?"});
    }
  }
  if (rig.HasMetric() && epipolar_gate_px > 0.0) {
    std::vector<double> errors;
    for (const Track& track : tracks.tracks()) {
      for (const TrackPoint& point : track.points) {
        const double error = PointReprojectionError(point, rig);
        if (std::isfinite(error)) errors.push_back(error);
      }
    }
    const double median = Median(errors);
    if (!errors.empty() && median > epipolar_gate_px) {
      warnings.push_back(
          {"reprojection", "the median reprojection error of the tracks' points is " +
                               Fixed(median, 2) + " px, above the epipolar gate (" +
                               Fixed(epipolar_gate_px, 1) +
                               " px): the calibration does not fit well (lens distortion, or "
                               "a rig from another session?). Recalibrate, or check the rig."});
    }
  }
  return warnings;
}

std::string FormatRunWarnings(const std::vector<RunWarning>& warnings) {
  std::ostringstream out;
  for (const RunWarning& warning : warnings) out << "warning: " << warning.message << "\n";
  return out.str();
}

}  // namespace swarmtrack
