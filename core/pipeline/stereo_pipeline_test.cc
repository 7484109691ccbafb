#include "core/pipeline/stereo_pipeline.h"

#include "core/base/error.h"
#include "core/simulation/renderer.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

SimulationOptions ScenarioOptions() {
  SimulationOptions options;
  options.num_objects = 12;
  options.frames = 20;
  options.seed = 8;
  return options;
}

const SimulationResult& Scenario() {
  static const SimulationResult result = Simulate(ScenarioOptions());
  return result;
}

StereoSource RenderedImages() {
  const SimulationOptions options = ScenarioOptions();
  std::vector<cv::Mat> left, right;
  for (int f = 0; f < options.frames; ++f) {
    left.push_back(RenderSimulationFrame(Scenario(), options, f, View::kLeft));
    right.push_back(RenderSimulationFrame(Scenario(), options, f, View::kRight));
  }
  return StereoSource(std::make_unique<MemoryFrameSource>("left", left),
                      std::make_unique<MemoryFrameSource>("right", right));
}

// The scenario's rig and detections, no images.
PipelineInput SimulatedDetections() {
  PipelineInput input;
  input.rig = &Scenario().rig;
  input.left = &Scenario().left;
  input.right = &Scenario().right;
  return input;
}

TEST(StereoPipeline, DetectsThenReconstructsAsTheStepsDoAlone) {
  const SimulationResult& s = Scenario();
  StereoSource images = RenderedImages();
  PipelineRequest request;
  request.detect = true;
  request.reconstruct = true;
  PipelineInput input;
  input.rig = &s.rig;
  input.images = &images;
  std::vector<std::string> stages;
  std::vector<Progress> reports;
  PipelineResult result;
  ASSERT_EQ(RunPipeline(request, input, &result,
                        [&](const Progress& p) {
                          if (stages.empty() || stages.back() != p.stage) stages.push_back(p.stage);
                          reports.push_back(p);
                        }),
            RunStatus::kSuccess);
  // What the status bar shows: each stage once, its count rising to its one
  // total (both cameras' background samples are one stage), and the
  // reconstruction announced at frame 0, before its read-ahead.
  EXPECT_EQ(stages, (std::vector<std::string>{"background", "detect", "reconstruct"}));
  for (size_t i = 1; i < reports.size(); ++i) {
    if (reports[i].stage != reports[i - 1].stage) continue;
    EXPECT_GE(reports[i].done, reports[i - 1].done) << reports[i].stage << " report " << i;
    EXPECT_EQ(reports[i].total, reports[i - 1].total) << reports[i].stage << " report " << i;
    EXPECT_LE(reports[i].done, reports[i].total) << reports[i].stage << " report " << i;
  }
  const auto first_reconstruct = std::find_if(
      reports.begin(), reports.end(), [](const Progress& p) { return p.stage == "reconstruct"; });
  ASSERT_NE(first_reconstruct, reports.end());
  EXPECT_EQ(first_reconstruct->done, 0);
  EXPECT_EQ(reports.back().done, reports.back().total);
  ASSERT_TRUE(result.detected);
  ASSERT_TRUE(result.reconstructed);
  EXPECT_EQ(result.left.frames.size(), 20u);
  EXPECT_GE(result.tracks.size(), 10u);
  ASSERT_FALSE(stages.empty());
  EXPECT_EQ(stages.back(), "reconstruct");
  EXPECT_NE(std::find(stages.begin(), stages.end(), "detect"), stages.end());

  // The same as detecting, then reconstructing those detections alone.
  StereoSource again = RenderedImages();
  PipelineResult detected;
  ASSERT_EQ(DetectStereo(again, request.detection, &detected), RunStatus::kSuccess);
  TrackSet tracks;
  ASSERT_EQ(
      ReconstructDetections(s.rig, detected.left, detected.right, request.reconstruction, &tracks),
      RunStatus::kSuccess);
  EXPECT_EQ(result.tracks, tracks);
}

