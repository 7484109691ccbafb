#include "core/simulation/demo_dataset.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

class DemoDatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("demo_dataset_test_" + std::to_string(getpid()))).string();
    fs::remove_all(dir_);
    options_.num_objects = 6;
    options_.frames = 4;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string dir_;
  DemoDatasetOptions options_;
};

TEST_F(DemoDatasetTest, GeneratesOnceThenReuses) {
  EXPECT_FALSE(IsDemoDatasetComplete(dir_, options_));
  DemoDataset dataset;
  ASSERT_EQ(EnsureDemoDataset(dir_, options_, &dataset), RunStatus::kSuccess);
  EXPECT_TRUE(dataset.generated);
  EXPECT_TRUE(fs::is_regular_file(dataset.rig_path));
  EXPECT_TRUE(fs::is_regular_file(dataset.truth_path));
  EXPECT_TRUE(fs::is_regular_file(fs::path(dataset.left_frames_dir) / "000003.png"));
  EXPECT_TRUE(fs::is_regular_file(fs::path(dataset.right_frames_dir) / "000000.png"));
  EXPECT_TRUE(IsDemoDatasetComplete(dir_, options_));
  const auto written = fs::last_write_time(dataset.truth_path);

  DemoDataset again;
  ASSERT_EQ(EnsureDemoDataset(dir_, options_, &again), RunStatus::kSuccess);
  EXPECT_FALSE(again.generated);
  EXPECT_EQ(fs::last_write_time(again.truth_path), written);

  // Other options do not match this folder.
  DemoDatasetOptions other = options_;
  other.seed = 2;
  EXPECT_FALSE(IsDemoDatasetComplete(dir_, other));
}

TEST_F(DemoDatasetTest, AMissingFrameOrBrokenScenarioRegenerates) {
  DemoDataset dataset;
  ASSERT_EQ(EnsureDemoDataset(dir_, options_, &dataset), RunStatus::kSuccess);
  fs::remove(fs::path(dataset.right_frames_dir) / "000002.png");
  EXPECT_FALSE(IsDemoDatasetComplete(dir_, options_));
  ASSERT_EQ(EnsureDemoDataset(dir_, options_, &dataset), RunStatus::kSuccess);
  EXPECT_TRUE(dataset.generated);
  EXPECT_TRUE(IsDemoDatasetComplete(dir_, options_));

  { std::ofstream(dataset.scenario_path) << "{ not json"; }
  EXPECT_FALSE(IsDemoDatasetComplete(dir_, options_));
  ASSERT_EQ(EnsureDemoDataset(dir_, options_, &dataset), RunStatus::kSuccess);
  EXPECT_TRUE(dataset.generated);
}

TEST_F(DemoDatasetTest, StoppedGenerationIsNotComplete) {
  StopToken stop;
  stop.RequestStop();
  DemoDataset dataset;
  EXPECT_EQ(EnsureDemoDataset(dir_, options_, &dataset, {}, stop), RunStatus::kCancelled);
  EXPECT_FALSE(IsDemoDatasetComplete(dir_, options_));
}

TEST_F(DemoDatasetTest, InvalidOptionsThrow) {
  options_.frames = 1;
  DemoDataset dataset;
  EXPECT_THROW(EnsureDemoDataset(dir_, options_, &dataset), Error);
}

TEST(DemoDataset, DefaultDirectoryFollowsXdg) {
  const char* saved = std::getenv("XDG_DATA_HOME");
  const std::string restore = saved ? saved : "";
  setenv("XDG_DATA_HOME", "/data/home", 1);
  EXPECT_EQ(DefaultDemoDirectory(), "/data/home/SwarmTrack/demo");
  unsetenv("XDG_DATA_HOME");
  setenv("HOME", std::getenv("HOME") ? std::getenv("HOME") : "/home/x", 1);
  EXPECT_EQ(DefaultDemoDirectory(),
            (fs::path(std::getenv("HOME")) / ".local/share/SwarmTrack/demo").string());
  if (saved) setenv("XDG_DATA_HOME", restore.c_str(), 1);
}

}  // namespace
}  // namespace swarmtrack
