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

std::vector<double> AsDoubles(const std::vector<int>& counts) {
  return std::vector<double>(counts.begin(), counts.end());
}

constexpr double kErrorBinPx = 0.01;
constexpr size_t kErrorBins = 10000;  // up to 100 px; larger errors fall in the last bin

constexpr size_t kContrastBins = 1000;  // intensity 0..1

// Blobs much fainter than the camera's bright ones: compression artefacts
// and noise, which come in large numbers and low contrast.
void CheckFaintBlobs(const std::vector<int64_t>& histogram, const char* camera, size_t frames,
                     const RunCheckOptions& options, std::vector<RunWarning>* warnings) {
  int64_t total = 0;
  for (int64_t count : histogram) total += count;
  if (total == 0 || frames == 0) return;
  // The contrast that 90 % of the blobs stay under.
  int64_t cumulative = 0;
  size_t p90 = 0;
  for (; p90 < histogram.size(); ++p90) {
    cumulative += histogram[p90];
    if (10 * cumulative >= 9 * total) break;
  }
  const size_t faint_below =
      static_cast<size_t>(options.faint_contrast_fraction * static_cast<double>(p90 + 1));
  int64_t faint = 0;
  for (size_t bin = 0; bin < faint_below && bin < histogram.size(); ++bin) faint += histogram[bin];
  const int64_t bright = total - faint;
  if (bright == 0) return;
  const double ratio = static_cast<double>(total) / static_cast<double>(bright);
  if (ratio <= options.blob_excess_ratio) return;
  const double per_frame = static_cast<double>(total) / static_cast<double>(frames);
  const double bright_per_frame = static_cast<double>(bright) / static_cast<double>(frames);
  warnings->push_back(
      {"faint_blobs",
       "about " + Fixed(ratio, 1) + "x more blobs per frame in the " + camera + " camera (" +
           Fixed(per_frame, 0) + ") than bright ones (" + Fixed(bright_per_frame, 0) +
           "), the others below " + Percent(options.faint_contrast_fraction) +
           " of the bright blobs' contrast: compression artefacts or noise seen as objects? Raise "
           "Noise factor or the threshold, or open the detection preview."});
}

