#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

using cli_test::Output;
using cli_test::ReadFile;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) lines.push_back(line);
  return lines;
}

class BenchCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarmtrack_cli_bench_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The plots need a Qt platform even without a display.
  Output Run(const std::string& arguments) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    return cli_test::RunSwarmtrack("bench " + arguments, dir_);
  }

  fs::path dir_;
};

#ifdef SWARMTRACK_BENCH_PLOTS
// A plot: decodes, has the size of `panels` panels, and is not blank.
void ExpectPlot(const fs::path& path, int panels) {
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << path << " does not decode";
  EXPECT_EQ(image.cols, 560 * panels);
  EXPECT_EQ(image.rows, 460 + 44);
  cv::Mat gray;
  cv::extractChannel(image, gray, 1);
  double low = 0, high = 0;
  cv::minMaxLoc(gray, &low, &high);
  EXPECT_LT(low, 100) << "no dark pixels (axes, text, lines)";
  EXPECT_GT(high, 200);
  // Not just a frame: a few percent of the pixels are ink.
  EXPECT_GT(cv::countNonZero(gray < 200), static_cast<int>(image.total() / 100));
}
#endif

TEST_F(BenchCommandTest, TinyQuickSweepWritesCsvAndPlots) {
  const fs::path out = dir_ / "bench";
  const Output output =
      Run("--quick --experiments density,scale --methods joint,rt --kinetic sm --points 6,9 "
          "--frames 12 --out \"" +
          out.string() + "\"");
  ASSERT_EQ(output.exit_code, 0) << output.out << output.err;
  EXPECT_NE(output.out.find("bench: 8 of 8 runs"), std::string::npos) << output.out;
  EXPECT_NE(output.err.find("[8/8"), std::string::npos) << output.err;

  // runs.csv: the columns docs/benchmarks.md documents, one row per run.
  const std::vector<std::string> runs = Lines(ReadFile(out / "runs.csv"));
  ASSERT_EQ(runs.size(), 9u);
  EXPECT_EQ(runs[0],
            "experiment,variant,method,kinetic_model,series,parameter,value,objects,speed,"
            "smoothness,frames,seed,status,ct,cp,pr,mota,motp,idf1,id_switches,fragmentations,"
            "truth_tracks,tracks,complete_tracks,seconds,frames_per_second,peak_memory_mib,"
            "reconstruction_memory_mib,error");
  EXPECT_EQ(runs[1].rfind("density,,joint,sm,joint-sm,objects,6,6,0.02,0.7,12,1,success,", 0), 0u)
      << runs[1];
  for (size_t i = 1; i < runs.size(); ++i) {
    EXPECT_NE(runs[i].find(",success,"), std::string::npos) << runs[i];
  }
  // summary.csv: one row per (experiment, series, value).
  const std::vector<std::string> summary = Lines(ReadFile(out / "summary.csv"));
  ASSERT_EQ(summary.size(), 9u);
  EXPECT_EQ(summary[0],
            "experiment,variant,series,parameter,value,runs,failed,ct,cp,pr,mota,idf1,"
            "frames_per_second,peak_memory_mib,reconstruction_memory_mib");

#ifdef SWARMTRACK_BENCH_PLOTS
  ExpectPlot(out / "bench-density.png", 3);
  ExpectPlot(out / "bench-scale.png", 4);  // CT, CP, PR, frames/s
#else
  EXPECT_NE(output.out.find("plots: not written"), std::string::npos) << output.out;
  EXPECT_FALSE(fs::exists(out / "bench-density.png"));
#endif

  // Plots can be redrawn from the summary alone.
  fs::remove(out / "runs.csv");
  const Output replot = Run("--replot --out \"" + out.string() + "\"");
  EXPECT_EQ(replot.exit_code, 0) << replot.err;
}

TEST_F(BenchCommandTest, BadOptionsAreUsageErrors) {
  const std::string out = " --out \"" + (dir_ / "x").string() + "\"";
  Output output = Run("--experiments densty" + out);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("unknown experiment 'densty'"), std::string::npos) << output.err;
  output = Run("--kinetic xx" + out);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("unknown kinetic model 'xx'"), std::string::npos) << output.err;
  output = Run("--points 5,abc" + out);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("'abc' is not a number"), std::string::npos) << output.err;
  output = Run("--seeds 0" + out);
  EXPECT_EQ(output.exit_code, 2);
  // --replot needs a summary.
  output = Run("--replot" + out);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("summary.csv"), std::string::npos) << output.err;
}

}  // namespace
}  // namespace swarmtrack
