#include "core/detection/detection_controller.h"

#include "core/io/csv.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace swarmtrack {
namespace {

// One frame (or stereo pair) travelling through the pipeline.
struct PipelineItem {
  int frame = 0;
  std::vector<cv::Mat> images;                     // one per camera
  std::vector<std::vector<Detection>> detections;  // one per camera
  std::vector<char> unreadable;                    // per camera: skipped (kSkip)
  std::vector<SkippedFrame> skipped;               // why, in camera order
};

std::string JoinProblems(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& problem : problems) text += (text.empty() ? "" : "; ") + problem;
  return text;
}

// Says that frames were brought to one brightness level, and by how much.
std::string FlickerNote(const CameraDetectionSummary& summary) {
  if (summary.brightness_change <= 0) return "";
  char text[160];
  std::snprintf(text, sizeof(text),
                "; frame brightness varies by up to %.1f %% (flicker or changing light): each "
                "frame is compared with the background at its own level",
                100 * summary.brightness_change);
  return text;
}

}  // namespace

DetectionController::DetectionController(DetectionOptions options) : options_(std::move(options)) {}

RunStatus DetectionController::Run(StereoSource& source) {
  return RunCameras({&source.left(), &source.right()}, source.FrameCount());
}

RunStatus DetectionController::Run(FrameSource& source) {
  return RunCameras({&source}, source.FrameCount());
}

bool DetectionController::PrepareCamera(FrameSource& source, CameraDetectionSummary* summary,
                                        int camera, int cameras) {
  // One "background" stage over all cameras: done and total count the
  // samples of every camera, so the progress does not restart per camera.
  const ProgressCallback forward = [this, camera, cameras](const Progress& progress) {
    if (!progress_) return;
    Progress all = progress;
    if (all.stage == "background") {
      all.done += camera * progress.total;
      all.total *= cameras;
    }
    progress_(all);
  };
  // Unreadable samples are left out of the background; the detection pass
  // lists each unreadable frame of the range once.
  std::vector<SkippedFrame> unreadable;
  const bool skip = options_.bad_frames == BadFramePolicy::kSkip;
  std::vector<cv::Mat> samples = SampleFrames(source, options_.background_frames, stop_, forward,
                                              skip ? &unreadable : nullptr);
  if (stop_.StopRequested()) return false;
  if (samples.empty()) {
    throw Error(ErrorCode::kParse,
                "none of the " + std::to_string(unreadable.size()) +
                    " frames sampled for the background can be read; the first: " +
                    unreadable.front().reason,
                {source.path(), 0, ""});
  }
  summary->brightness_change = NormalizeFrameLevels(&samples);
  summary->background = MedianBackground(samples);
  if (options_.threshold_mode == ThresholdMode::kAbsolute) {
    summary->threshold = options_.threshold;
    if (samples.size() >= 2) summary->noise_sigma = EstimateNoiseSigma(samples);
    summary->threshold_explanation = "absolute threshold " + FormatDouble(options_.threshold) +
                                     " grey levels" + FlickerNote(*summary);
    return true;
  }
  if (samples.size() < 2) {
    // One background frame gives no noise estimate: look at the sequence's ends.
    if (source.FrameCount() < 2) {
      throw Error(ErrorCode::kInvalidArgument,
                  "the automatic threshold needs at least 2 frames; use an absolute threshold",
                  {source.path(), 0, ""});
    }
    samples = {source.Frame(0), source.Frame(source.FrameCount() - 1)};
    NormalizeFrameLevels(&samples);
  }
  const AutomaticThreshold automatic =
      EstimateAutomaticThreshold(samples, summary->background, options_);
  summary->noise_sigma = automatic.noise_sigma;
  summary->threshold = automatic.threshold;
  summary->threshold_explanation = automatic.explanation + FlickerNote(*summary);
  return true;
}

