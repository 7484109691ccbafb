#pragma once

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/io/detections.h"
#include "core/io/video_source.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace swarmtrack {

// Which way objects differ from the background.
enum class Polarity {
  kDarkOnBright,  // objects darker than the background (backlit flies)
  kBrightOnDark,  // objects brighter than the background (lit birds at dusk)
};

enum class ThresholdMode {
  kAutomatic,  // noise_factor x robust noise sigma, raised above compression artefacts

  kAbsolute,  // the fixed `threshold` in grey levels
};

// What a frame that cannot be read (corrupt image, video data that ends
// early, a frame of another size) does to a detection run.
enum class BadFramePolicy {
  kFail,  // the run fails with an error naming the file and the frame
  kSkip,  // the frame counts as one without detections, with a warning
};

const char* PolarityName(Polarity polarity);
const char* ThresholdModeName(ThresholdMode mode);
const char* BadFramePolicyName(BadFramePolicy policy);

// A frame left out under BadFramePolicy::kSkip.
struct SkippedFrame {
  std::string source;  // the video or image folder
  int frame = 0;       // synchronized frame index
  std::string reason;  // the read error, naming the file and the frame
};

struct DetectionOptions {
  // Objects darker or brighter than the background.
  Polarity polarity = Polarity::kDarkOnBright;
  // Frames sampled evenly over the whole sequence for the median background.
  int background_frames = 25;
  // Automatic (noise based) or absolute threshold.
  ThresholdMode threshold_mode = ThresholdMode::kAutomatic;
  // Absolute threshold in grey levels of the image depth (0..255 or 0..65535).
  double threshold = 20;
  // Automatic threshold = noise_factor x noise sigma (1.4826 x MAD), at least 1 grey level.
  double noise_factor = 6;
  // Radius of the square structuring element of the morphological opening; 0 = no opening.
  int opening_radius = 0;
  // Smallest blob kept, in pixels.
  int min_area = 3;
  // Largest blob kept, in pixels.
  int max_area = 5000;
  // Mark blobs much larger than the typical blob as merged.
  bool mark_merged = true;
  // A blob is merged when its area >= merged_area_factor x the typical area. Two
  // touching 5 px discs cover only ~1.85x one disc's thresholded area (their
  // anti-aliased rims overlap), so 1.8 would miss half of them.
  double merged_area_factor = 1.6;
  // Typical blob area in pixels; 0 = the median area of all blobs of the camera.
  double typical_area = 0;
  // First frame to process (synchronized index).
  int first_frame = 0;
  // Last frame to process, inclusive; -1 = the last frame of the source.
  int last_frame = -1;
  // Unreadable frames fail the run or are skipped with a warning.
  BadFramePolicy bad_frames = BadFramePolicy::kFail;

  std::vector<std::string> Validate() const;
};

// Up to `sample_count` frames spread evenly over the whole source, both ends
// included (all frames if it has fewer). Checks the stop token per frame and
// returns what it has read so far when stopped. With `skipped`, frames that
// cannot be read are left out and listed there instead of throwing.
std::vector<cv::Mat> SampleFrames(FrameSource& source, int sample_count,
                                  const StopToken& stop = StopToken(),
                                  const ProgressCallback& progress = nullptr,
                                  std::vector<SkippedFrame>* skipped = nullptr);

// True for the errors FrameSource::Frame() throws for a frame that cannot be
// read (undecodable data, another size or depth), which kSkip skips.
bool IsUnreadableFrameError(const Error& error);

// Per-pixel median (the upper one for an even count): objects that move
// vanish from it. Frames share size and depth.
cv::Mat MedianBackground(const std::vector<cv::Mat>& frames);

// Robust noise sigma of single pixels, in grey levels, from the differences of
// consecutive frames: 1.4826 x median |f[k+1] - f[k]| / sqrt(2). A static
// background cancels and moving objects are outliers the median ignores.
// Quantized differences are interpolated within their histogram bin, so
// sigmas below one grey level are still resolved. Clipped pixels (0 or full
// scale) are left out; 0 when all are clipped. Needs >= 2 frames.
double EstimateNoiseSigma(const std::vector<cv::Mat>& frames);

// 255 for 8-bit images, 65535 for 16-bit: contrast is a fraction of it.
double FullScale(int depth);

// One blob's peak contrast (largest polarity-signed difference to the
// background, grey levels) and where it is.
struct BlobPeak {
  int frame = 0;    // index into the frames given
  double x = 0;     // mean column of its pixels
  double y = 0;     // mean row of its pixels
  double peak = 0;  // grey levels
};

// Every blob of `min_area` pixels or more whose pixels exceed `threshold`,
// over all `frames`, frame by frame in raster order.
std::vector<BlobPeak> BlobPeakContrasts(const std::vector<cv::Mat>& frames,
                                        const cv::Mat& background, Polarity polarity,
                                        double threshold, int min_area);

