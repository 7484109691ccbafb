// Faults injected into the commands that write files or read frames: a full
// disk (the file size limit fails write() half-way, as ENOSPC would), an
// output folder that is a regular file, corrupt and missing frames, and
// out-of-range parameters.
#include "core/calibration/rig_io.h"
#include "core/detection/synthetic_blobs.h"
#include "core/io/detections.h"
#include "core/simulation/simulator.h"
#include "core/tracks/tracks_csv.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;
using cli_test::Output;
using cli_test::ReadFile;

std::string Quote(const fs::path& path) { return "\"" + path.string() + "\""; }

std::vector<std::string> FolderEntries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class FaultInjectionTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(dir_); }
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = cli_test::ScratchDir("fault_injection", info->name());
    SimulationOptions options;
    options.num_objects = 20;
    options.frames = 30;
    options.seed = 7;
    const SimulationResult sim = Simulate(options);
    WriteRig((dir_ / "rig.yml").string(), sim.rig);
    WriteDetectionsCsv((dir_ / "left.csv").string(), sim.left);
    WriteDetectionsCsv((dir_ / "right.csv").string(), sim.right);
    WriteTracksCsv((dir_ / "truth.csv").string(), sim.truth);
    // What every failed write must leave untouched.
    out_dir_ = dir_ / "out";
    fs::create_directories(out_dir_);
    std::ofstream(out_dir_ / "previous.csv") << "the previous file, byte for byte\n";
  }

  std::string Inputs() const {
    return "--rig " + Quote(dir_ / "rig.yml") + " --left " + Quote(dir_ / "left.csv") +
           " --right " + Quote(dir_ / "right.csv");
  }

  Output Run(const std::string& arguments) { return cli_test::RunSwarmtrack(arguments, dir_); }
  Output RunLimited(const std::string& arguments, long bytes) {
    return cli_test::RunSwarmtrackWithFileSizeLimit(arguments, dir_, bytes);
  }

  // The output folder holds only the previous file, unchanged.
  void ExpectPreviousFileIntact() const {
    EXPECT_EQ(ReadFile(out_dir_ / "previous.csv"), "the previous file, byte for byte\n");
    EXPECT_EQ(FolderEntries(out_dir_), std::vector<std::string>{"previous.csv"});
  }

  // `count` synthetic frames as <name>/img_<k>.png.
  fs::path WriteFrames(const std::string& name, int count, uint64_t seed, int blobs = 12) {
    SyntheticFrameOptions options;
    options.size = {160, 120};
    options.blob_count = blobs;
    const auto frames = RenderSyntheticSequence(options, count, seed);
    fs::create_directories(dir_ / name);
    for (int k = 0; k < count; ++k) {
      char file[32];
      std::snprintf(file, sizeof(file), "img_%d.png", k);
      EXPECT_TRUE(cv::imwrite((dir_ / name / file).string(), frames[k].image));
    }
    return dir_ / name;
  }

  fs::path dir_;
  fs::path out_dir_;
};

TEST_F(FaultInjectionTest, ReconstructOnAFullDiskKeepsThePreviousTracks) {
  const fs::path out = out_dir_ / "previous.csv";
  const Output output = RunLimited("reconstruct " + Inputs() + " --out " + Quote(out), 4096);
  EXPECT_EQ(output.exit_code, 1) << output.err;
  EXPECT_NE(output.err.find(out.string() + ": writing the file failed: File too large"),
            std::string::npos)
      << output.err;
  ExpectPreviousFileIntact();
}

TEST_F(FaultInjectionTest, OutputFolderThatIsAFileIsNamed) {
  const fs::path out = out_dir_ / "previous.csv" / "tracks.csv";
  const Output output = Run("reconstruct " + Inputs() + " --out " + Quote(out));
  EXPECT_EQ(output.exit_code, 1);
  EXPECT_NE(output.err.find(out.string() + ": cannot create a file in its folder: Not a directory"),
            std::string::npos)
      << output.err;
  ExpectPreviousFileIntact();

  const Output exported =
      Run("export --tracks " + Quote(dir_ / "truth.csv") + " --format json --out " +
          Quote(out_dir_ / "previous.csv" / "t.json"));
  EXPECT_EQ(exported.exit_code, 1);
  EXPECT_NE(exported.err.find("t.json: cannot create a file in its folder: Not a directory"),
            std::string::npos)
      << exported.err;
  ExpectPreviousFileIntact();
}

