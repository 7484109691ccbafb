#include "core/calibration/rig_io.h"
#include "core/geometry/protocol_rig.h"
#include "core/io/detections.h"
#include "core/simulation/simulator.h"
#include "core/tracks/tracks_csv.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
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

// Issue 23: this 25-byte rig made OpenCV 4.6's YAML parser spin forever, under
// both extensions. It is now refused within a second, with a message that
// names the file, and no output is written.
TEST_F(ReconstructCommandTest, RefusesTheRigThatHungOpenCvInASecond) {
  const std::string hang = "%YAML:1.0\n-----1.0\n.0\n--M";
  for (const char* name : {"hang.yml", "hang.xml"}) {
    SCOPED_TRACE(name);
    const fs::path rig = dir_ / name;
    std::ofstream(rig, std::ios::binary) << hang;
    ASSERT_EQ(fs::file_size(rig), 25u);
    const fs::path out = dir_ / "hang_tracks.csv";
    fs::remove(out);
    const auto start = std::chrono::steady_clock::now();
    const Output output = RunReconstruct("--rig \"" + rig.string() + "\" --left \"" +
                                         (dir_ / "left.csv").string() + "\" --right \"" +
                                         (dir_ / "right.csv").string() + "\" --out \"" +
                                         out.string() + "\"");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0);
    EXPECT_EQ(output.exit_code, 2);
    EXPECT_NE(output.err.find(name), std::string::npos) << output.err;
    EXPECT_NE(output.err.find("expected a map of keys at the top level"), std::string::npos)
        << output.err;
    EXPECT_FALSE(fs::exists(out));
  }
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

// Rendered frames of a small swarm, detected by the command itself: the
// tracks must be those of `detect` followed by `reconstruct` on its CSVs.
TEST(ReconstructVideoTest, DetectsFirstLikeTheDetectCommand) {
  const fs::path dir = ::swarmtrack::cli_test::ScratchDir("reconstruct", "video");
  const auto run = [&dir](const std::string& arguments) {
    return ::swarmtrack::cli_test::RunSwarmtrack(arguments, dir);
  };
  const auto quoted = [&dir](const std::string& name) {
    return "\"" + (dir / name).string() + "\"";
  };
  const Output simulated =
      run("simulate --objects 8 --frames 10 --seed 3 --render --out " + quoted("sim"));
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const std::string rig = " --rig " + quoted("sim/rig.yml");
  const std::string videos =
      " --left-video " + quoted("sim/left") + " --right-video " + quoted("sim/right");

  const Output video =
      run("reconstruct" + rig + videos + " --min-area 2 --out " + quoted("video_tracks.csv"));
  ASSERT_EQ(video.exit_code, 0) << video.err;
  EXPECT_NE(video.out.find("detected "), std::string::npos) << video.out;
  const Output detected = run("detect --left " + quoted("sim/left") + " --right " +
                              quoted("sim/right") + " --min-area 2 --out " + quoted("det"));
  ASSERT_EQ(detected.exit_code, 0) << detected.err;
  const Output csv = run("reconstruct" + rig + " --left " + quoted("det/left.csv") + " --right " +
                         quoted("det/right.csv") + " --out " + quoted("csv_tracks.csv"));
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const std::string tracks = ReadFile(dir / "video_tracks.csv");
  EXPECT_EQ(tracks, ReadFile(dir / "csv_tracks.csv"));
  // And they follow the swarm: most truth points are reconstructed.
  const TrackSet truth = ReadTracksCsv((dir / "sim/truth.csv").string());
  EXPECT_GE(ReadTracksCsv((dir / "video_tracks.csv").string()).PointCount(),
            truth.PointCount() * 8 / 10);

  // Usage errors: exit code 2 and nothing written.
  const std::string out = " --out " + quoted("bad.csv");
  const std::string csvs =
      " --left " + quoted("det/left.csv") + " --right " + quoted("det/right.csv");
  EXPECT_EQ(run("reconstruct" + rig + videos + csvs + out).exit_code, 2);  // both inputs
  EXPECT_EQ(run("reconstruct" + rig + " --left-video " + quoted("sim/left") + out).exit_code, 2);
  EXPECT_EQ(run("reconstruct" + rig + out).exit_code, 2);  // no input
  const Output flag = run("reconstruct" + rig + csvs + " --min-area 2" + out);
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("--min-area needs --left-video"), std::string::npos) << flag.err;
  EXPECT_EQ(run("reconstruct" + rig + videos + " --min-area -1" + out).exit_code, 2);
  const Output missing = run("reconstruct" + rig + " --left-video " + quoted("nowhere") +
                             " --right-video " + quoted("sim/right") + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

// Writes a folder of PNG frames as an MJPEG AVI at OpenCV's default quality,
// as a lab's high-speed camera software would.
void EncodeMjpeg(const fs::path& folder, const fs::path& video) {
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(folder)) frames.push_back(entry.path());
  std::sort(frames.begin(), frames.end());
  ASSERT_FALSE(frames.empty());
  const cv::Mat first = cv::imread(frames.front().string(), cv::IMREAD_COLOR);
  cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 100.0,
                         first.size(), /*isColor=*/true);
  ASSERT_TRUE(writer.isOpened());
  for (const fs::path& frame : frames) writer << cv::imread(frame.string(), cv::IMREAD_COLOR);
}

