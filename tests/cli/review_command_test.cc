#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::swarmtrack::cli_test::Output;
using ::swarmtrack::cli_test::ReadFile;
using ::swarmtrack::cli_test::RunSwarmtrack;
using ::swarmtrack::cli_test::ScratchDir;

// Object 0 over frames 0..9 in [0.1, 0.9]^3 (objects 1 and 2 span the box);
// tracks 5 and 6 are object 0 broken at frame 5.
std::string Row(int id, int frame, double x, double y, double z) {
  return std::to_string(id) + "," + std::to_string(frame) + "," + std::to_string(x) + "," +
         std::to_string(y) + "," + std::to_string(z) + "\n";
}

TEST(ReviewCommand, ListsTheBrokenTrackOnceAndScoresIt) {
  const fs::path dir = ScratchDir("review", "broken");
  std::string truth = "track_id,frame,x,y,z\n", tracks = truth;
  for (int f = 0; f < 10; ++f) truth += Row(0, f, 0.5, 0.4 + 0.002 * f, 0.5);
  for (int f = 0; f < 10; ++f) truth += Row(1, f, 0.1 + 0.08 * f, 0.1, 0.1);
  for (int f = 0; f < 10; ++f) truth += Row(2, f, 0.9 - 0.08 * f, 0.9, 0.9);
  for (int f = 0; f < 10; ++f) {
    if (f != 5) tracks += Row(f < 5 ? 5 : 6, f, 0.5, 0.4 + 0.002 * f, 0.5);
  }
  for (int f = 0; f < 10; ++f) tracks += Row(7, f, 0.1 + 0.08 * f, 0.1, 0.1);
  for (int f = 0; f < 10; ++f) tracks += Row(8, f, 0.9 - 0.08 * f, 0.9, 0.9);
  std::ofstream(dir / "truth.csv") << truth;
  std::ofstream(dir / "tracks.csv") << tracks;
  const fs::path csv = dir / "calibration.csv";
  const Output output =
      RunSwarmtrack("review --tracks \"" + (dir / "tracks.csv").string() + "\" --truth \"" +
                        (dir / "truth.csv").string() + "\" --calibration-csv \"" + csv.string() +
                        "\" --min-score 0",
                    dir);
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_NE(output.out.find("broken track"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("track 5 ends at frame 4; track 6 starts 2 frames later"),
            std::string::npos)
      << output.out;
  EXPECT_EQ(output.out.find("track start"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("1 with an error"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("recall 1.000 (1 of 1 truth tracks with an error)"), std::string::npos)
      << output.out;
  EXPECT_NE(ReadFile(csv).find("broken track,"), std::string::npos);
}

TEST(ReviewCommand, NeedsTracks) {
  const fs::path dir = ScratchDir("review", "usage");
  const Output output = RunSwarmtrack("review", dir);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("--tracks"), std::string::npos) << output.err;
}

}  // namespace
