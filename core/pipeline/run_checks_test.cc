#include "core/pipeline/run_checks.h"

#include "core/simulation/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace swarmtrack {
namespace {

constexpr double kGate = 2.0;

SimulationResult SmallSwarm() {
  SimulationOptions options;
  options.num_objects = 30;
  options.frames = 60;
  options.seed = 3;
  return Simulate(options);
}

std::vector<std::string> Checks(const std::vector<RunWarning>& warnings) {
  std::vector<std::string> checks;
  for (const RunWarning& warning : warnings) checks.push_back(warning.check);
  return checks;
}

bool Has(const std::vector<RunWarning>& warnings, const std::string& check) {
  const std::vector<std::string> checks = Checks(warnings);
  return std::find(checks.begin(), checks.end(), check) != checks.end();
}

// Uniform false blobs, `per_frame` in each frame of one camera.
void AddClutter(DetectionSequence* detections, int per_frame, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(0.0, 799.0);
  for (auto& frame : detections->frames) {
    for (int i = 0; i < per_frame; ++i) {
      Detection d;
      d.x = position(rng);
      d.y = position(rng);
      frame.push_back(d);
    }
  }
}

TEST(RunChecks, ACleanRunHasNoWarnings) {
  const SimulationResult sim = SmallSwarm();
  RunCheckOptions options;
  EXPECT_TRUE(CheckDetections(sim.left, sim.right, &sim.rig, kGate, options).empty());
  const auto warnings = CheckReconstruction(sim.left, sim.right, sim.truth, sim.rig, kGate, options);
  EXPECT_TRUE(warnings.empty()) << FormatRunWarnings(warnings);
  options.expected_objects = 30;
  EXPECT_TRUE(CheckReconstruction(sim.left, sim.right, sim.truth, sim.rig, kGate, options).empty());
}

TEST(RunChecks, ManyMoreBlobsThanObjects) {
  SimulationResult sim = SmallSwarm();
  AddClutter(&sim.left, 90, 1);
  AddClutter(&sim.right, 90, 2);
  RunCheckOptions options;
  // Against the followed objects, without an expected count.
  const auto warnings = CheckReconstruction(sim.left, sim.right, sim.truth, sim.rig, kGate, options);
  ASSERT_TRUE(Has(warnings, "blob_count")) << FormatRunWarnings(warnings);
  EXPECT_NE(warnings.front().message.find("more blobs per frame in the left camera"),
            std::string::npos)
      << warnings.front().message;
  EXPECT_NE(warnings.front().message.find("Noise factor"), std::string::npos);
  // Against the expected count, from the detections alone.
  options.expected_objects = 30;
  EXPECT_TRUE(Has(CheckDetections(sim.left, sim.right, nullptr, 0.0, options), "blob_count"));
  // Too few.
  options.expected_objects = 1000;
  const auto few = CheckDetections(sim.left, sim.right, nullptr, 0.0, options);
  ASSERT_TRUE(Has(few, "blob_count"));
  EXPECT_NE(few.front().message.find("fewer blobs"), std::string::npos);
}

TEST(RunChecks, CountsThatJump) {
  SimulationResult sim = SmallSwarm();
  for (size_t f = 0; f < sim.left.frames.size(); f += 6) sim.left.frames[f].clear();
  const auto warnings =
      CheckDetections(sim.left, sim.right, nullptr, 0.0, RunCheckOptions());
  ASSERT_TRUE(Has(warnings, "count_jumps")) << FormatRunWarnings(warnings);
  EXPECT_NE(warnings.front().message.find("left camera"), std::string::npos);
  EXPECT_NE(warnings.front().message.find("first at frame 0"), std::string::npos);
}

TEST(RunChecks, MostlyShortTracks) {
  const SimulationResult sim = SmallSwarm();
  TrackSet pieces;
  TrackId id = 0;
  for (const Track& track : sim.truth.tracks()) {
    for (size_t start = 0; start < track.size(); start += 2) {
      Track piece;
      piece.id = id++;
      for (size_t i = start; i < std::min(track.size(), start + 2); ++i) {
        piece.points.push_back(track.points[i]);
      }
      pieces.Add(piece);
    }
  }
  const auto warnings = CheckReconstruction(sim.left, sim.right, pieces, sim.rig, kGate, {});
  EXPECT_TRUE(Has(warnings, "short_tracks")) << FormatRunWarnings(warnings);
  // With no track of 5 frames, every blob is unexplained.
  EXPECT_TRUE(Has(warnings, "blob_count")) << FormatRunWarnings(warnings);
}

TEST(RunChecks, ARigThatDoesNotFit) {
  SimulationResult sim = SmallSwarm();
  // The right camera's frames out of sync by 7 frames.
  std::rotate(sim.right.frames.begin(), sim.right.frames.begin() + 7, sim.right.frames.end());
  const auto warnings = CheckDetections(sim.left, sim.right, &sim.rig, kGate, RunCheckOptions());
  EXPECT_EQ(Checks(warnings), std::vector<std::string>{"rig_fit"}) << FormatRunWarnings(warnings);
}

TEST(RunChecks, AmbiguousPairings) {
  const SimulationResult sim = SmallSwarm();
  // A gate of 100 px takes in most of the other image's blobs.
  const auto warnings = CheckDetections(sim.left, sim.right, &sim.rig, 100.0, RunCheckOptions());
  EXPECT_EQ(Checks(warnings), std::vector<std::string>{"candidates"})
      << FormatRunWarnings(warnings);
}

TEST(RunChecks, ReprojectionAboveTheGate) {
  const SimulationResult sim = SmallSwarm();
  TrackSet shifted;
  for (Track track : sim.truth.tracks()) {
    for (TrackPoint& point : track.points) point.position.x() += 0.02;  // ~30 px
    shifted.Add(track);
  }
  const auto warnings = CheckReconstruction(sim.left, sim.right, shifted, sim.rig, kGate, {});
  EXPECT_TRUE(Has(warnings, "reprojection")) << FormatRunWarnings(warnings);
}

TEST(RunChecks, OptionsValidateThemselves) {
  EXPECT_TRUE(RunCheckOptions().Validate().empty());
  RunCheckOptions bad;
  bad.expected_objects = -1;
  bad.blob_excess_ratio = 1.0;
  bad.short_tracks_fraction = 1.5;
  bad.sample_frames = 0;
  const auto problems = bad.Validate();
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].rfind("expected_objects", 0), 0u);
  EXPECT_EQ(problems[1].rfind("blob_excess_ratio", 0), 0u);
}

TEST(RunChecks, FormatsOneLinePerWarning) {
  EXPECT_EQ(FormatRunWarnings({{"a", "first"}, {"b", "second"}}),
            "warning: first\nwarning: second\n");
}

}  // namespace
}  // namespace swarmtrack
