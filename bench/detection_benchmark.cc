// Detection throughput (docs/benchmarks.md, "Detection"). Detection alone runs
// on frames already in memory; decoding is measured by separate benchmarks.
// Target: >= 200 stereo pairs/s of 960x540 frames with 300 blobs, 2 cores.
#include "core/detection/blob_detector.h"
#include "core/detection/detection_controller.h"
#include "core/detection/synthetic_blobs.h"
#include "core/io/video_source.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

constexpr int kDistinctFrames = 16;

// One camera's frames plus a detector set up as the controller would.
struct Camera {
  std::vector<cv::Mat> frames;
  std::unique_ptr<BlobDetector> detector;
};

Camera MakeCamera(cv::Size size, int blobs, uint64_t seed) {
  SyntheticFrameOptions options;
  options.size = size;
  options.blob_count = blobs;
  Camera camera;
  for (const SyntheticFrame& frame : RenderSyntheticSequence(options, kDistinctFrames, seed)) {
    camera.frames.push_back(frame.image);
  }
  const DetectionOptions detection;
  const double threshold = detection.noise_factor * EstimateNoiseSigma(camera.frames);
  camera.detector = std::make_unique<BlobDetector>(detection, MedianBackground(camera.frames),
                                                   std::max(1.0, threshold));
  return camera;
}

const Camera& Left960() {
  static const Camera camera = MakeCamera({960, 540}, 300, 1);
  return camera;
}
const Camera& Right960() {
  static const Camera camera = MakeCamera({960, 540}, 300, 1001);
  return camera;
}
const Camera& Simulator800() {
  static const Camera camera = MakeCamera({800, 800}, 300, 2001);
  return camera;
}

// Detects `count` frames (pairs when right is given) in parallel over frames.
void DetectBatch(const Camera& left, const Camera* right, int count) {
  static tbb::enumerable_thread_specific<std::vector<DetectionWorkspace>> workspaces(
      [] { return std::vector<DetectionWorkspace>(2); });
  tbb::parallel_for(0, count, [&](int k) {
    auto& workspace = workspaces.local();
    const int frame = k % kDistinctFrames;
    benchmark::DoNotOptimize(left.detector->Detect(left.frames[frame], &workspace[0]));
    if (right != nullptr) {
      benchmark::DoNotOptimize(right->detector->Detect(right->frames[frame], &workspace[1]));
    }
  });
}

// Stereo pairs per second, frames in parallel with TBB (all cores).
void BM_DetectStereoPairs960x540(benchmark::State& state) {
  const Camera& left = Left960();
  const Camera& right = Right960();
  constexpr int kBatch = 64;
  for (auto _ : state) DetectBatch(left, &right, kBatch);
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kBatch), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetectStereoPairs960x540)->Unit(benchmark::kMillisecond)->UseRealTime();

// One 960x540 frame on one thread: the per-frame cost.
void BM_DetectOneFrame960x540(benchmark::State& state) {
  const Camera& left = Left960();
  DetectionWorkspace workspace;
  int frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(left.detector->Detect(left.frames[frame], &workspace));
    frame = (frame + 1) % kDistinctFrames;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DetectOneFrame960x540)->Unit(benchmark::kMicrosecond);

// 800x800 simulator-like frames (5 px discs, 200 -> 40 grey levels, noise 2).
void BM_DetectFrames800x800(benchmark::State& state) {
  const Camera& camera = Simulator800();
  constexpr int kBatch = 64;
  for (auto _ : state) DetectBatch(camera, nullptr, kBatch);
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kBatch), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetectFrames800x800)->Unit(benchmark::kMillisecond)->UseRealTime();

