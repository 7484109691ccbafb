#include "core/simulation/simulation_folder.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/io/detections.h"
#include "core/simulation/renderer.h"
#include "core/tracks/tracks_csv.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("swarmtrack_simulation_folder_test_") + info->name()) / name;
  fs::remove_all(dir);
  return dir.string();
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

SimulationOptions SmallOptions() {
  SimulationOptions options;
  options.num_objects = 30;
  options.frames = 12;
  options.seed = 21;
  options.clutter_per_frame = 1;
  options.miss_fraction = 0.05;
  return options;
}

const char* const kFiles[] = {"rig.yml", "left.csv", "right.csv", "truth.csv", "scenario.json"};

TEST(SimulationFolder, WritesTheFormatsFolderThatReadsBack) {
  SimulationOptions options = SmallOptions();
  const SimulationResult result = Simulate(options);
  const std::string dir = TempDir("out");
  std::vector<Progress> reports;
  EXPECT_EQ(
      WriteSimulationFolder(dir, result, options, [&](const Progress& p) { reports.push_back(p); }),
      RunStatus::kSuccess);
  for (const char* name : kFiles) EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / name)) << name;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "left"));  // no rendering asked
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage, "write");
  EXPECT_EQ(reports.back().done, reports.back().total);

  EXPECT_EQ(ReadTracksCsv(dir + "/truth.csv"), result.truth);
  const DetectionSequence left = ReadDetectionsCsv(dir + "/left.csv");
  EXPECT_EQ(left.TotalCount(), result.left.TotalCount());
  for (size_t f = 0; f < left.frames.size(); ++f) {
    for (size_t k = 0; k < left.frames[f].size(); ++k) {
      EXPECT_EQ(left.frames[f][k].x, result.left.frames[f][k].x);
      EXPECT_EQ(left.frames[f][k].merged, result.left.frames[f][k].merged);
    }
  }
  cv::FileStorage storage(dir + "/rig.yml", cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened());
  EXPECT_EQ(storage["cameras"].size(), 2u);
  const StereoRig rig = ReadRig(dir + "/rig.yml");
  EXPECT_LT((rig.left.K - result.rig.left.K).norm(), 1e-12);
  EXPECT_LT((rig.right.t - result.rig.right.t).norm(), 1e-12);

  const nlohmann::json scenario = nlohmann::json::parse(ReadText(fs::path(dir) / "scenario.json"));
  EXPECT_EQ(scenario["seed"], 21);
  EXPECT_EQ(scenario["parameters"]["num_objects"], 30);
  EXPECT_EQ(scenario["parameters"]["smoothness"], 0.7);
  EXPECT_EQ(scenario["parameters"]["miss_fraction"], 0.05);
  EXPECT_EQ(scenario["counts"]["truth_tracks"], result.truth.size());
  EXPECT_EQ(scenario["counts"]["left"]["detections"], result.left.TotalCount());
  EXPECT_FALSE(scenario["software"]["version"].get<std::string>().empty());
}

TEST(SimulationFolder, SameSeedGivesByteIdenticalFilesAndOtherSeedsDiffer) {
  SimulationOptions options = SmallOptions();
  options.render = true;
  options.frames = 3;
  const std::string a = TempDir("a"), b = TempDir("b"), c = TempDir("c");
  WriteSimulationFolder(a, Simulate(options), options);
  WriteSimulationFolder(b, Simulate(options), options);
  options.seed = 22;
  WriteSimulationFolder(c, Simulate(options), options);
  std::vector<std::string> names(std::begin(kFiles), std::end(kFiles));
  for (const char* view : {"left", "right"}) {
    for (const char* frame : {"000000.png", "000001.png", "000002.png"}) {
      names.push_back(std::string(view) + "/" + frame);
    }
  }
  for (const std::string& name : names) {
    const std::string text_a = ReadText(fs::path(a) / name);
    ASSERT_FALSE(text_a.empty()) << name;
    EXPECT_EQ(text_a, ReadText(fs::path(b) / name)) << name;
    if (name != "rig.yml") {
      EXPECT_NE(text_a, ReadText(fs::path(c) / name)) << name;
    }
  }
  EXPECT_FALSE(fs::exists(fs::path(a) / "left" / "000003.png"));
}

TEST(SimulationFolder, RenderedFramesMatchTheRendererAndReportProgress) {
  SimulationOptions options = SmallOptions();
  options.render = true;
  options.frames = 2;
  const SimulationResult result = Simulate(options);
  const std::string dir = TempDir("render");
  std::vector<Progress> reports;
  WriteSimulationFolder(dir, result, options, [&](const Progress& p) { reports.push_back(p); });
  const cv::Mat read = cv::imread(dir + "/right/000001.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(read.type(), CV_8UC1);
  const cv::Mat expected = RenderSimulationFrame(result, options, 1, View::kRight);
  EXPECT_EQ(cv::norm(read, expected, cv::NORM_L1), 0);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage, "render");
  EXPECT_EQ(reports.back().done, 2);
  EXPECT_EQ(reports.back().total, 2);
}

TEST(SimulationFolder, StopsBetweenFrames) {
  SimulationOptions options = SmallOptions();
  options.render = true;
  options.frames = 20;
  options.render_options.noise_sigma = 0;  // keeps the test fast
  const SimulationResult result = Simulate(options);
  const std::string dir = TempDir("stopped");
  StopToken stop;
  const RunStatus status = WriteSimulationFolder(
      dir, result, options,
      [&](const Progress& p) {
        if (p.stage == "render") stop.RequestStop();
      },
      stop);
  EXPECT_EQ(status, RunStatus::kCancelled);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "left" / "000000.png"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "left" / "000019.png"));
}

TEST(SimulationFolder, UnwritableFolderIsAnIoError) {
  const std::string file = TempDir("blocker");
  fs::create_directories(fs::path(file).parent_path());
  std::ofstream(file) << "x";
  const SimulationOptions options = SmallOptions();
  try {
    WriteSimulationFolder(file + "/sub", Simulate(options), options);
    ADD_FAILURE() << "wrote into a file";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kIo);
  }
}

}  // namespace
}  // namespace swarmtrack
