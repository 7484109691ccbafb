#include "core/io/detections.h"
#include "core/tracks/tracks_csv.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = cli_test::ScratchDir("simulate", name);
  fs::remove_all(dir);  // the commands create their output folder themselves
  return dir;
}

// Runs swarmtrack with arguments; returns the exit code, stderr in *err.
int RunSwarmtrack(const std::string& arguments, std::string* err = nullptr) {
  const cli_test::Output output =
      cli_test::RunSwarmtrack(arguments, cli_test::ScratchDir("simulate", "capture"));
  if (err != nullptr) *err = output.err;
  return output.exit_code;
}

TEST(SimulateCommand, ProtocolScenarioWritesTheFolder) {
  const fs::path out = TempDir("s150");
  ASSERT_EQ(
      RunSwarmtrack("simulate --objects 150 --speed 0.02 --smoothness 0.7 --frames 100 --seed 1 "
                    "--out \"" +
                    out.string() + "\""),
      0);
  for (const char* name : {"rig.yml", "left.csv", "right.csv", "truth.csv", "scenario.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  const TrackSet truth = ReadTracksCsv((out / "truth.csv").string());
  EXPECT_GE(truth.size(), 140u);
  EXPECT_LE(truth.size(), 220u);
  EXPECT_EQ(truth.MaxFrame(), 99);
  const DetectionSequence left = ReadDetectionsCsv((out / "left.csv").string());
  EXPECT_EQ(left.frames.size(), 100u);
  EXPECT_GT(left.TotalCount(), 140 * 100);

  cv::FileStorage rig((out / "rig.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(rig.isOpened());
  const cv::FileNode cameras = rig["cameras"];
  ASSERT_EQ(cameras.size(), 2u);
  cv::Mat K;
  cameras[0]["K"] >> K;
  EXPECT_EQ(K.at<double>(0, 0), 1600);
  EXPECT_EQ(static_cast<int>(cameras[1]["image_width"]), 800);

  std::ifstream scenario_file(out / "scenario.json");
  const nlohmann::json scenario = nlohmann::json::parse(scenario_file);
  EXPECT_EQ(scenario["parameters"]["num_objects"], 150);
  EXPECT_EQ(scenario["parameters"]["speed"], 0.02);
  EXPECT_EQ(scenario["seed"], 1);
  EXPECT_FALSE(fs::exists(out / "left"));
}

TEST(SimulateCommand, RenderWritesFramesWithProgress) {
  const fs::path out = TempDir("render");
  std::string err;
  ASSERT_EQ(RunSwarmtrack(
                "simulate --objects 20 --frames 3 --seed 2 --render --out \"" + out.string() + "\"",
                &err),
            0);
  for (const char* name : {"left/000000.png", "left/000002.png", "right/000002.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  EXPECT_FALSE(fs::exists(out / "left/000003.png"));
  EXPECT_NE(err.find("rendering frames: 3/3"), std::string::npos) << err;
}

TEST(SimulateCommand, BadOptionsExitWithTwo) {
  const std::string out = "--out \"" + TempDir("bad").string() + "\"";
  std::string err;
  EXPECT_EQ(RunSwarmtrack("simulate --objects 0 " + out, &err), 2);
  EXPECT_NE(err.find("objects must be"), std::string::npos) << err;
  EXPECT_EQ(RunSwarmtrack("simulate --smoothness 1.5 --speed -1 " + out, &err), 2);
  EXPECT_NE(err.find("smoothness"), std::string::npos) << err;
  EXPECT_NE(err.find("speed"), std::string::npos) << err;
  EXPECT_EQ(RunSwarmtrack("simulate --miss 1 " + out, &err), 2);
  EXPECT_EQ(RunSwarmtrack("simulate --clutter -1 " + out, &err), 2);
  EXPECT_EQ(RunSwarmtrack("simulate --frames abc " + out, &err), 2);
  EXPECT_EQ(RunSwarmtrack("simulate --objects 10", &err), 2);  // --out is required
  EXPECT_EQ(RunSwarmtrack("simulate --bogus 1 " + out, &err), 2);
  EXPECT_FALSE(fs::exists(TempDir("bad")));
}

TEST(SimulateCommand, ScenarioFamilyKnobsAreRecordedAndChecked) {
  const fs::path dir = TempDir("family");
  ASSERT_EQ(RunSwarmtrack("simulate --objects 40 --frames 30 --seed 3 --hide-rate 0.05 "
                          "--hide-min-frames 2 --hide-max-frames 4 --saccade-rate 0.1 "
                          "--saccade-min-frames 1 --saccade-max-frames 3 --speed-spread 0.3 "
                          "--border-miss 10 --blob-diameter 6 --out \"" +
                          dir.string() + "\""),
            0);
  std::ifstream in(dir / "scenario.json");
  const nlohmann::json scenario = nlohmann::json::parse(in);
  const nlohmann::json& parameters = scenario["parameters"];
  EXPECT_EQ(parameters["hide_rate"], 0.05);
  EXPECT_EQ(parameters["hide_max_frames"], 4);
  EXPECT_EQ(parameters["saccade_rate"], 0.1);
  EXPECT_EQ(parameters["saccade_max_frames"], 3);
  EXPECT_EQ(parameters["speed_spread"], 0.3);
  EXPECT_EQ(parameters["border_miss_px"], 10);
  EXPECT_EQ(parameters["blob_diameter_px"], 6);
  EXPECT_GT(scenario["counts"]["left"]["hidden"].get<int64_t>(), 0);

  // A bad value names its flag, and nothing is written.
  const std::string out = "--out \"" + TempDir("bad-family").string() + "\"";
  std::string err;
  EXPECT_EQ(RunSwarmtrack("simulate --saccade-rate 2 " + out, &err), 2);
  EXPECT_NE(err.find("--saccade-rate: saccade rate must be in [0, 1]"), std::string::npos) << err;
  EXPECT_EQ(RunSwarmtrack("simulate --hide-min-frames 9 --hide-max-frames 3 " + out, &err), 2);
  EXPECT_NE(err.find("hidden spells must last"), std::string::npos) << err;
  EXPECT_EQ(RunSwarmtrack("simulate --rig /nonexistent/rig.yml " + out, &err), 2);
  EXPECT_NE(err.find("/nonexistent/rig.yml"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(TempDir("bad-family")));
}

}  // namespace
}  // namespace swarmtrack
