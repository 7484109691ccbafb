#include "core/calibration/rig_io.h"
#include "core/io/detections.h"
#include "core/project/project.h"
#include "core/simulation/simulator.h"
#include "core/tracks/tracks_csv.h"
#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;
using ::swarmtrack::cli_test::Output;
using ::swarmtrack::cli_test::ReadFile;

// `swarmtrack project init` / `show`, and --project on reconstruct and
// evaluate: the project file is the contract between the GUI and the CLI.
class ProjectCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cli_test::ScratchDir("project",
                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    SimulationOptions options;
    options.num_objects = 10;
    options.frames = 20;
    options.seed = 6;
    const SimulationResult sim = Simulate(options);
    WriteRig(Path("rig.yml"), sim.rig);
    WriteDetectionsCsv(Path("left.csv"), sim.left);
    WriteDetectionsCsv(Path("right.csv"), sim.right);
    WriteTracksCsv(Path("truth.csv"), sim.truth);
  }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Quoted(const std::string& name) const { return "\"" + Path(name) + "\""; }
  Output Run(const std::string& arguments) const {
    return cli_test::RunSwarmtrack(arguments, dir_);
  }
  std::string Init(const std::string& extra) const {
    return "project init --rig " + Quoted("rig.yml") + " --left " + Quoted("left.csv") +
           " --right " + Quoted("right.csv") + " --truth " + Quoted("truth.csv") + " " + extra;
  }

  fs::path dir_;
};