RunStatus DetectionController::RunCameras(const std::vector<FrameSource*>& sources,
                                          int frame_count) {
  status_ = RunStatus::kFailed;
  error_.reset();
  detections_.assign(sources.size(), DetectionSequence());
  summaries_.assign(sources.size(), CameraDetectionSummary());
  skipped_.clear();
  frames_done_ = 0;
  try {
    const std::vector<std::string> problems = options_.Validate();
    if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, JoinProblems(problems));
    const int first = options_.first_frame;
    const int last = options_.last_frame < 0 ? frame_count - 1 : options_.last_frame;
    if (frame_count <= 0 || first >= frame_count || last >= frame_count) {
      throw Error(ErrorCode::kInvalidArgument,
                  "frame range " + std::to_string(first) + ".." + std::to_string(last) +
                      " is outside the " + std::to_string(frame_count) +
                      " frames of the input (0.." + std::to_string(frame_count - 1) + ")",
                  {sources.front()->path(), 0, ""});
    }

    std::vector<BlobDetector> detectors;
    for (size_t camera = 0; camera < sources.size(); ++camera) {
      if (!PrepareCamera(*sources[camera], &summaries_[camera], static_cast<int>(camera),
                         static_cast<int>(sources.size()))) {
        status_ = RunStatus::kCancelled;
        return status_;
      }
      detectors.emplace_back(options_, summaries_[camera].background, summaries_[camera].threshold);
      detections_[camera].frames.resize(static_cast<size_t>(last) + 1);
    }

    const int total = last - first + 1;
    int next_frame = first;
    tbb::enumerable_thread_specific<std::vector<DetectionWorkspace>> workspaces(
        [&] { return std::vector<DetectionWorkspace>(sources.size()); });
    // The items live in `slots`, not in TBB: parallel_pipeline does not destroy
    // the objects in flight when a stage throws (LeakSanitizer found them), so
    // the stages pass pointers. At most max_items tokens are alive and frames
    // enter in order, so frame f's slot is free again when f is read.
    const size_t max_items = 2 * static_cast<size_t>(tbb::this_task_arena::max_concurrency());
    std::vector<PipelineItem> slots(max_items);
    using Item = PipelineItem*;
    // Reads one camera's frame of the item; under kSkip an unreadable frame
    // is noted in the item instead of failing the run.
    const auto read_frame = [&](PipelineItem* item, size_t camera) {
      try {
        item->images[camera] = sources[camera]->Frame(item->frame);
      } catch (const Error& error) {
        if (options_.bad_frames != BadFramePolicy::kSkip || !IsUnreadableFrameError(error)) throw;
        item->unreadable[camera] = 1;
        item->skipped.push_back({sources[camera]->path(), item->frame, error.what()});
      }
    };
    const auto read = [&](tbb::flow_control& control) -> Item {
      if (next_frame > last || stop_.StopRequested()) {
        control.stop();
        return nullptr;
      }
      Item item = &slots[static_cast<size_t>(next_frame - first) % max_items];
      *item = PipelineItem{};
      item->frame = next_frame++;
      // Stateful decoders (videos) read here, in order; the others decode in
      // parallel in the detect stage.
      item->images.resize(sources.size());
      item->unreadable.assign(sources.size(), 0);
      for (size_t camera = 0; camera < sources.size(); ++camera) {
        if (!sources[camera]->SupportsConcurrentReads()) read_frame(item, camera);
      }
      return item;
    };
    const auto detect = [&](Item item) -> Item {
      std::vector<DetectionWorkspace>& workspace = workspaces.local();
      item->detections.resize(sources.size());
      for (size_t camera = 0; camera < sources.size(); ++camera) {
        if (item->images[camera].empty() && !item->unreadable[camera]) {
          read_frame(item, camera);
        }
        if (item->unreadable[camera]) continue;
        item->detections[camera] =
            detectors[camera].Detect(item->images[camera], &workspace[camera]);
      }
      item->images.clear();  // release the frames early
      return item;
    };
    const auto collect = [&](Item item) {
      for (size_t camera = 0; camera < sources.size(); ++camera) {
        detections_[camera].frames[item->frame] = std::move(item->detections[camera]);
      }
      for (SkippedFrame& skipped : item->skipped) skipped_.push_back(std::move(skipped));
      ++frames_done_;
      if (progress_) progress_({"detect", frames_done_, total, ""});
    };
    tbb::parallel_pipeline(
        max_items, tbb::make_filter<void, Item>(tbb::filter_mode::serial_in_order, read) &
                       tbb::make_filter<Item, Item>(tbb::filter_mode::parallel, detect) &
                       tbb::make_filter<Item, void>(tbb::filter_mode::serial_in_order, collect));

    if (frames_done_ < total) {
      status_ = RunStatus::kCancelled;
      return status_;
    }
    for (size_t camera = 0; camera < sources.size(); ++camera) {
      CameraDetectionSummary& summary = summaries_[camera];
      if (options_.mark_merged) {
        summary.typical_area = MarkMergedDetections(
            &detections_[camera], options_.merged_area_factor, options_.typical_area);
      }
      for (const auto& frame : detections_[camera].frames) {
        summary.detection_count += static_cast<int64_t>(frame.size());
        summary.merged_count +=
            std::count_if(frame.begin(), frame.end(), [](const Detection& d) { return d.merged; });
      }
    }
    status_ = RunStatus::kSuccess;
  } catch (const Error& error) {
    error_ = error;
    status_ = RunStatus::kFailed;
  } catch (const cv::Exception& error) {
    error_ = Error(ErrorCode::kInternal, std::string("OpenCV: ") + error.what());
    status_ = RunStatus::kFailed;
  }
  return status_;
}

}  // namespace swarmtrack
