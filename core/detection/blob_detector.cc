#include "core/detection/blob_detector.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <opencv2/imgproc.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

namespace swarmtrack {
namespace {

bool IsFiniteAndPositive(double value) { return std::isfinite(value) && value > 0; }

template <typename Pixel>
void MedianOfFrames(const std::vector<cv::Mat>& frames, cv::Mat* median) {
  const int rows = frames.front().rows;
  const int cols = frames.front().cols;
  const size_t count = frames.size();
  tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& range) {
    std::vector<Pixel> values(count);
    std::vector<const Pixel*> inputs(count);
    for (int y = range.begin(); y != range.end(); ++y) {
      for (size_t k = 0; k < count; ++k) inputs[k] = frames[k].ptr<Pixel>(y);
      Pixel* out = median->ptr<Pixel>(y);
      for (int x = 0; x < cols; ++x) {
        for (size_t k = 0; k < count; ++k) values[k] = inputs[k][x];
        auto middle = values.begin() + count / 2;
        std::nth_element(values.begin(), middle, values.end());
        out[x] = *middle;
      }
    }
  });
}

template <typename Pixel>
void AccumulateAbsoluteDifferences(const cv::Mat& frame, const cv::Mat& background,
                                   std::vector<int64_t>* histogram) {
  // Every second pixel of every second row is plenty for a noise estimate.
  // Clipped pixels (0 or full scale) carry no noise and would bias it low.
  constexpr Pixel kMax = std::numeric_limits<Pixel>::max();
  for (int y = 0; y < frame.rows; y += 2) {
    const Pixel* a = frame.ptr<Pixel>(y);
    const Pixel* b = background.ptr<Pixel>(y);
    for (int x = 0; x < frame.cols; x += 2) {
      if (a[x] == 0 || a[x] == kMax || b[x] == 0 || b[x] == kMax) continue;
      const int difference = static_cast<int>(a[x]) - static_cast<int>(b[x]);
      ++(*histogram)[difference < 0 ? -difference : difference];
    }
  }
}

// Sums area and difference-weighted moments per component, then emits the
// components that pass the area limits in raster order of their first pixel.
template <typename Pixel>
void CollectBlobs(const cv::Mat& difference, const DetectionOptions& options, double full_scale,
                  DetectionWorkspace* workspace, std::vector<Detection>* detections) {
  const std::vector<ForegroundRun>& runs = workspace->runs;
  std::vector<int>& parents = workspace->parents;
  std::vector<double>& sums = workspace->sums;
  const size_t run_count = runs.size();
  sums.assign(4 * run_count, 0.0);
  for (size_t i = 0; i < run_count; ++i) {
    const ForegroundRun& run = runs[i];
    const Pixel* row = difference.ptr<Pixel>(run.y);
    double weight = 0;
    double weighted_x = 0;
    for (int x = run.x0; x <= run.x1; ++x) {
      weight += row[x];
      weighted_x += static_cast<double>(row[x]) * x;
    }
    double* sum = &sums[4 * static_cast<size_t>(FindRoot(parents, static_cast<int>(i)))];
    sum[0] += run.x1 - run.x0 + 1;
    sum[1] += weight;
    sum[2] += weighted_x;
    sum[3] += weight * run.y;
  }
  for (size_t i = 0; i < run_count; ++i) {
    if (parents[i] != static_cast<int>(i)) continue;  // not a root
    const double* sum = &sums[4 * i];
    const double area = sum[0];
    if (area < options.min_area || area > options.max_area) continue;
    // Every foreground pixel exceeds the threshold (>= 1), so the weight is > 0.
    Detection detection;
    detection.x = sum[2] / sum[1];
    detection.y = sum[3] / sum[1];
    detection.area = area;
    detection.intensity = std::min(1.0, sum[1] / area / full_scale);
    detections->push_back(detection);
  }
}

