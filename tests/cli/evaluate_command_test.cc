#include "tests/cli/cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::swarmtrack::cli_test::Output;
using ::swarmtrack::cli_test::ReadFile;

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / "swarmtrack_cli_evaluate_test";
  fs::create_directories(dir);
  return dir;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path path = TempDir() / name;
  std::ofstream(path) << text;
  return path.string();
}

Output RunEvaluate(const std::string& arguments) {
  return ::swarmtrack::cli_test::RunSwarmtrack("evaluate " + arguments, TempDir());
}

// Two ground-truth objects over 4 frames, far apart.
const char* kTruth =
    "track_id,frame,x,y,z\n"
    "0,0,0.1,0.1,0.1\n0,1,0.12,0.1,0.1\n0,2,0.14,0.1,0.1\n0,3,0.16,0.1,0.1\n"
    "1,0,0.9,0.9,0.9\n1,1,0.88,0.9,0.9\n1,2,0.86,0.9,0.9\n1,3,0.84,0.9,0.9\n";

TEST(EvaluateCommand, PrintsSummaryAndTableAndWritesJson) {
  // Track 5 follows object 0 on frames 0..2 only (correct, incomplete): the
  // truth has 8 frames, the tracks 3: CT 3/8, CP 0/2, PR 1.
  const std::string truth = WriteFile("truth.csv", kTruth);
  const std::string tracks =
      WriteFile("tracks.csv",
                "track_id,frame,x,y,z\n5,0,0.101,0.1,0.1\n5,1,0.121,0.1,0.1\n5,2,0.14,0.1,0.1\n");
  const std::string json_path = (TempDir() / "result.json").string();
  const Output output = RunEvaluate("--truth \"" + truth + "\" --tracks \"" + tracks +
                                    "\" --json \"" + json_path + "\"");
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_NE(output.out.find("CT 0.375 CP 0.000 PR 1.000"), std::string::npos) << output.out;
  EXPECT_NE(output.out.find("L_c 3 / L_g 8"), std::string::npos) << output.out;
  const nlohmann::json json = nlohmann::json::parse(ReadFile(json_path));
  EXPECT_DOUBLE_EQ(json.at("ct").get<double>(), 0.375);
  EXPECT_EQ(json.at("space"), "world");
  EXPECT_EQ(json.at("diagnoses")[0].at("truth_id"), 0);
}

TEST(EvaluateCommand, KappaChangesTheVerdict) {
  // 0.02 off on every frame: false with the default kappa, correct with 0.03.
  const std::string truth = WriteFile("truth_k.csv", kTruth);
  const std::string tracks = WriteFile("tracks_k.csv",
                                       "track_id,frame,x,y,z\n0,0,0.12,0.1,0.1\n0,1,0.14,0.1,0."
                                       "1\n0,2,0.16,0.1,0.1\n0,3,0.18,0.1,0.1\n");
  const std::string base = "--truth \"" + truth + "\" --tracks \"" + tracks + "\"";
  EXPECT_NE(RunEvaluate(base).out.find("CT 0.000"), std::string::npos);
  EXPECT_NE(RunEvaluate(base + " --kappa 0.03").out.find("CT 0.500 CP 0.500"), std::string::npos);
  const Output bad = RunEvaluate(base + " --kappa -1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("kappa must be a positive"), std::string::npos) << bad.err;
}

TEST(EvaluateCommand, MalformedCsvIsAClearError) {
  const std::string truth = WriteFile("truth_m.csv", kTruth);
  const std::string tracks =
      WriteFile("tracks_m.csv", "track_id,frame,x,y,z\n0,0,0.1,0.1,0.1\n0,1,zero,0.1,0.1\n");
  const Output output = RunEvaluate("--truth \"" + truth + "\" --tracks \"" + tracks + "\"");
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("tracks_m.csv:3"), std::string::npos) << output.err;
}

TEST(EvaluateCommand, UnknownColumnIsAClearError) {
  const std::string truth = WriteFile("truth_u.csv", std::string(kTruth));
  const std::string tracks =
      WriteFile("tracks_u.csv", "track_id,frame,x,y,z,speed\n0,0,0.1,0.1,0.1,3\n");
  const Output output = RunEvaluate("--truth \"" + truth + "\" --tracks \"" + tracks + "\"");
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("unknown column 'speed'"), std::string::npos) << output.err;
  EXPECT_NE(output.err.find("tracks_u.csv:1"), std::string::npos) << output.err;
}

TEST(EvaluateCommand, MissingColumnIsAClearError) {
  const std::string truth = WriteFile("truth_c.csv", "track_id,x,y,z\n0,0.1,0.1,0.1\n");
  const std::string tracks = WriteFile("tracks_c.csv", kTruth);
  const Output output = RunEvaluate("--truth \"" + truth + "\" --tracks \"" + tracks + "\"");
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("truth_c.csv"), std::string::npos) << output.err;
  EXPECT_NE(output.err.find("frame"), std::string::npos) << output.err;
}

TEST(EvaluateCommand, DuplicateTruthRowIsAClearError) {
  const std::string truth = WriteFile("truth_d.csv",
                                      "track_id,frame,x,y,z\n0,0,0.1,0.1,0.1\n0,1,0.1,0.1,0.1\n"
                                      "0,1,0.2,0.1,0.1\n");
  const std::string tracks = WriteFile("tracks_d.csv", kTruth);
  const Output output = RunEvaluate("--truth \"" + truth + "\" --tracks \"" + tracks + "\"");
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("truth_d.csv:4"), std::string::npos) << output.err;
  EXPECT_NE(output.err.find("duplicate"), std::string::npos) << output.err;
}

TEST(EvaluateCommand, MissingFileAndMissingOptionExitTwo) {
  const std::string truth = WriteFile("truth_f.csv", kTruth);
  EXPECT_EQ(RunEvaluate("--truth \"" + truth + "\" --tracks /nonexistent/tracks.csv").exit_code, 2);
  EXPECT_EQ(RunEvaluate("--truth \"" + truth + "\"").exit_code, 2);
}

TEST(EvaluateCommand, WorldSpaceOnTracksWithoutPositionsIsAClearError) {
  const std::string truth =
      WriteFile("truth_w.csv", "track_id,frame,left_x,left_y,right_x,right_y\n0,0,10,10,12,10\n");
  const std::string base = "--truth \"" + truth + "\" --tracks \"" + truth + "\"";
  const Output forced = RunEvaluate(base + " --space world");
  EXPECT_EQ(forced.exit_code, 2);
  EXPECT_NE(forced.err.find("no 3D position"), std::string::npos) << forced.err;
  // auto picks the image planes.
  const Output automatic = RunEvaluate(base);
  EXPECT_EQ(automatic.exit_code, 0) << automatic.err;
  EXPECT_NE(automatic.out.find("(image)"), std::string::npos) << automatic.out;
}

}  // namespace