// The median of a histogram of 0.01 px bins; negative when empty.
double HistogramMedian(const std::vector<int64_t>& histogram) {
  int64_t total = 0;
  for (int64_t count : histogram) total += count;
  if (total == 0) return -1.0;
  int64_t cumulative = 0;
  for (size_t bin = 0; bin < histogram.size(); ++bin) {
    cumulative += histogram[bin];
    if (2 * cumulative >= total) return (static_cast<double>(bin) + 0.5) * kErrorBinPx;
  }
  return static_cast<double>(histogram.size()) * kErrorBinPx;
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

// The epipolar findings from the sampled blobs.
void EpipolarWarnings(int64_t left_blobs, int64_t candidates, int64_t unpaired, double gate,
                      const RunCheckOptions& options, std::vector<RunWarning>* warnings) {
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
  RequireFraction(faint_contrast_fraction, "faint_contrast_fraction", &problems);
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

RunChecker::RunChecker(const StereoRig* rig, double epipolar_gate_px,
                       const RunCheckOptions& options, int64_t frame_count)
    : rig_(rig), gate_(epipolar_gate_px), options_(options) {
  if (frame_count > options_.sample_frames) sample_stride_ = frame_count / options_.sample_frames;
}

void RunChecker::AddFrame(const std::vector<Detection>& left,
                          const std::vector<Detection>& right) {
  const int64_t frame = static_cast<int64_t>(counts_[0].size());
  counts_[0].push_back(static_cast<int>(left.size()));
  counts_[1].push_back(static_cast<int>(right.size()));
  for (int camera = 0; camera < 2; ++camera) {
    for (const Detection& d : camera == 0 ? left : right) {
      if (!std::isfinite(d.intensity)) continue;  // detections files may leave it out
      std::vector<int64_t>& histogram = contrast_histograms_[camera];
      if (histogram.empty()) histogram.assign(kContrastBins, 0);
      const double clamped = std::clamp(d.intensity, 0.0, 1.0);
      ++histogram[std::min(kContrastBins - 1, static_cast<size_t>(clamped * kContrastBins))];
    }
  }
  if (rig_ != nullptr && gate_ > 0.0 && sampled_frames_ < options_.sample_frames &&
      frame % sample_stride_ == 0 && !left.empty() && !right.empty()) {
    SampleEpipolar(left, right);
  }
}

void RunChecker::SampleEpipolar(const std::vector<Detection>& left,
                                const std::vector<Detection>& right) {
  ++sampled_frames_;
  std::vector<Eigen::Vector2d> right_ideal;
  right_ideal.reserve(right.size());
  for (const Detection& d : right) right_ideal.push_back(rig_->right.UndistortPixel({d.x, d.y}));
  for (const Detection& d : left) {
    const Eigen::Vector2d left_ideal = rig_->left.UndistortPixel({d.x, d.y});
    int within = 0;
    for (const Eigen::Vector2d& r : right_ideal) {
      if (PairingCostIdeal(rig_->F, left_ideal, r) < gate_) ++within;
    }
    ++sampled_left_blobs_;
    candidates_ += within;
    if (within == 0) ++unpaired_;
  }
}

void RunChecker::AddTrack(const Track& track) {
  ++tracks_;
  if (static_cast<int>(track.size()) < options_.short_track_points) {
    ++short_tracks_;
  } else {
    long_track_points_ += static_cast<int64_t>(track.size());
  }
  if (rig_ == nullptr || !rig_->HasMetric()) return;
  if (error_histogram_.empty()) error_histogram_.assign(kErrorBins, 0);
  for (const TrackPoint& point : track.points) {
    const double error = PointReprojectionError(point, *rig_);
    if (!std::isfinite(error)) continue;
    ++error_histogram_[std::min(kErrorBins - 1, static_cast<size_t>(error / kErrorBinPx))];
  }
}

std::vector<RunWarning> RunChecker::DetectionWarnings() const {
  std::vector<RunWarning> warnings;
  if (options_.expected_objects > 0) {
    CheckCountAgainst(AsDoubles(counts_[0]), "left", options_.expected_objects,
                      "the objects expected", /*report_fewer=*/true, options_, &warnings);
    CheckCountAgainst(AsDoubles(counts_[1]), "right", options_.expected_objects,
                      "the objects expected", /*report_fewer=*/true, options_, &warnings);
  }
  CheckFaintBlobs(contrast_histograms_[0], "left", counts_[0].size(), options_, &warnings);
  CheckFaintBlobs(contrast_histograms_[1], "right", counts_[1].size(), options_, &warnings);
  CheckJumps(AsDoubles(counts_[0]), "left", options_, &warnings);
  CheckJumps(AsDoubles(counts_[1]), "right", options_, &warnings);
  EpipolarWarnings(sampled_left_blobs_, candidates_, unpaired_, gate_, options_, &warnings);
  return warnings;
}

std::vector<RunWarning> RunChecker::ReconstructionWarnings() const {
  std::vector<RunWarning> warnings = DetectionWarnings();
  const size_t frames = counts_[0].size();
  // Faint blobs already explain an excess; saying it again against the
  // followed objects adds nothing.
  const bool faint = std::any_of(warnings.begin(), warnings.end(),
                                 [](const RunWarning& w) { return w.check == "faint_blobs"; });
  if (options_.expected_objects == 0 && frames > 0 && !faint) {
    // Objects followed per frame: points of the tracks that are not short.
    const double followed = static_cast<double>(long_track_points_) / static_cast<double>(frames);
    const std::string words = "objects followed for " +
                              std::to_string(options_.short_track_points) + " frames or more";
    CheckCountAgainst(AsDoubles(counts_[0]), "left", followed, words, /*report_fewer=*/false,
                      options_, &warnings);
    CheckCountAgainst(AsDoubles(counts_[1]), "right", followed, words, /*report_fewer=*/false,
                      options_, &warnings);
  }
  if (tracks_ > 0) {
    const double fraction = static_cast<double>(short_tracks_) / static_cast<double>(tracks_);
    if (fraction > options_.short_tracks_fraction) {
      warnings.push_back(
          {"short_tracks",
           Percent(fraction) + " of the " + std::to_string(tracks_) + " tracks are shorter than " +
               std::to_string(options_.short_track_points) +
               " frames: false blobs (raise Noise factor), or motion faster than the kinetic "
               "gate (raise Kinetic threshold)?"});
    }
  }
  const double median = HistogramMedian(error_histogram_);
  if (gate_ > 0.0 && median > gate_) {
    warnings.push_back(
        {"reprojection", "the median reprojection error of the tracks' points is " +
                             Fixed(median, 2) + " px, above the epipolar gate (" +
                             Fixed(gate_, 1) +
                             " px): the calibration does not fit well (lens distortion, or "
                             "a rig from another session?). Recalibrate, or check the rig."});
  }
  return warnings;
}

bool CheckedDetectionSource::Next(StereoFrame* frame) {
  if (!source_->Next(frame)) return false;
  checker_->AddFrame(frame->left, frame->right);
  return true;
}

namespace {

RunChecker FedChecker(const DetectionSequence& left, const DetectionSequence& right,
                      const StereoRig* rig, double gate, const RunCheckOptions& options) {
  const size_t frames = std::max(left.frames.size(), right.frames.size());
  RunChecker checker(rig, gate, options, static_cast<int64_t>(frames));
  const std::vector<Detection> none;
  for (size_t f = 0; f < frames; ++f) {
    checker.AddFrame(f < left.frames.size() ? left.frames[f] : none,
                     f < right.frames.size() ? right.frames[f] : none);
  }
  return checker;
}

}  // namespace

std::vector<RunWarning> CheckDetections(const DetectionSequence& left,
                                        const DetectionSequence& right, const StereoRig* rig,
                                        double epipolar_gate_px, const RunCheckOptions& options) {
  return FedChecker(left, right, rig, epipolar_gate_px, options).DetectionWarnings();
}

std::vector<RunWarning> CheckReconstruction(const DetectionSequence& left,
                                            const DetectionSequence& right, const TrackSet& tracks,
                                            const StereoRig& rig, double epipolar_gate_px,
                                            const RunCheckOptions& options) {
  RunChecker checker = FedChecker(left, right, &rig, epipolar_gate_px, options);
  for (const Track& track : tracks.tracks()) checker.AddTrack(track);
  return checker.ReconstructionWarnings();
}

std::string FormatRunWarnings(const std::vector<RunWarning>& warnings) {
  std::ostringstream out;
  for (const RunWarning& warning : warnings) out << "warning: " << warning.message << "\n";
  return out.str();
}

}  // namespace swarmtrack