// How ThresholdMode::kAutomatic chose its threshold. Lossy codecs (MJPEG,
// H.264) smooth the sensor noise, so noise_factor x sigma falls below their
// block and ringing artefacts. Blobs found at that noise threshold then form
// two groups of peak contrast, artefacts a few grey levels deep and objects
// far deeper, and the artefacts lie next to the objects (within
// kArtefactRadius, the blocks and ringing around them, kArtefactNearRatio
// times more often than chance). Only then is the
// threshold raised, halfway in log contrast between the top of the
// artefacts' group (its 99th percentile) and the objects' median peak, to at
// most half that median. Faint objects of a real recording are a group of
// their own but lie anywhere, and keep the noise threshold; so do lossless
// frames, which have one group.
struct AutomaticThreshold {
  double noise_sigma = 0;      // robust temporal noise sigma, grey levels
  double noise_threshold = 0;  // max(1, noise_factor x noise_sigma)
  int blob_count = 0;          // blobs of the sampled frames at the noise threshold
  int faint_count = 0;         // of them, in the low-contrast group (0: one group)
  double faint_near = 0;       // fraction of the faint group within kArtefactRadius of a deep blob
  double faint_near_by_chance = 0;  // that fraction for blobs placed at random
  int artefact_count = 0;           // faint blobs taken for artefacts (0: threshold not raised)
  double artefact_peak = 0;         // 99th percentile peak of the low group (0: one group)
  double object_peak = 0;           // median peak of the objects' group
  double threshold = 0;             // what detection uses, grey levels
  std::string explanation;          // the above in words, for the user
};

// Blobs whose median peak is at least this many times the low group's make two groups.
constexpr double kContrastGroupRatio = 4;
// Compression artefacts lie within this many pixels of an object (two 8x8 blocks).
constexpr double kArtefactRadius = 16;
// The faint group is artefacts when this many times more of it lies that
// close than chance would put there.
constexpr double kArtefactNearRatio = 1.5;

// The automatic threshold from the frames sampled for the background
// (>= 2 frames).
AutomaticThreshold EstimateAutomaticThreshold(const std::vector<cv::Mat>& frames,
                                              const cv::Mat& background,
                                              const DetectionOptions& options);

// The brightness level of an image: the median of a grid of its pixels
// (every 4th pixel of every 4th row), interpolated within its grey level so
// that sub-grey changes show. Objects are a minority and barely move it.
double FrameLevel(const cv::Mat& image);

// A level change smaller than this (grey levels) is left alone, so steady
// light gives the very same blobs as without the normalization.
constexpr double kLevelTolerance = 0.5;

// Scales each frame whose level differs from the frames' median level by
// kLevelTolerance or more to that median (flicker, lighting changes), in
// place. Returns the largest relative level change found, 0 when steady.
double NormalizeFrameLevels(std::vector<cv::Mat>* frames);

// One horizontal run of foreground pixels, x0..x1 inclusive, in row y.
struct ForegroundRun {
  int y = 0;
  int x0 = 0;
  int x1 = 0;
};

// Reusable per-thread buffers, so detecting a frame allocates nothing after
// the first frames of a given size.
struct DetectionWorkspace {
  cv::Mat scaled_background;        // the background at the frame's level (flicker)
  cv::Mat difference;               // polarity-signed foreground difference, saturated at 0
  cv::Mat mask;                     // difference > threshold, 0 or 255
  cv::Mat opening_kernel;           // structuring element of the opening
  std::vector<ForegroundRun> runs;  // foreground runs in raster order
  std::vector<int> parents;         // union-find forest over runs
  std::vector<double> sums;         // per root run: area, weight, weight x, weight y
};

// 8-connected components of the runs of `mask` (non-zero = foreground), like
// cv::connectedComponents but touching only foreground pixels after one scan
// of the mask. Fills workspace->runs and ->parents; afterwards the root of
// run i is FindRoot(parents, i) and each component's root is its first run
// in raster order.
void LabelForegroundRuns(const cv::Mat& mask, DetectionWorkspace* workspace);
int FindRoot(std::vector<int>& parents, int run);

// Finds the blobs of one frame against a fixed background. Thread-safe for
// concurrent Detect calls, each with its own workspace.
class BlobDetector {
 public:
  // `threshold` in grey levels; `background` has the frames' size and depth.
  BlobDetector(const DetectionOptions& options, cv::Mat background, double threshold);

  // 8-connected blobs in raster order of their first pixel, with area
  // (pixels), intensity = mean difference / FullScale, and the centroid
  // weighted by the difference. A frame brighter or darker than the
  // background as a whole (flicker) is compared with the background scaled
  // to its FrameLevel.
  std::vector<Detection> Detect(const cv::Mat& frame, DetectionWorkspace* workspace) const;

  double threshold() const { return threshold_; }
  const cv::Mat& background() const { return background_; }

 private:
  DetectionOptions options_;
  cv::Mat background_;
  double background_level_;  // FrameLevel of the background
  double threshold_;
};

// Marks detections with area >= factor x typical area as merged. typical_area
// <= 0 uses the median area over the whole sequence. Returns the typical area
// used (0 when there are no detections).
double MarkMergedDetections(DetectionSequence* detections, double factor, double typical_area);

}  // namespace swarmtrack