// The one-off cost per camera and video: the median of 25 frames.
void BM_MedianBackground25Frames960x540(benchmark::State& state) {
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 25; ++k) frames.push_back(Left960().frames[k % kDistinctFrames]);
  for (auto _ : state) benchmark::DoNotOptimize(MedianBackground(frames));
}
BENCHMARK(BM_MedianBackground25Frames960x540)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole controller on in-memory stereo frames: background, noise, the
// TBB pipeline and merged marking; no decoding.
void BM_ControllerStereo960x540(benchmark::State& state) {
  constexpr int kPairs = 1000;
  std::vector<cv::Mat> left;
  std::vector<cv::Mat> right;
  for (int k = 0; k < kPairs; ++k) {
    left.push_back(Left960().frames[k % kDistinctFrames]);
    right.push_back(Right960().frames[k % kDistinctFrames]);
  }
  for (auto _ : state) {
    StereoSource stereo(std::make_unique<MemoryFrameSource>("left", left),
                        std::make_unique<MemoryFrameSource>("right", right));
    DetectionController controller(DetectionOptions{});
    if (controller.Run(stereo) != RunStatus::kSuccess) state.SkipWithError("run failed");
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kPairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ControllerStereo960x540)->Unit(benchmark::kMillisecond)->UseRealTime();

// End to end from PNG folders on disk: decoding (in parallel, image
// sequences allow it) plus detection, both backgrounds included.
void BM_ControllerStereoPngFolders960x540(benchmark::State& state) {
  constexpr int kPairs = 128;
  const fs::path dir =
      fs::temp_directory_path() / ("swarmtrack_bench_png_" + std::to_string(getpid()));
  for (const char* camera : {"left", "right"}) {
    fs::create_directories(dir / camera);
    const Camera& frames = std::string(camera) == "left" ? Left960() : Right960();
    for (int k = 0; k < kPairs; ++k) {
      cv::imwrite((dir / camera / (std::to_string(k) + ".png")).string(),
                  frames.frames[k % kDistinctFrames]);
    }
  }
  for (auto _ : state) {
    StereoSource stereo(OpenFrameSource((dir / "left").string()),
                        OpenFrameSource((dir / "right").string()));
    DetectionController controller(DetectionOptions{});
    if (controller.Run(stereo) != RunStatus::kSuccess) state.SkipWithError("run failed");
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kPairs), benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}
BENCHMARK(BM_ControllerStereoPngFolders960x540)->Unit(benchmark::kMillisecond)->UseRealTime();

// Decoding alone: one camera's 960x540 PNG frames from memory buffers.
void BM_DecodePng960x540(benchmark::State& state) {
  std::vector<std::vector<uint8_t>> encoded(kDistinctFrames);
  for (int k = 0; k < kDistinctFrames; ++k) cv::imencode(".png", Left960().frames[k], encoded[k]);
  int frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        cv::imdecode(encoded[frame], cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR));
    frame = (frame + 1) % kDistinctFrames;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodePng960x540)->Unit(benchmark::kMillisecond);

// Decoding alone: sequential reads of a 960x540 video through FrameSource
// (FFmpeg decode + gray conversion), one camera.
void DecodeVideo(benchmark::State& state, int fourcc, const char* name) {
  const fs::path path =
      fs::temp_directory_path() / ("swarmtrack_bench_" + std::to_string(getpid()) + "_" + name);
  constexpr int kFrames = 64;
  {
    cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, fourcc, 100, {960, 540}, false);
    if (!writer.isOpened()) {
      state.SkipWithError("cannot write the test video");
      return;
    }
    for (int k = 0; k < kFrames; ++k) writer.write(Left960().frames[k % kDistinctFrames]);
  }
  for (auto _ : state) {
    FrameSourceOptions options;
    options.cache_frames = 0;
    auto source = OpenFrameSource(path.string(), options);
    for (int k = 0; k < source->FrameCount(); ++k) benchmark::DoNotOptimize(source->Frame(k));
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  fs::remove(path);
}
void BM_DecodeFfv1Video960x540(benchmark::State& state) {
  DecodeVideo(state, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), "ffv1.avi");
}
void BM_DecodeMjpgVideo960x540(benchmark::State& state) {
  DecodeVideo(state, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), "mjpg.avi");
}
BENCHMARK(BM_DecodeFfv1Video960x540)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeMjpgVideo960x540)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