TEST(StereoPipeline, RangeRerunKeepsVerifiedTracksAndTracksOutsideTheRange) {
  PipelineRequest request;
  request.reconstruct = true;
  PipelineInput input = SimulatedDetections();
  PipelineResult first;
  ASSERT_EQ(RunPipeline(request, input, &first), RunStatus::kSuccess);
  EXPECT_FALSE(first.detected);
  ASSERT_FALSE(first.tracks.empty());

  TrackSet edited = first.tracks;
  Track verified = edited.tracks().front();
  for (TrackPoint& point : verified.points) point.flags |= kFlagVerified;
  edited.Remove(verified.id);
  edited.Add(verified);
  input.tracks = &edited;
  request.range.first = 5;
  request.range.last = 14;
  PipelineResult rerun;
  ASSERT_EQ(RunPipeline(request, input, &rerun), RunStatus::kSuccess);
  ASSERT_NE(rerun.tracks.Find(verified.id), nullptr);
  EXPECT_EQ(*rerun.tracks.Find(verified.id), verified);
  EXPECT_GT(rerun.excluded_detections, 0);
}

TEST(StereoPipeline, RefusesMissingInputAndInvalidOptions) {
  const SimulationResult& s = Scenario();
  PipelineResult result;
  PipelineInput input;
  input.left = &s.left;
  input.right = &s.right;
  PipelineRequest nothing;
  EXPECT_FALSE(nothing.Validate().empty());
  EXPECT_THROW(RunPipeline(nothing, input, &result), Error);

  PipelineRequest reconstruct;
  reconstruct.reconstruct = true;
  try {
    RunPipeline(reconstruct, input, &result);  // no rig
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(error.what()).find("calibration"), std::string::npos) << error.what();
  }
  PipelineRequest detect;
  detect.detect = true;
  EXPECT_THROW(RunPipeline(detect, input, &result), Error);  // no images
  // A weak rig cannot run a 3D kinetic model.
  StereoRig weak = s.rig;
  weak.weak = true;
  input.rig = &weak;
  try {
    RunPipeline(reconstruct, input, &result);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("weak calibration"), std::string::npos)
        << error.what();
  }
  reconstruct.reconstruction.joint.num_configurations = 0;
  input.rig = &s.rig;
  EXPECT_THROW(RunPipeline(reconstruct, input, &result), Error);
}

// The streamed, checked run: the tracks of ReconstructStream, and the
// warnings of the checks on the whole recording and those tracks.
TEST(StereoPipeline, ReconstructAndCheckStreamsTheTracksThroughTheChecks) {
  const SimulationResult& s = Scenario();
  for (ReconstructionMethod method : {ReconstructionMethod::kJoint, ReconstructionMethod::kTrs}) {
    ReconstructionRunOptions options;
    options.method = method;
    options.checks.expected_objects = 3;  // fewer than the 12 seen: a warning per camera
    DetectionSequenceSource plain_source(s.left, s.right);
    TrackSet plain;
    ASSERT_EQ(ReconstructStream(s.rig, &plain_source, options,
                                [&plain](Track&& track) { plain.Add(std::move(track)); }),
              RunStatus::kSuccess);
    DetectionSequenceSource source(s.left, s.right);
    TrackSet checked;
    const CheckedReconstruction run = ReconstructAndCheck(
        s.rig, &source, options, [&checked](Track&& track) { checked.Add(std::move(track)); });
    ASSERT_EQ(run.status, RunStatus::kSuccess);
    EXPECT_EQ(checked, plain) << ReconstructionMethodName(method);
    EXPECT_EQ(run.stats.frames, 20);
    EXPECT_EQ(run.stats.tracks, static_cast<int64_t>(plain.size()));
    const std::vector<RunWarning> expected = CheckReconstruction(
        s.left, s.right, plain, s.rig, options.joint.epipolar_threshold_px, options.checks);
    ASSERT_FALSE(expected.empty());
    ASSERT_EQ(run.warnings.size(), expected.size()) << ReconstructionMethodName(method);
    for (size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(run.warnings[k].check, expected[k].check);
      EXPECT_EQ(run.warnings[k].message, expected[k].message);
    }
  }
  ReconstructionRunOptions options;
  StopToken stop;
  stop.RequestStop();
  DetectionSequenceSource source(s.left, s.right);
  const CheckedReconstruction stopped = ReconstructAndCheck(
      s.rig, &source, options, [](Track&&) {}, {}, stop);
  EXPECT_EQ(stopped.status, RunStatus::kCancelled);
  EXPECT_TRUE(stopped.warnings.empty());
}

TEST(StereoPipeline, StopReturnsCancelled) {
  PipelineRequest request;
  request.reconstruct = true;
  PipelineInput input = SimulatedDetections();
  StopToken stop;
  stop.RequestStop();
  PipelineResult result;
  EXPECT_EQ(RunPipeline(request, input, &result, {}, stop), RunStatus::kCancelled);
  EXPECT_FALSE(result.reconstructed);
}

}  // namespace
}  // namespace swarmtrack