// Per component of the labelled runs: area, largest difference and mean position.
template <typename Pixel>
void CollectPeaks(const cv::Mat& difference, int frame, int min_area, DetectionWorkspace* workspace,
                  std::vector<BlobPeak>* peaks) {
  const std::vector<ForegroundRun>& runs = workspace->runs;
  std::vector<double>& sums = workspace->sums;
  sums.assign(4 * runs.size(), 0.0);
  for (size_t i = 0; i < runs.size(); ++i) {
    const ForegroundRun& run = runs[i];
    const Pixel* row = difference.ptr<Pixel>(run.y);
    double* sum = &sums[4 * static_cast<size_t>(workspace->parents[i])];
    const int length = run.x1 - run.x0 + 1;
    sum[0] += length;
    for (int x = run.x0; x <= run.x1; ++x) sum[1] = std::max<double>(sum[1], row[x]);
    sum[2] += 0.5 * (run.x0 + run.x1) * length;
    sum[3] += static_cast<double>(run.y) * length;
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    const double* sum = &sums[4 * i];
    if (workspace->parents[i] == static_cast<int>(i) && sum[0] >= min_area) {
      peaks->push_back({frame, sum[2] / sum[0], sum[3] / sum[0], sum[1]});
    }
  }
}

// Median of a grid of pixels, interpolated within the median's grey level
// (value v covers [v - 0.5, v + 0.5)). 8-bit images count into a histogram,
// which costs a few microseconds per frame; 16-bit ones sort.
template <typename Pixel>
double GridMedian(const cv::Mat& image) {
  constexpr int kStep = 4;
  std::vector<Pixel> samples;
  std::array<int, 256> histogram{};
  for (int y = kStep / 2 % image.rows; y < image.rows; y += kStep) {
    const Pixel* row = image.ptr<Pixel>(y);
    for (int x = kStep / 2 % image.cols; x < image.cols; x += kStep) {
      if constexpr (sizeof(Pixel) == 1) {
        ++histogram[row[x]];
      } else {
        samples.push_back(row[x]);
      }
    }
  }
  size_t count = 0;
  size_t below = 0;
  size_t equal = 0;
  double median = 0;
  if constexpr (sizeof(Pixel) == 1) {
    for (int value : histogram) count += value;
    size_t value = 0;
    while (below + histogram[value] <= count / 2) below += histogram[value++];
    median = static_cast<double>(value);
    equal = histogram[value];
  } else {
    count = samples.size();
    std::nth_element(samples.begin(), samples.begin() + count / 2, samples.end());
    const Pixel middle = samples[count / 2];
    for (Pixel value : samples) {
      below += value < middle;
      equal += value == middle;
    }
    median = middle;
  }
  return median - 0.5 + (count / 2.0 - below) / equal;
}

std::string Grey(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), value < 10 ? "%.2f" : "%.0f", value);
  return text;
}

}  // namespace

const char* PolarityName(Polarity polarity) {
  switch (polarity) {
    case Polarity::kDarkOnBright:
      return "dark";
    case Polarity::kBrightOnDark:
      return "bright";
  }
  return "unknown";
}

const char* ThresholdModeName(ThresholdMode mode) {
  switch (mode) {
    case ThresholdMode::kAutomatic:
      return "auto";
    case ThresholdMode::kAbsolute:
      return "absolute";
  }
  return "unknown";
}

const char* BadFramePolicyName(BadFramePolicy policy) {
  switch (policy) {
    case BadFramePolicy::kFail:
      return "fail";
    case BadFramePolicy::kSkip:
      return "skip";
  }
  return "unknown";
}

bool IsUnreadableFrameError(const Error& error) {
  return error.code() == ErrorCode::kParse || error.code() == ErrorCode::kValidation;
}

std::vector<std::string> DetectionOptions::Validate() const {
  std::vector<std::string> problems;
  if (background_frames < 1 || background_frames > 1000) {
    problems.push_back("background frames must be in 1..1000, got " +
                       std::to_string(background_frames));
  }
  if (threshold_mode == ThresholdMode::kAbsolute &&
      !(IsFiniteAndPositive(threshold) && threshold < 65535)) {
    problems.push_back("the absolute threshold must be in (0, 65535) grey levels, got " +
                       FormatDouble(threshold));
  }
  if (threshold_mode == ThresholdMode::kAutomatic && !IsFiniteAndPositive(noise_factor)) {
    problems.push_back("the noise factor must be > 0, got " + FormatDouble(noise_factor));
  }
  if (opening_radius < 0 || opening_radius > 10) {
    problems.push_back("the opening radius must be in 0..10 pixels, got " +
                       std::to_string(opening_radius));
  }
  if (min_area < 1)
    problems.push_back("the minimum area must be >= 1 pixel, got " + std::to_string(min_area));
  if (max_area < min_area) {
    problems.push_back("the maximum area (" + std::to_string(max_area) +
                       ") must be >= the minimum area (" + std::to_string(min_area) + ")");
  }
  if (!(std::isfinite(merged_area_factor) && merged_area_factor > 1)) {
    problems.push_back("the merged area factor must be > 1, got " +
                       FormatDouble(merged_area_factor));
  }
  if (!(std::isfinite(typical_area) && typical_area >= 0)) {
    problems.push_back("the typical area must be >= 0 (0 = automatic), got " +
                       FormatDouble(typical_area));
  }
  if (first_frame < 0) {
    problems.push_back("the first frame must be >= 0, got " + std::to_string(first_frame));
  }
  if (last_frame < -1 || (last_frame >= 0 && last_frame < first_frame)) {
    problems.push_back("the last frame must be -1 (the end) or >= the first frame (" +
                       std::to_string(first_frame) + "), got " + std::to_string(last_frame));
  }
  return problems;
}