TEST_F(FaultInjectionTest, ExportOnAFullDiskKeepsThePreviousFile) {
  for (const std::string format : {"csv", "xyzpts", "xypts", "json"}) {
    const fs::path out = out_dir_ / "previous.csv";
    const Output output =
        RunLimited("export --tracks " + Quote(dir_ / "truth.csv") + " --rig " +
                       Quote(dir_ / "rig.yml") + " --format " + format + " --out " + Quote(out),
                   2048);
    EXPECT_EQ(output.exit_code, 1) << format << ": " << output.err;
    // DLTdv8's formats take the name as a prefix of their file set.
    const fs::path written =
        format == "xyzpts" || format == "xypts" ? out_dir_ / ("previous_" + format + ".csv") : out;
    EXPECT_NE(output.err.find(written.string() + ": writing the file failed: File too large"),
              std::string::npos)
        << format << ": " << output.err;
    ExpectPreviousFileIntact();
  }
}

TEST_F(FaultInjectionTest, DetectOnAFullDiskKeepsThePreviousDetections) {
  const fs::path left = WriteFrames("left", 6, 1);
  const fs::path right = WriteFrames("right", 6, 2);
  const std::string previous = "frame,x,y\n0,1,2\n";
  std::ofstream(out_dir_ / "left.csv") << previous;
  fs::remove(out_dir_ / "previous.csv");
  const Output output = RunLimited("detect --left " + Quote(left) + " --right " + Quote(right) +
                                       " --threshold 30 --out " + Quote(out_dir_),
                                   1024);
  EXPECT_EQ(output.exit_code, 1) << output.err;
  EXPECT_NE(output.err.find((out_dir_ / "left.csv").string() +
                            ": writing the file failed: File too large"),
            std::string::npos)
      << output.err;
  EXPECT_EQ(ReadFile(out_dir_ / "left.csv"), previous);
  EXPECT_EQ(FolderEntries(out_dir_), std::vector<std::string>{"left.csv"});
}

// The two detection files are replaced together: when right.csv (many
// blobs) does not fit and left.csv (few blobs) did, left.csv is put back.
TEST_F(FaultInjectionTest, DetectReplacesBothFilesOrNeither) {
  const fs::path left = WriteFrames("left", 6, 1, 3);
  const fs::path right = WriteFrames("right", 6, 2, 40);
  fs::remove(out_dir_ / "previous.csv");
  const std::string previous_left = "frame,x,y\n0,1,2\n";
  const std::string previous_right = "frame,x,y\n0,3,4\n";
  std::ofstream(out_dir_ / "left.csv") << previous_left;
  std::ofstream(out_dir_ / "right.csv") << previous_right;
  const Output output = RunLimited("detect --left " + Quote(left) + " --right " + Quote(right) +
                                       " --threshold 30 --out " + Quote(out_dir_),
                                   4096);
  EXPECT_EQ(output.exit_code, 1) << output.err;
  EXPECT_NE(output.err.find((out_dir_ / "right.csv").string() +
                            ": writing the file failed: File too large"),
            std::string::npos)
      << output.err;
  EXPECT_EQ(ReadFile(out_dir_ / "left.csv"), previous_left);
  EXPECT_EQ(ReadFile(out_dir_ / "right.csv"), previous_right);
  EXPECT_EQ(FolderEntries(out_dir_), (std::vector<std::string>{"left.csv", "right.csv"}));
  // Without the limit both are written.
  ASSERT_EQ(Run("detect --left " + Quote(left) + " --right " + Quote(right) +
                " --threshold 30 --out " + Quote(out_dir_))
                .exit_code,
            0);
  EXPECT_NE(ReadFile(out_dir_ / "left.csv"), previous_left);
  EXPECT_GT(fs::file_size(out_dir_ / "right.csv"), 4096u)
      << "right.csv must be the file that fails";
  EXPECT_LT(fs::file_size(out_dir_ / "left.csv"), 4096u) << "left.csv must fit";
}