TEST_F(ProjectCommandTest, InitShowReconstructEvaluate) {
  ASSERT_EQ(ReconstructionOptions().epipolar_threshold_px, 5.0);
  ASSERT_EQ(ReconstructionOptions().merged_epipolar_margin_px, 1.5);
  const Output init = Run(
      Init("--merged-epipolar-margin 2.5 --epipolar-threshold 2 --out " + Quoted("p.swarmproj")));
  ASSERT_EQ(init.exit_code, 0) << init.err;
  const Project project = ReadProject(Path("p.swarmproj"));
  EXPECT_EQ(project.reconstruction.joint.merged_epipolar_margin_px, 2.5);
  EXPECT_EQ(project.reconstruction.joint.epipolar_threshold_px, 2.0);
  EXPECT_EQ(project.left_detections, Path("left.csv"));
  EXPECT_TRUE(project.tracks.empty());

  const Output show = Run("project show " + Quoted("p.swarmproj"));
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("reconstruction.joint.merged_epipolar_margin_px = 2.5"),
            std::string::npos)
      << show.out;
  EXPECT_NE(show.out.find("detection.polarity = dark"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("tracks = (none)"), std::string::npos) << show.out;

  // The project's tracks file, named in the project afterwards.
  const Output run = Run("reconstruct --project " + Quoted("p.swarmproj"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(fs::exists(Path("p.tracks.csv"))) << run.out;
  EXPECT_EQ(ReadProject(Path("p.swarmproj")).tracks, Path("p.tracks.csv"));
  const std::string from_project = ReadFile(Path("p.tracks.csv"));

  // The same as the flags given by hand; and a flag overrides the project.
  const std::string inputs = "--rig " + Quoted("rig.yml") + " --left " + Quoted("left.csv") +
                             " --right " + Quoted("right.csv");
  ASSERT_EQ(Run("reconstruct " + inputs +
                " --merged-epipolar-margin 2.5 --epipolar-threshold 2 --out " + Quoted("flags.csv"))
                .exit_code,
            0);
  EXPECT_TRUE(ReadFile(Path("flags.csv")) == from_project);
  ASSERT_EQ(Run("reconstruct " + inputs + " --out " + Quoted("defaults.csv")).exit_code, 0);
  EXPECT_TRUE(ReadFile(Path("defaults.csv")) != from_project);  // the project's options mattered
  ASSERT_EQ(Run("reconstruct --project " + Quoted("p.swarmproj") +
                " --epipolar-threshold 5 --merged-epipolar-margin 1.5 --out " + Quoted("over.csv"))
                .exit_code,
            0);
  EXPECT_TRUE(ReadFile(Path("over.csv")) == ReadFile(Path("defaults.csv")));

  const Output evaluate = Run("evaluate --project " + Quoted("p.swarmproj"));
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.err;
  EXPECT_NE(evaluate.out.find("CT "), std::string::npos) << evaluate.out;
}

// From videos: detect, reconstruct and export all through the project.
TEST_F(ProjectCommandTest, DetectReconstructExportFromAProjectOfVideos) {
  const Output simulate =
      Run("simulate --objects 8 --frames 6 --seed 3 --render --out " + Quoted("sim"));
  ASSERT_EQ(simulate.exit_code, 0) << simulate.err;
  ASSERT_EQ(
      Run("project init --rig " + Quoted("sim/rig.yml") + " --left-video " + Quoted("sim/left") +
          " --right-video " + Quoted("sim/right") + " --min-area 3 --out " + Quoted("v.swarmproj"))
          .exit_code,
      0);
  EXPECT_EQ(ReadProject(Path("v.swarmproj")).detection.min_area, 3);

  const Output detect = Run("detect --project " + Quoted("v.swarmproj"));
  ASSERT_EQ(detect.exit_code, 0) << detect.err;
  const Project detected = ReadProject(Path("v.swarmproj"));
  EXPECT_EQ(detected.left_detections, Path("v.left-detections.csv"));
  EXPECT_EQ(detected.right_detections, Path("v.right-detections.csv"));
  EXPECT_GT(ReadDetectionsCsv(Path("v.left-detections.csv")).TotalCount(), 20);

  ASSERT_EQ(Run("reconstruct --project " + Quoted("v.swarmproj")).exit_code, 0);
  ASSERT_TRUE(fs::exists(Path("v.tracks.csv")));
  const Output json =
      Run("export --project " + Quoted("v.swarmproj") + " --format json --out " + Quoted("v.json"));
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const std::string exported = ReadFile(Path("v.json"));
  EXPECT_NE(exported.find("\"min_area\": 3"), std::string::npos);  // the project's parameters
  EXPECT_NE(exported.find("\"rig\""), std::string::npos);          // and its calibration

  // A project without videos cannot detect, and says so.
  ASSERT_EQ(Run("project init --rig " + Quoted("sim/rig.yml") + " --out " + Quoted("e.swarmproj"))
                .exit_code,
            0);
  const Output no_videos = Run("detect --project " + Quoted("e.swarmproj"));
  EXPECT_EQ(no_videos.exit_code, 2);
  EXPECT_NE(no_videos.err.find("names no videos"), std::string::npos) << no_videos.err;
  const Output no_tracks =
      Run("export --project " + Quoted("e.swarmproj") + " --format csv --out " + Quoted("e.csv"));
  EXPECT_NE(no_tracks.exit_code, 0);
  EXPECT_NE(no_tracks.err.find("e.tracks.csv"), std::string::npos) << no_tracks.err;
}

TEST_F(ProjectCommandTest, BadInputIsRefusedAndNothingIsOverwritten) {
  // A missing file: named, and no project written.
  Output missing =
      Run("project init --rig " + Quoted("nope.yml") + " --out " + Quoted("p.swarmproj"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.yml"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(Path("p.swarmproj")));
  // An invalid option names its flag.
  Output invalid = Run(Init("--configurations 0 --out " + Quoted("p.swarmproj")));
  EXPECT_EQ(invalid.exit_code, 2);
  EXPECT_NE(invalid.err.find("--configurations"), std::string::npos) << invalid.err;
  // An existing project stays unless --force.
  ASSERT_EQ(Run(Init("--out " + Quoted("p.swarmproj"))).exit_code, 0);
  const std::string before = ReadFile(Path("p.swarmproj"));
  Output again = Run(Init("--epipolar-threshold 2 --out " + Quoted("p.swarmproj")));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(ReadFile(Path("p.swarmproj")), before);
  EXPECT_EQ(Run(Init("--epipolar-threshold 2 --force --out " + Quoted("p.swarmproj"))).exit_code,
            0);
  EXPECT_NE(ReadFile(Path("p.swarmproj")), before);
  // A broken project file: located error from every command that reads it.
  std::ofstream(Path("broken.swarmproj")) << "{\"format\": \"swarmtrack-project\",";
  for (const char* command : {"project show", "reconstruct --project", "evaluate --project"}) {
    const Output broken = Run(std::string(command) + " " + Quoted("broken.swarmproj"));
    EXPECT_EQ(broken.exit_code, 2) << command;
    EXPECT_NE(broken.err.find("broken.swarmproj"), std::string::npos) << command << broken.err;
  }
  // A project without detections or videos says what is missing.
  ASSERT_EQ(Run("project init --rig " + Quoted("rig.yml") + " --out " + Quoted("empty.swarmproj"))
                .exit_code,
            0);
  const Output nothing = Run("reconstruct --project " + Quoted("empty.swarmproj"));
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("neither both cameras' detections nor both videos"), std::string::npos)
      << nothing.err;
  const Output no_truth = Run("evaluate --project " + Quoted("empty.swarmproj"));
  EXPECT_EQ(no_truth.exit_code, 2);
  EXPECT_NE(no_truth.err.find("no ground truth"), std::string::npos) << no_truth.err;
  EXPECT_EQ(Run("project frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace swarmtrack