std::vector<cv::Mat> SampleFrames(FrameSource& source, int sample_count, const StopToken& stop,
                                  const ProgressCallback& progress,
                                  std::vector<SkippedFrame>* skipped) {
  ST_CHECK(sample_count >= 1, "sampling needs at least one frame");
  const int frame_count = source.FrameCount();
  const int count = std::min(sample_count, frame_count);
  std::vector<cv::Mat> frames;
  frames.reserve(count);
  for (int k = 0; k < count; ++k) {
    if (stop.StopRequested()) break;
    const int index = count == 1 ? frame_count / 2
                                 : static_cast<int>(std::lround(static_cast<double>(k) *
                                                                (frame_count - 1) / (count - 1)));
    try {
      frames.push_back(source.Frame(index));
    } catch (const Error& error) {
      if (!skipped || !IsUnreadableFrameError(error)) throw;
      skipped->push_back({source.path(), index, error.what()});
    }
    if (progress) progress({"background", k + 1, count, source.path()});
  }
  return frames;
}

cv::Mat MedianBackground(const std::vector<cv::Mat>& frames) {
  ST_CHECK(!frames.empty(), "the median needs at least one frame");
  for (const cv::Mat& frame : frames) {
    ST_CHECK(frame.size() == frames.front().size() && frame.type() == frames.front().type() &&
                 frame.channels() == 1,
             "median frames must share size and type");
  }
  cv::Mat median(frames.front().size(), frames.front().type());
  if (median.depth() == CV_8U) {
    MedianOfFrames<uint8_t>(frames, &median);
  } else {
    ST_CHECK(median.depth() == CV_16U, "frames must be 8- or 16-bit");
    MedianOfFrames<uint16_t>(frames, &median);
  }
  return median;
}

double EstimateNoiseSigma(const std::vector<cv::Mat>& frames) {
  ST_CHECK(frames.size() >= 2, "the noise estimate needs two frames");
  std::vector<int64_t> histogram(static_cast<size_t>(FullScale(frames.front().depth())) + 1, 0);
  for (size_t k = 1; k < frames.size(); ++k) {
    const cv::Mat& frame = frames[k];
    const cv::Mat& previous = frames[k - 1];
    ST_CHECK(frame.size() == previous.size() && frame.type() == previous.type(),
             "noise frames must share size and type");
    if (frame.depth() == CV_8U) {
      AccumulateAbsoluteDifferences<uint8_t>(frame, previous, &histogram);
    } else {
      AccumulateAbsoluteDifferences<uint16_t>(frame, previous, &histogram);
    }
  }
  int64_t total = 0;
  for (int64_t count : histogram) total += count;
  if (total == 0) return 0;  // every pixel clipped: no noise to measure
  const double half = total / 2.0;
  double cumulative = 0;
  double median = 0;
  for (size_t value = 0; value < histogram.size(); ++value) {
    if (histogram[value] == 0) continue;
    if (cumulative + histogram[value] >= half) {
      // |d| = 0 covers [0, 0.5); |d| = v covers [v - 0.5, v + 0.5).
      const double lower = value == 0 ? 0.0 : value - 0.5;
      const double width = value == 0 ? 0.5 : 1.0;
      median = lower + (half - cumulative) / histogram[value] * width;
      break;
    }
    cumulative += histogram[value];
  }
  return 1.4826 * median / std::sqrt(2.0);
}

double FullScale(int depth) { return depth == CV_16U ? 65535.0 : 255.0; }

