#include "core/pipeline/reconstruction_run.h"

#include "core/base/error.h"
#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace swarmtrack {
namespace {

const SimulationResult& Scenario() {
  static const SimulationResult result = [] {
    SimulationOptions options;
    options.num_objects = 10;
    options.frames = 25;
    options.speed = 0.02;
    options.seed = 5;
    return Simulate(options);
  }();
  return result;
}

TEST(ReconstructionMethod, NamesRoundTrip) {
  for (const char* name : {"joint", "rt", "tr", "trs"}) {
    const std::optional<ReconstructionMethod> method = ParseReconstructionMethod(name);
    ASSERT_TRUE(method.has_value()) << name;
    EXPECT_EQ(std::string(ReconstructionMethodName(*method)), name);
  }
  EXPECT_FALSE(ParseReconstructionMethod("goa").has_value());
}

TEST(ReconstructionMethod, JointReportsEveryFrame) {
  const SimulationResult& s = Scenario();
  std::vector<Progress> reports;
  TrackSet tracks;
  const RunStatus status =
      ReconstructDetections(s.rig, s.left, s.right, ReconstructionRunOptions(), &tracks,
                            [&](const Progress& p) { reports.push_back(p); });
  ASSERT_EQ(status, RunStatus::kSuccess);
  EXPECT_GE(tracks.size(), 8u);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage, "reconstruct");
  EXPECT_EQ(reports.back().done, 25);
  EXPECT_EQ(reports.back().total, 25);
}

TEST(ReconstructionMethod, BaselinesRun) {
  const SimulationResult& s = Scenario();
  for (ReconstructionMethod method :
       {ReconstructionMethod::kRt, ReconstructionMethod::kTr, ReconstructionMethod::kTrs}) {
    ReconstructionRunOptions options;
    options.method = method;
    TrackSet tracks;
    EXPECT_EQ(ReconstructDetections(s.rig, s.left, s.right, options, &tracks), RunStatus::kSuccess);
    EXPECT_FALSE(tracks.empty()) << ReconstructionMethodName(method);
  }
}

// The streamed run gives the tracks of the in-memory one, for every method,
// and the figures of the run.
TEST(ReconstructionMethod, StreamGivesTheSameTracksAsInMemory) {
  const SimulationResult& s = Scenario();
  for (ReconstructionMethod method : {ReconstructionMethod::kJoint, ReconstructionMethod::kRt,
                                      ReconstructionMethod::kTr, ReconstructionMethod::kTrs}) {
    ReconstructionRunOptions options;
    options.method = method;
    TrackSet in_memory;
    ASSERT_EQ(ReconstructDetections(s.rig, s.left, s.right, options, &in_memory),
              RunStatus::kSuccess);
    DetectionSequenceSource source(s.left, s.right);
    TrackSet streamed;
    TrackId last = -1;
    bool increasing = true;
    ReconstructionStats stats;
    ASSERT_EQ(ReconstructStream(s.rig, &source, options,
                                [&](Track&& track) {
                                  increasing = increasing && track.id > last;
                                  last = track.id;
                                  streamed.Add(std::move(track));
                                },
                                &stats),
              RunStatus::kSuccess);
    EXPECT_EQ(streamed, in_memory) << ReconstructionMethodName(method);
    EXPECT_TRUE(increasing) << ReconstructionMethodName(method);
    EXPECT_EQ(stats.frames, 25) << ReconstructionMethodName(method);
    EXPECT_EQ(stats.tracks, static_cast<int64_t>(in_memory.size()))
        << ReconstructionMethodName(method);
    EXPECT_EQ(stats.blobs, s.left.TotalCount() + s.right.TotalCount());
  }
}