// Issue 25: MJPEG smooths the sensor noise, so a threshold from the noise
// alone (here 3 grey levels, what 6 x sigma gave on this video before the
// detector learnt to tell artefacts from objects) passes the compression
// artefacts: several times more blobs than objects, mostly one-frame
// tracks. The command says so, naming the likely cause and the option to try.
TEST(ReconstructWarningsTest, MjpegArtefactsAsBlobsAreFlagged) {
  const fs::path dir = ::swarmtrack::cli_test::ScratchDir("reconstruct", "mjpeg");
  const auto run = [&dir](const std::string& arguments) {
    return ::swarmtrack::cli_test::RunSwarmtrack(arguments, dir);
  };
  const auto quoted = [&dir](const std::string& name) {
    return "\"" + (dir / name).string() + "\"";
  };
  const Output simulated =
      run("simulate --objects 80 --frames 24 --seed 5 --render --out " + quoted("sim"));
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  EncodeMjpeg(dir / "sim/left", dir / "left.avi");
  EncodeMjpeg(dir / "sim/right", dir / "right.avi");
  const std::string rig = " --rig " + quoted("sim/rig.yml");

  const Output lossless = run("reconstruct" + rig + " --left-video " + quoted("sim/left") +
                              " --right-video " + quoted("sim/right") + " --out " +
                              quoted("png_tracks.csv"));
  ASSERT_EQ(lossless.exit_code, 0) << lossless.err;
  EXPECT_EQ(lossless.err.find("warning:"), std::string::npos) << lossless.err;

  const std::string noise_threshold = " --threshold 3";
  const Output mjpeg = run("reconstruct" + rig + " --left-video " + quoted("left.avi") +
                           " --right-video " + quoted("right.avi") + noise_threshold +
                           " --out " + quoted("mjpeg_tracks.csv"));
  ASSERT_EQ(mjpeg.exit_code, 0) << mjpeg.err;  // a warning is not a failure
  EXPECT_NE(mjpeg.err.find("warning: about "), std::string::npos) << mjpeg.err;
  EXPECT_NE(mjpeg.err.find("more blobs per frame in the left camera"), std::string::npos)
      << mjpeg.err;
  EXPECT_NE(mjpeg.err.find("compression artefacts"), std::string::npos) << mjpeg.err;
  EXPECT_NE(mjpeg.err.find("Noise factor"), std::string::npos) << mjpeg.err;
  EXPECT_TRUE(fs::exists(dir / "mjpeg_tracks.csv"));
  // --no-checks keeps the output quiet for scripts that do not want it.
  const Output quiet = run("reconstruct" + rig + " --left-video " + quoted("left.avi") +
                           " --right-video " + quoted("right.avi") + noise_threshold +
                           " --no-checks --out " + quoted("quiet_tracks.csv"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("warning:"), std::string::npos) << quiet.err;
}

}  // namespace
}  // namespace swarmtrack