double FrameLevel(const cv::Mat& image) {
  ST_CHECK(!image.empty() && image.channels() == 1, "the level needs a gray image");
  if (image.depth() == CV_8U) return GridMedian<uint8_t>(image);
  ST_CHECK(image.depth() == CV_16U, "frames must be 8- or 16-bit");
  return GridMedian<uint16_t>(image);
}

double NormalizeFrameLevels(std::vector<cv::Mat>* frames) {
  if (frames->empty()) return 0;
  std::vector<double> levels;
  for (const cv::Mat& frame : *frames) levels.push_back(FrameLevel(frame));
  std::vector<double> sorted = levels;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double reference = sorted[sorted.size() / 2];
  if (reference < 1) return 0;  // a black ground has no level to follow
  double largest = 0;
  for (size_t k = 0; k < frames->size(); ++k) {
    if (std::abs(levels[k] - reference) < kLevelTolerance || levels[k] < 1) continue;
    largest = std::max(largest, std::abs(levels[k] / reference - 1));
    cv::Mat scaled;
    (*frames)[k].convertTo(scaled, (*frames)[k].type(), reference / levels[k]);
    (*frames)[k] = scaled;
  }
  return largest;
}

std::vector<BlobPeak> BlobPeakContrasts(const std::vector<cv::Mat>& frames,
                                        const cv::Mat& background, Polarity polarity,
                                        double threshold, int min_area) {
  std::vector<BlobPeak> peaks;
  DetectionWorkspace workspace;
  for (size_t k = 0; k < frames.size(); ++k) {
    const cv::Mat& frame = frames[k];
    ST_CHECK(frame.size() == background.size() && frame.type() == background.type(),
             "a frame must match the background's size and type");
    if (polarity == Polarity::kDarkOnBright) {
      cv::subtract(background, frame, workspace.difference);
    } else {
      cv::subtract(frame, background, workspace.difference);
    }
    cv::compare(workspace.difference, std::floor(threshold), workspace.mask, cv::CMP_GT);
    LabelForegroundRuns(workspace.mask, &workspace);
    if (frame.depth() == CV_8U) {
      CollectPeaks<uint8_t>(workspace.difference, static_cast<int>(k), min_area, &workspace,
                            &peaks);
    } else {
      CollectPeaks<uint16_t>(workspace.difference, static_cast<int>(k), min_area, &workspace,
                             &peaks);
    }
  }
  return peaks;
}