TEST(ReconstructionMethod, StreamStopsAndRefusesWhatIsInvalid) {
  const SimulationResult& s = Scenario();
  StopToken stop;
  stop.RequestStop();
  int sunk = 0;
  for (ReconstructionMethod method : {ReconstructionMethod::kJoint, ReconstructionMethod::kTrs}) {
    ReconstructionRunOptions options;
    options.method = method;
    DetectionSequenceSource source(s.left, s.right);
    EXPECT_EQ(ReconstructStream(s.rig, &source, options, [&](Track&&) { ++sunk; }, nullptr, {},
                                stop),
              RunStatus::kCancelled);
  }
  EXPECT_EQ(sunk, 0);
  ReconstructionRunOptions options;
  options.joint.num_configurations = 0;
  DetectionSequenceSource source(s.left, s.right);
  EXPECT_THROW(ReconstructStream(s.rig, &source, options, [](Track&&) {}), Error);
}

TEST(ReconstructionMethod, StopKeepsTheTracksAndReturnsCancelled) {
  const SimulationResult& s = Scenario();
  TrackSet tracks;
  tracks.Add(Track{42, "before", {}});
  const TrackSet before = tracks;
  StopToken stop;
  stop.RequestStop();
  for (ReconstructionMethod method : {ReconstructionMethod::kJoint, ReconstructionMethod::kRt}) {
    ReconstructionRunOptions options;
    options.method = method;
    EXPECT_EQ(ReconstructDetections(s.rig, s.left, s.right, options, &tracks, {}, stop),
              RunStatus::kCancelled);
    EXPECT_EQ(tracks, before);
  }
}

TEST(ReconstructionMethod, InvalidOptionsAndWeakRigsAreRefused) {
  const SimulationResult& s = Scenario();
  ReconstructionRunOptions options;
  options.joint.num_configurations = 0;
  EXPECT_FALSE(ValidateReconstructionRun(options, s.rig).empty());
  TrackSet tracks;
  EXPECT_THROW(ReconstructDetections(s.rig, s.left, s.right, options, &tracks), Error);

  StereoRig weak = s.rig;
  weak.weak = true;
  options = ReconstructionRunOptions();
  const std::vector<std::string> problems = ValidateReconstructionRun(options, weak);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("imnn"), std::string::npos);
  options.joint.kinetic_model = KineticModel::kImageSmoothMotion;
  EXPECT_TRUE(ValidateReconstructionRun(options, weak).empty());
  options.method = ReconstructionMethod::kTrs;
  EXPECT_EQ(ValidateReconstructionRun(options, weak).size(), 1u);
}

TEST(ReconstructionMethod, StatsPrintOneKeyValueLineEach) {
  ReconstructionStats stats;
  stats.frames = 4;
  stats.seconds = 2.0;
  stats.cpu_seconds = 1.0;
  stats.max_frame_seconds = 0.75;
  stats.pairings = 30;
  stats.blobs = 20;
  stats.num_slots = 12;
  stats.kinetic_threshold = 0.05;
  stats.peak_open_points = 1234567;  // integers print in full, never as 1.23457e+06
  EXPECT_EQ(FormatReconstructionStats(stats, 71.5),
            "frames 4\n"
            "seconds 2\n"
            "frames_per_second 2\n"
            "cpu_seconds 1\n"
            "frames_per_cpu_second 4\n"
            "ms_per_frame 500\n"
            "max_ms_per_frame 750\n"
            "pairings_per_frame 7.5\n"
            "pairings_per_blob 3\n"
            "slots 12\n"
            "kinetic_threshold 0.05\n"
            "peak_live_nodes 0\n"
            "forced_commits 0\n"
            "peak_open_track_points 1234567\n"
            "refine_moves 0\n"
            "bridges 0\n"
            "interpolated_points 0\n"
            "peak_memory_mib 71.5\n");
  // An empty run divides by nothing.
  const std::string empty = FormatReconstructionStats(ReconstructionStats(), 0.0);
  EXPECT_NE(empty.find("\nms_per_frame 0\n"), std::string::npos) << empty;
  EXPECT_NE(empty.find("\npairings_per_blob 0\n"), std::string::npos) << empty;
}

}  // namespace
}  // namespace swarmtrack
