#include "core/simulation/simulation_folder.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/atomic_file.h"
#include "core/io/detections.h"
#include "core/simulation/renderer.h"
#include "core/tracks/tracks_csv.h"

#include <opencv2/imgcodecs.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace swarmtrack {
namespace {

nlohmann::json CountsJson(const CameraSimulationCounts& counts) {
  return {{"visible", counts.visible},
          {"detections", counts.detections},
          {"merged_detections", counts.merged_detections},
          {"objects_in_merges", counts.objects_in_merges},
          {"missed", counts.missed},
          {"hidden", counts.hidden},
          {"clutter", counts.clutter}};
}

std::string FramePath(const std::filesystem::path& dir, const char* view, int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", frame);
  return (dir / view / name).string();
}

void Report(const ProgressCallback& progress, const char* stage, int64_t done, int64_t total,
            const std::string& message) {
  if (progress) progress({stage, done, total, message});
}

}  // namespace

nlohmann::json ScenarioJson(const SimulationResult& result, const SimulationOptions& options) {
  const RenderOptions& render = options.render_options;
  nlohmann::json json;
  json["format"] = "swarmtrack-scenario";
  json["format_version"] = 1;
  json["software"] = {{"name", "SwarmTrack"}, {"version", SWARMTRACK_VERSION}};
  json["protocol"] = "docs/benchmark-protocol.md";
  json["seed"] = options.seed;
  json["parameters"] = {
      {"num_objects", options.num_objects},
      {"speed", options.speed},
      {"smoothness", options.smoothness},
      {"frames", options.frames},
      {"seed", options.seed},
      {"object_radius", options.object_radius},
      {"noise_px", options.noise_px},
      {"blob_diameter_px", options.blob_diameter_px},
      {"miss_fraction", options.miss_fraction},
      {"clutter_per_frame", options.clutter_per_frame},
      {"hide_rate", options.hide_rate},
      {"hide_min_frames", options.hide_min_frames},
      {"hide_max_frames", options.hide_max_frames},
      {"border_miss_px", options.border_miss_px},
      {"saccade_rate", options.saccade_rate},
      {"saccade_min_deg", options.saccade_min_deg},
      {"saccade_max_deg", options.saccade_max_deg},
      {"saccade_min_frames", options.saccade_min_frames},
      {"saccade_max_frames", options.saccade_max_frames},
      {"saccade_min_speed_ratio", options.saccade_min_speed_ratio},
      {"saccade_max_speed_ratio", options.saccade_max_speed_ratio},
      {"speed_spread", options.speed_spread},
      {"render", options.render},
      {"render_options",
       {{"background_level", render.background_level},
        {"object_level", render.object_level},
        {"noise_sigma", render.noise_sigma},
        {"coverage_samples", render.coverage_samples}}},
  };
  json["random"] = {
      {"engine", "std::mt19937_64"},
      {"uniform", "53-bit (x >> 11) * 2^-53"},
      {"normal", "Marsaglia polar"},
      {"streams",
       "SplitMix64(seed, stream, index): motion, manoeuvres, speeds; noise, miss, clutter, "
       "hide, render per view"},
  };
  json["merging"] =
      "single-linkage clusters of noise-free projected centres closer than blob_diameter_px; "
      "one detection at the cluster mean plus noise; detections sorted by (y, x)";
  using L = SimulationFolderLayout;
  json["files"] = {{"rig", L::kRig},
                   {"left_detections", L::kLeftDetections},
                   {"right_detections", L::kRightDetections},
                   {"truth", L::kTruth}};
  if (options.render) {
    json["files"]["left_frames"] = std::string(L::kLeftFrames) + "/%06d.png";
    json["files"]["right_frames"] = std::string(L::kRightFrames) + "/%06d.png";
  }
  json["counts"] = {{"objects", options.num_objects},
                    {"frames", options.frames},
                    {"truth_tracks", static_cast<int64_t>(result.truth.size())},
                    {"truth_points", result.truth.PointCount()},
                    {"left", CountsJson(result.left_counts)},
                    {"right", CountsJson(result.right_counts)}};
  return json;
}

RunStatus WriteSimulationFolder(const std::string& dir, const SimulationResult& result,
                                const SimulationOptions& options, const ProgressCallback& progress,
                                const StopToken& stop) {
  const std::filesystem::path root(dir);
  std::error_code error;
  std::filesystem::create_directories(root, error);
  if (error || !std::filesystem::is_directory(root)) {
    throw Error(ErrorCode::kIo, "cannot create the output folder: " + error.message(),
                {dir, 0, ""});
  }
  using L = SimulationFolderLayout;
  const int64_t file_count = 5;
  Report(progress, "write", 0, file_count, L::kRig);
  WriteRig((root / L::kRig).string(), result.rig);
  Report(progress, "write", 1, file_count, L::kLeftDetections);
  WriteDetectionsCsv((root / L::kLeftDetections).string(), result.left);
  Report(progress, "write", 2, file_count, L::kRightDetections);
  WriteDetectionsCsv((root / L::kRightDetections).string(), result.right);
  Report(progress, "write", 3, file_count, L::kTruth);
  WriteTracksCsv((root / L::kTruth).string(), result.truth);
  Report(progress, "write", 4, file_count, L::kScenario);
  const std::string scenario = ScenarioJson(result, options).dump(2) + "\n";
  WriteFileAtomically((root / L::kScenario).string(), [&](std::ostream& out) { out << scenario; });
  Report(progress, "write", file_count, file_count, "");
  if (!options.render) return RunStatus::kSuccess;

  for (const char* view : {L::kLeftFrames, L::kRightFrames}) {
    std::filesystem::create_directories(root / view, error);
    if (error) {
      throw Error(ErrorCode::kIo, "cannot create the frame folder: " + error.message(),
                  {(root / view).string(), 0, ""});
    }
  }
  const int frames = static_cast<int>(result.states.size());
  // Batches keep progress and cancellation on the calling thread while the
  // images of one batch render and encode in parallel.
  constexpr int kBatchFrames = 8;
  for (int begin = 0; begin < frames; begin += kBatchFrames) {
    if (stop.StopRequested()) return RunStatus::kCancelled;
    const int end = std::min(frames, begin + kBatchFrames);
    std::atomic<bool> stopped{false};
    tbb::parallel_for(0, 2 * (end - begin), [&](int job) {
      if (stop.StopRequested()) {
        stopped = true;
        return;
      }
      const int frame = begin + job / 2;
      const View view = job % 2 == 0 ? View::kLeft : View::kRight;
      const cv::Mat image = RenderSimulationFrame(result, options, frame, view);
      const std::string path =
          FramePath(root, view == View::kLeft ? L::kLeftFrames : L::kRightFrames, frame);
      bool written = false;
      try {
        written = cv::imwrite(path, image);
      } catch (const cv::Exception& exception) {
        throw Error(ErrorCode::kIo, std::string("cannot write the image: ") + exception.what(),
                    {path, 0, ""});
      }
      if (!written) throw Error(ErrorCode::kIo, "cannot write the image", {path, 0, ""});
    });
    if (stopped) return RunStatus::kCancelled;
    Report(progress, "render", end, frames, "");
  }
  return RunStatus::kSuccess;
}

}  // namespace swarmtrack