AutomaticThreshold EstimateAutomaticThreshold(const std::vector<cv::Mat>& frames,
                                              const cv::Mat& background,
                                              const DetectionOptions& options) {
  AutomaticThreshold result;
  result.noise_sigma = EstimateNoiseSigma(frames);
  result.noise_threshold = std::max(1.0, options.noise_factor * result.noise_sigma);
  result.threshold = result.noise_threshold;
  const std::vector<BlobPeak> blobs = BlobPeakContrasts(frames, background, options.polarity,
                                                        result.noise_threshold, options.min_area);
  std::vector<double> peaks;
  for (const BlobPeak& blob : blobs) peaks.push_back(blob.peak);
  std::sort(peaks.begin(), peaks.end());
  const size_t n = peaks.size();
  result.blob_count = static_cast<int>(n);
  // Otsu's split of the log peak contrasts: contrast is multiplicative.
  size_t split = 0;
  if (n >= 2) {
    std::vector<double> prefix(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + std::log(peaks[i]);
    double best = -1;
    for (size_t i = 1; i < n; ++i) {
      if (peaks[i] == peaks[i - 1]) continue;
      const double low_mean = prefix[i] / i;
      const double high_mean = (prefix[n] - prefix[i]) / (n - i);
      const double score =
          static_cast<double>(i) * (n - i) * (high_mean - low_mean) * (high_mean - low_mean);
      if (score > best) {
        best = score;
        split = i;
      }
    }
  }
  // Two groups: enough low blobs to matter (a handful of noise blobs is not a
  // group) and objects several times deeper than them.
  const size_t kMinGroup = 10;
  if (split > 0 && split >= kMinGroup && split >= n / 100) {
    const double low_median = peaks[split / 2];
    const double high_median = peaks[split + (n - split) / 2];
    if (high_median >= kContrastGroupRatio * low_median) {
      result.faint_count = static_cast<int>(split);
      result.artefact_peak = peaks[static_cast<size_t>(0.99 * (split - 1))];
      result.object_peak = high_median;
      // Artefacts surround objects; faint objects lie anywhere, so only by
      // chance (Poisson coverage by discs of kArtefactRadius) near a deep one.
      const double split_peak = peaks[split];
      const double radius2 = kArtefactRadius * kArtefactRadius;
      const double disc_fraction =
          M_PI * radius2 / (static_cast<double>(background.rows) * background.cols);
      int near = 0;
      double expected = 0;
      for (size_t a = 0, frame_begin = 0; a < blobs.size(); ++a) {
        if (blobs[a].frame != blobs[frame_begin].frame) frame_begin = a;
        if (blobs[a].peak >= split_peak) continue;
        bool is_near = false;
        int deep = 0;
        for (size_t b = frame_begin; b < blobs.size() && blobs[b].frame == blobs[a].frame; ++b) {
          if (blobs[b].peak < split_peak) continue;
          ++deep;
          const double dx = blobs[b].x - blobs[a].x;
          const double dy = blobs[b].y - blobs[a].y;
          is_near = is_near || dx * dx + dy * dy <= radius2;
        }
        near += is_near;
        expected += 1 - std::exp(-deep * disc_fraction);
      }
      result.faint_near = static_cast<double>(near) / split;
      result.faint_near_by_chance = expected / split;
      if (result.faint_near >= kArtefactNearRatio * result.faint_near_by_chance) {
        result.artefact_count = result.faint_count;
        // Halfway, in log contrast, between the artefacts' top and the typical
        // object: H.264 leaves faint ghosts of moving objects above the bulk of
        // its artefacts, which the 99th percentile alone lets through.
        result.threshold =
            std::max(result.noise_threshold,
                     std::min(std::sqrt(result.artefact_peak * high_median), 0.5 * high_median));
      }
    }
  }
  if (n > 0 && result.object_peak == 0) result.object_peak = peaks[n / 2];
  const double frame_count = static_cast<double>(frames.size());
  char counts[64];
  std::snprintf(counts, sizeof(counts), "%.0f of %.0f", result.faint_count / frame_count,
                n / frame_count);
  char near_text[64];
  std::snprintf(near_text, sizeof(near_text), "%.0f %% (%.0f %% by chance)",
                100 * result.faint_near, 100 * result.faint_near_by_chance);
  result.explanation = "noise sigma " + Grey(result.noise_sigma) + " x " +
                       FormatDouble(options.noise_factor) + " = threshold " +
                       Grey(result.noise_threshold) + " grey levels";
  if (result.artefact_count > 0) {
    result.explanation =
        "noise sigma " + Grey(result.noise_sigma) + " x " + FormatDouble(options.noise_factor) +
        " = " + Grey(result.noise_threshold) + " would pass " + counts +
        " blobs per frame as faint as compression artefacts (peak contrast up to " +
        Grey(result.artefact_peak) + ", " + near_text + " of them within " +
        FormatDouble(kArtefactRadius) + " px of objects of " + Grey(result.object_peak) +
        "): threshold raised halfway between them, to " + Grey(result.threshold) + " grey levels";
  } else if (result.faint_count > 0) {
    result.explanation += " (" + std::string(counts) + " blobs per frame are faint, up to " +
                          Grey(result.artefact_peak) + " against " + Grey(result.object_peak) +
                          ", but only " + near_text + " lie within " +
                          FormatDouble(kArtefactRadius) +
                          " px of a deeper one: taken for faint objects, not artefacts)";
  }
  return result;
}

BlobDetector::BlobDetector(const DetectionOptions& options, cv::Mat background, double threshold)
    : options_(options), background_(std::move(background)), threshold_(threshold) {
  ST_CHECK(background_.channels() == 1 &&
               (background_.depth() == CV_8U || background_.depth() == CV_16U),
           "the background must be 8- or 16-bit gray");
  background_level_ = FrameLevel(background_);
  ST_CHECK(std::isfinite(threshold_) && threshold_ > 0, "the threshold must be positive");
}

std::vector<Detection> BlobDetector::Detect(const cv::Mat& frame,
                                            DetectionWorkspace* workspace) const {
  ST_CHECK(frame.size() == background_.size() && frame.type() == background_.type(),
           "a frame must match the background's size and type");
  const cv::Mat* background = &background_;
  if (background_level_ >= 1) {
    const double level = FrameLevel(frame);
    if (std::abs(level - background_level_) >= kLevelTolerance) {
      background_.convertTo(workspace->scaled_background, background_.type(),
                            level / background_level_);
      background = &workspace->scaled_background;
    }
  }
  // Saturating subtraction keeps only the polarity's side of the difference.
  if (options_.polarity == Polarity::kDarkOnBright) {
    cv::subtract(*background, frame, workspace->difference);
  } else {
    cv::subtract(frame, *background, workspace->difference);
  }
  // Differences are integers: d > t exactly when d > floor(t).
  cv::compare(workspace->difference, std::floor(threshold_), workspace->mask, cv::CMP_GT);
  if (options_.opening_radius > 0) {
    const int size = 2 * options_.opening_radius + 1;
    if (workspace->opening_kernel.rows != size) {
      workspace->opening_kernel = cv::getStructuringElement(cv::MORPH_RECT, {size, size});
    }
    cv::morphologyEx(workspace->mask, workspace->mask, cv::MORPH_OPEN, workspace->opening_kernel);
  }
  LabelForegroundRuns(workspace->mask, workspace);
  std::vector<Detection> detections;
  const double full_scale = FullScale(frame.depth());
  if (frame.depth() == CV_8U) {
    CollectBlobs<uint8_t>(workspace->difference, options_, full_scale, workspace, &detections);
  } else {
    CollectBlobs<uint16_t>(workspace->difference, options_, full_scale, workspace, &detections);
  }
  return detections;
}

int FindRoot(std::vector<int>& parents, int run) {
  int root = run;
  while (parents[root] != root) root = parents[root];
  while (parents[run] != root) {  // path compression
    const int next = parents[run];
    parents[run] = root;
    run = next;
  }
  return root;
}

void LabelForegroundRuns(const cv::Mat& mask, DetectionWorkspace* workspace) {
  ST_CHECK(mask.type() == CV_8UC1, "the mask must be 8-bit");
  std::vector<ForegroundRun>& runs = workspace->runs;
  std::vector<int>& parents = workspace->parents;
  runs.clear();
  parents.clear();
  const int cols = mask.cols;
  size_t previous_begin = 0;
  size_t previous_end = 0;
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* row = mask.ptr<uint8_t>(y);
    const size_t row_begin = runs.size();
    int x = 0;
    while (x < cols) {
      // Background dominates: skip it eight pixels at a time.
      while (x + 8 <= cols) {
        uint64_t word;
        std::memcpy(&word, row + x, sizeof(word));
        if (word != 0) break;
        x += 8;
      }
      while (x < cols && row[x] == 0) ++x;
      if (x == cols) break;
      const int start = x;
      while (x < cols && row[x] != 0) ++x;
      runs.push_back({y, start, x - 1});
      parents.push_back(static_cast<int>(runs.size()) - 1);
    }
    // Join with the previous row's runs that touch, diagonals included. The
    // smaller index becomes the root, so a root is its component's first run.
    size_t first_candidate = previous_begin;
    for (size_t i = row_begin; i < runs.size(); ++i) {
      const ForegroundRun& run = runs[i];
      while (first_candidate < previous_end && runs[first_candidate].x1 < run.x0 - 1) {
        ++first_candidate;
      }
      for (size_t j = first_candidate; j < previous_end && runs[j].x0 <= run.x1 + 1; ++j) {
        const int a = FindRoot(parents, static_cast<int>(i));
        const int b = FindRoot(parents, static_cast<int>(j));
        if (a != b) parents[std::max(a, b)] = std::min(a, b);
      }
    }
    previous_begin = row_begin;
    previous_end = runs.size();
  }
  // Flatten, so parents[i] is the root for every run.
  for (size_t i = 0; i < parents.size(); ++i) FindRoot(parents, static_cast<int>(i));
}

double MarkMergedDetections(DetectionSequence* detections, double factor, double typical_area) {
  if (typical_area <= 0) {
    std::vector<double> areas;
    for (const auto& frame : detections->frames) {
      for (const Detection& detection : frame) areas.push_back(detection.area);
    }
    if (areas.empty()) return 0;
    auto middle = areas.begin() + areas.size() / 2;
    std::nth_element(areas.begin(), middle, areas.end());
    typical_area = *middle;
  }
  for (auto& frame : detections->frames) {
    for (Detection& detection : frame) detection.merged = detection.area >= factor * typical_area;
  }
  return typical_area;
}

}  // namespace swarmtrack