TEST_F(FaultInjectionTest, CorruptFramesFailByDefaultAndAreSkippedOnRequest) {
  const fs::path left = WriteFrames("left", 8, 3);
  const fs::path right = WriteFrames("right", 8, 4);
  // Left frame 3 is cut half-way, right frame 5 is garbage.
  fs::resize_file(left / "img_3.png", fs::file_size(left / "img_3.png") / 2);
  std::ofstream(right / "img_5.png", std::ios::trunc | std::ios::binary) << "not a PNG at all";
  const std::string inputs = "detect --left " + Quote(left) + " --right " + Quote(right) +
                             " --threshold 30 --out " + Quote(out_dir_);

  const Output failed = Run(inputs);
  EXPECT_EQ(failed.exit_code, 2) << failed.err;
  EXPECT_NE(failed.err.find(left.string()), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("frame 3 (image 'img_3.png')"), std::string::npos) << failed.err;
  ExpectPreviousFileIntact();

  const Output skipped = Run(inputs + " --bad-frames skip");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_NE(skipped.err.find("warning: skipped " + left.string()), std::string::npos)
      << skipped.err;
  EXPECT_NE(skipped.err.find("frame 3 (image 'img_3.png')"), std::string::npos) << skipped.err;
  EXPECT_NE(skipped.err.find("frame 5 (image 'img_5.png')"), std::string::npos) << skipped.err;
  const DetectionSequence left_detections = ReadDetectionsCsv((out_dir_ / "left.csv").string());
  const DetectionSequence right_detections = ReadDetectionsCsv((out_dir_ / "right.csv").string());
  ASSERT_EQ(left_detections.frames.size(), 8u);
  ASSERT_EQ(right_detections.frames.size(), 8u);
  for (int frame = 0; frame < 8; ++frame) {
    EXPECT_EQ(left_detections.frames[frame].empty(), frame == 3) << frame;
    EXPECT_EQ(right_detections.frames[frame].empty(), frame == 5) << frame;
  }
}

TEST_F(FaultInjectionTest, ReconstructFromCorruptFramesNamesTheFrame) {
  const fs::path left = WriteFrames("left", 8, 5);
  const fs::path right = WriteFrames("right", 8, 6);
  std::ofstream(left / "img_4.png", std::ios::trunc | std::ios::binary) << "garbage";
  const std::string rig = Quote(dir_ / "vrig.yml");
  {
    // A rig whose cameras have the frames' size.
    StereoRig video_rig = ReadRig((dir_ / "rig.yml").string());
    video_rig.left.width = video_rig.right.width = 160;
    video_rig.left.height = video_rig.right.height = 120;
    WriteRig((dir_ / "vrig.yml").string(), video_rig);
  }
  const std::string inputs = "reconstruct --rig " + rig + " --left-video " + Quote(left) +
                             " --right-video " + Quote(right) + " --threshold 30 --out " +
                             Quote(out_dir_ / "tracks.csv");
  const Output failed = Run(inputs);
  EXPECT_EQ(failed.exit_code, 2) << failed.err;
  EXPECT_NE(failed.err.find("frame 4 (image 'img_4.png')"), std::string::npos) << failed.err;
  ExpectPreviousFileIntact();

  const Output skipped = Run(inputs + " --bad-frames skip");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_NE(skipped.err.find("warning: skipped"), std::string::npos) << skipped.err;
  EXPECT_NO_THROW(ReadTracksCsv((out_dir_ / "tracks.csv").string()));
}

