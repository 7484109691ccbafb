#include "core/calibration/rig_io.h"
#include "core/geometry/protocol_rig.h"
#include "core/io/detections.h"
#include "core/simulation/simulator.h"
#include "core/tracks/tracks_csv.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;
using ::swarmtrack::cli_test::Output;
using ::swarmtrack::cli_test::ReadFile;

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / "swarmtrack_cli_reconstruct_test";
  fs::create_directories(dir);
  return dir;
}

Output RunReconstruct(const std::string& arguments) {
  return ::swarmtrack::cli_test::RunSwarmtrack("reconstruct " + arguments, TempDir());
}

class ReconstructCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SimulationOptions options;
    options.num_objects = 10;
    options.frames = 20;
    options.seed = 4;
    const SimulationResult sim = Simulate(options);
    dir_ = TempDir();
    WriteRig((dir_ / "rig.yml").string(), sim.rig);
    WriteDetectionsCsv((dir_ / "left.csv").string(), sim.left);
    WriteDetectionsCsv((dir_ / "right.csv").string(), sim.right);
    truth_points_ = sim.truth.PointCount();
  }

  std::string Inputs() const {
    return "--rig \"" + (dir_ / "rig.yml").string() + "\" --left \"" +
           (dir_ / "left.csv").string() + "\" --right \"" + (dir_ / "right.csv").string() + "\"";
  }

  fs::path dir_;
  int64_t truth_points_ = 0;
};

TEST_F(ReconstructCommandTest, WritesTracksThatTheReaderAccepts) {
  const fs::path out = dir_ / "tracks.csv";
  fs::remove(out);
  const Output output =
      RunReconstruct(Inputs() + " --out \"" + out.string() + "\" --stats --kinetic sm");
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_NE(output.out.find("frames_per_second"), std::string::npos);
  EXPECT_NE(output.out.find("peak_memory_mib"), std::string::npos);
  const TrackSet tracks = ReadTracksCsv(out.string());
  EXPECT_GE(tracks.size(), 10u);
  // Nearly every ground-truth point is reconstructed.
  EXPECT_GE(tracks.PointCount(), truth_points_ * 9 / 10);
  EXPECT_TRUE(tracks.CheckInvariants().empty());
}

TEST_F(ReconstructCommandTest, BaselineMethods) {
  for (const std::string method : {"rt", "tr", "trs"}) {
    const fs::path out = dir_ / ("tracks_" + method + ".csv");
    const Output output =
        RunReconstruct(Inputs() + " --out \"" + out.string() + "\" --method " + method);
    ASSERT_EQ(output.exit_code, 0) << method << ": " << output.err;
    EXPECT_FALSE(ReadTracksCsv(out.string()).empty()) << method;
  }
}

TEST_F(ReconstructCommandTest, BadOptionsAndInputsExitWithUsageCode) {
  const std::string out = " --out \"" + (dir_ / "bad.csv").string() + "\"";
  EXPECT_EQ(RunReconstruct(Inputs() + out + " --configurations 0").exit_code, 2);
  EXPECT_EQ(RunReconstruct(Inputs() + out + " --kinetic fast").exit_code, 2);
  EXPECT_EQ(RunReconstruct(Inputs() + out + " --epipolar-threshold -3").exit_code, 2);
  const Output missing = RunReconstruct("--rig \"" + (dir_ / "rig.yml").string() +
                                        "\" --left nowhere.csv --right nowhere.csv" + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.csv"), std::string::npos);
  // A broken row: the message names the file and the line, no output file is left.
  const fs::path broken = dir_ / "broken.csv";
  std::ofstream(broken) << "frame,x,y\n0,1,2\n1,abc,3\n";
  const Output parse =
      RunReconstruct("--rig \"" + (dir_ / "rig.yml").string() + "\" --left \"" + broken.string() +
                     "\" --right \"" + broken.string() + "\"" + out);
  EXPECT_EQ(parse.exit_code, 2);
  EXPECT_NE(parse.err.find("broken.csv:3"), std::string::npos) << parse.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.csv"));
}

TEST_F(ReconstructCommandTest, WeakCalibrationNeedsAnImageModel) {
  StereoRig weak = MakeProtocolRig();
  weak.weak = true;
  const fs::path rig = dir_ / "weak.yml";
  WriteRig(rig.string(), weak);
  const std::string inputs = "--rig \"" + rig.string() + "\" --left \"" +
                             (dir_ / "left.csv").string() + "\" --right \"" +
                             (dir_ / "right.csv").string() + "\"";
  const fs::path out = dir_ / "weak_tracks.csv";
  EXPECT_EQ(RunReconstruct(inputs + " --out \"" + out.string() + "\" --kinetic sm").exit_code, 2);
  const Output ok = RunReconstruct(inputs + " --out \"" + out.string() + "\" --kinetic imsm");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const TrackSet tracks = ReadTracksCsv(out.string());
  ASSERT_FALSE(tracks.empty());
  EXPECT_FALSE(tracks.tracks().front().points.front().HasPosition());
}

}  // namespace
}  // namespace swarmtrack
