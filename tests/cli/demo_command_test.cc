#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using ::swarmtrack::cli_test::Output;
using ::swarmtrack::cli_test::ReadFile;

class DemoCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarmtrack_cli_demo_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Output Run(const std::string& arguments) {
    return ::swarmtrack::cli_test::RunSwarmtrack("demo " + arguments, dir_);
  }

  fs::path dir_;
};

TEST_F(DemoCommandTest, HeadlessTinyDemoPrintsMetricsAndReusesTheData) {
  const fs::path demo = dir_ / "demo";
  const std::string arguments =
      "--headless --objects 8 --frames 10 --dir \"" + demo.string() + "\"";
  Output output = Run(arguments);
  ASSERT_EQ(output.exit_code, 0) << output.out << output.err;
  EXPECT_NE(output.out.find("(generated)"), std::string::npos) << output.out;
  // Eight objects apart from each other: every one is reconstructed whole.
  EXPECT_NE(output.out.find("CT 1.000 CP 1.000 PR 1.000"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("IDF1"), std::string::npos);
  EXPECT_NE(output.out.find("timings (s): generate"), std::string::npos) << output.out;
  EXPECT_TRUE(fs::is_regular_file(demo / "tracks.csv"));
  EXPECT_TRUE(fs::is_regular_file(demo / "truth.csv"));
  EXPECT_TRUE(fs::is_regular_file(demo / "rig.yml"));
  EXPECT_TRUE(fs::is_regular_file(demo / "left" / "000009.png"));

  output = Run(arguments);
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_NE(output.out.find("(reused)"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("timings (s): check"), std::string::npos) << output.out;
}

TEST_F(DemoCommandTest, BadSizesAreUsageErrors) {
  const Output output = Run("--frames 1 --dir \"" + (dir_ / "x").string() + "\"");
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("at least 2 frames"), std::string::npos) << output.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

}  // namespace