// A video whose data ends early while its header still gives the full
// length: every lost frame fails at once (no re-decoding per frame), the
// default run names the file and frame, and skip warns and finishes.
TEST_F(FaultInjectionTest, VideoThatEndsEarly) {
  const fs::path frames = WriteFrames("frames", 40, 8);
  const std::vector<fs::path> videos = {dir_ / "left.avi", dir_ / "right.avi"};
  for (const fs::path& video : videos) {
    cv::VideoWriter writer(video.string(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 25, cv::Size(160, 120),
                           false);
    ASSERT_TRUE(writer.isOpened());
    for (int k = 0; k < 40; ++k) {
      writer.write(cv::imread((frames / ("img_" + std::to_string(k) + ".png")).string(),
                              cv::IMREAD_GRAYSCALE));
    }
  }
  fs::resize_file(videos[0], fs::file_size(videos[0]) / 2);
  const std::string inputs = "detect --left " + Quote(videos[0]) + " --right " + Quote(videos[1]) +
                             " --threshold 30 --out " + Quote(out_dir_);
  const Output failed = Run(inputs);
  EXPECT_EQ(failed.exit_code, 2) << failed.err;
  EXPECT_NE(failed.err.find(videos[0].string()), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("although its header says 40 frames"), std::string::npos) << failed.err;
  ExpectPreviousFileIntact();

  const Output skipped = Run(inputs + " --bad-frames skip");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_NE(skipped.err.find("more unreadable frames"), std::string::npos) << skipped.err;
  const DetectionSequence left = ReadDetectionsCsv((out_dir_ / "left.csv").string());
  const DetectionSequence right = ReadDetectionsCsv((out_dir_ / "right.csv").string());
  // The left rows stop where its data ends; the right camera has all 40 frames.
  EXPECT_GT(left.frames.size(), 5u);
  EXPECT_LT(left.frames.size(), 40u);
  EXPECT_EQ(right.frames.size(), 40u);
  EXPECT_NE(skipped.err.find("in all)"), std::string::npos) << skipped.err;
}

// Views so dense that each blob has many candidate partners (here forced by
// a huge epipolar gate) finish, with a warning that the result is unreliable.
TEST_F(FaultInjectionTest, DenseViewsAreWarnedAbout) {
  const std::string out = " --out " + Quote(out_dir_ / "tracks.csv") + " --stats";
  const Output normal = Run("reconstruct " + Inputs() + out);
  ASSERT_EQ(normal.exit_code, 0) << normal.err;
  EXPECT_EQ(normal.err.find("warning:"), std::string::npos) << normal.err;
  EXPECT_NE(normal.out.find("pairings_per_blob "), std::string::npos);
  const Output dense = Run("reconstruct " + Inputs() + out + " --epipolar-threshold 2000");
  ASSERT_EQ(dense.exit_code, 0) << dense.err;
  EXPECT_NE(dense.err.find("right blobs within the epipolar gate (2000.0 px) on average: the "
                           "matching is ambiguous"),
            std::string::npos)
      << dense.err;
}

TEST_F(FaultInjectionTest, OutOfRangeParametersNameTheirOption) {
  const std::string out = " --out " + Quote(out_dir_ / "tracks.csv");
  const std::vector<std::pair<std::string, std::string>> reconstruct = {
      {"--epipolar-threshold 0", "--epipolar-threshold: epipolar_threshold_px"},
      {"--assignments 0", "--assignments: num_assignments"},
      {"--recompositions 0", "--recompositions: num_recompositions"},
      {"--configurations 0", "--configurations: num_configurations"},
      {"--commit-delay 0", "--commit-delay: commit_delay"},
      {"--slots -1", "--slots: num_slots"},
      {"--estimation-frames 1", "--estimation-frames: estimation_frames"},
      {"--threads -2", "--threads: num_threads"},
  };
  for (const auto& [option, message] : reconstruct) {
    const Output output = Run("reconstruct " + Inputs() + out + " " + option);
    EXPECT_EQ(output.exit_code, 2) << option;
    EXPECT_NE(output.err.find("swarmtrack reconstruct: " + message), std::string::npos)
        << option << ": " << output.err;
  }
  const fs::path left = WriteFrames("left", 3, 1);
  const std::vector<std::pair<std::string, std::string>> detect = {
      {"--background-frames 0", "--background-frames: background frames"},
      {"--min-area 0", "--min-area: the minimum area"},
      {"--noise-factor 0", "--noise-factor: the noise factor"},
      {"--threshold -4", "--threshold: the absolute threshold"},
      {"--first 5 --last 2", "--first, --last: the last frame"},
  };
  for (const auto& [option, message] : detect) {
    const Output output = Run("detect --left " + Quote(left) + " --right " + Quote(left) +
                              " --out " + Quote(out_dir_) + " " + option);
    EXPECT_EQ(output.exit_code, 2) << option;
    EXPECT_NE(output.err.find("swarmtrack detect: " + message), std::string::npos)
        << option << ": " << output.err;
  }
  const std::vector<std::pair<std::string, std::string>> simulate = {
      {"--objects 0", "--objects: objects must be in [1, "},
      {"--frames 0", "--frames: frames must be in [1, "},
  };
  for (const auto& [option, message] : simulate) {
    const Output output = Run("simulate --out " + Quote(dir_ / "sim") + " " + option);
    EXPECT_EQ(output.exit_code, 2) << option;
    EXPECT_NE(output.err.find("swarmtrack simulate: " + message), std::string::npos)
        << option << ": " << output.err;
  }
  const Output evaluate = Run("evaluate --truth " + Quote(dir_ / "truth.csv") + " --tracks " +
                              Quote(dir_ / "truth.csv") + " --kappa 0");
  EXPECT_EQ(evaluate.exit_code, 2);
  EXPECT_NE(evaluate.err.find("swarmtrack evaluate: --kappa: kappa must be"), std::string::npos)
      << evaluate.err;
  ExpectPreviousFileIntact();
}

}  // namespace
}  // namespace swarmtrack
