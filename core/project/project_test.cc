#include "core/project/project.h"

#include "core/base/error.h"
#include "core/calibration/rig_io.h"
#include "core/geometry/protocol_rig.h"
#include "core/project/options_json.h"
#include "core/simulation/simulation_folder.h"
#include "core/simulation/simulator.h"
#include "core/tracks/tracks_csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ProjectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("swarmtrack_project_test_") + info->name() +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  static void WriteText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }

  // A valid project text with one key replaced (or removed when `value` is discarded).
  static std::string Edited(const std::function<void(json&)>& edit) {
    json root = json::parse(R"({
      "format": "swarmtrack-project", "version": 1,
      "inputs": {"left": null, "right": null, "rig": "rig.yml"},
      "tracks": "tracks.csv",
      "detection": {}, "reconstruction": {}
    })");
    edit(root);
    return root.dump(2);
  }

  fs::path dir_;
};

Project FullProject(const fs::path& dir) {
  Project project;
  project.left = {(dir / "data" / "left").string(), 3};
  project.right = {(dir / "data" / "right.mp4").string(), 0};
  project.rig = (dir / "data" / "rig.yml").string();
  project.left_detections = (dir / "data" / "left.csv").string();
  project.right_detections = (dir / "data" / "right.csv").string();
  project.tracks = (dir / "p.tracks.csv").string();
  project.ground_truth = (dir / "data" / "truth.csv").string();
  project.detection.polarity = Polarity::kBrightOnDark;
  project.detection.threshold_mode = ThresholdMode::kAbsolute;
  project.detection.threshold = 17.25;
  project.detection.min_area = 4;
  project.detection.mark_merged = false;
  project.detection.last_frame = 99;
  project.reconstruction.joint.kinetic_model = KineticModel::kImageSmoothMotion;
  project.reconstruction.joint.epipolar_threshold_px = 3.3;
  project.reconstruction.joint.epipolar_weight = 0.1 + 0.2;  // not exactly representable in decimal
  project.reconstruction.joint.num_slots = 77;
  project.reconstruction.joint.blob_sharing = BlobSharing::kMerged;
  project.reconstruction.method = ReconstructionMethod::kTrs;
  project.reconstruction.rt.tracker.max_displacement = 0.05;
  project.reconstruction.trs.max_gap = 4;
  project.current_frame = 42;
  project.selection = {3, 9};
  project.software_version = "0.1.0";
  return project;
}

void ExpectEqual(const Project& a, const Project& b) {
  EXPECT_EQ(a.left.path, b.left.path);
  EXPECT_EQ(a.left.frame_offset, b.left.frame_offset);
  EXPECT_EQ(a.right.path, b.right.path);
  EXPECT_EQ(a.right.frame_offset, b.right.frame_offset);
  EXPECT_EQ(a.rig, b.rig);
  EXPECT_EQ(a.left_detections, b.left_detections);
  EXPECT_EQ(a.right_detections, b.right_detections);
  EXPECT_EQ(a.tracks, b.tracks);
  EXPECT_EQ(a.ground_truth, b.ground_truth);
  EXPECT_EQ(DetectionOptionsTable().ToJson(a.detection),
            DetectionOptionsTable().ToJson(b.detection));
  EXPECT_EQ(ReconstructionRunOptionsTable().ToJson(a.reconstruction),
            ReconstructionRunOptionsTable().ToJson(b.reconstruction));
  EXPECT_EQ(a.current_frame, b.current_frame);
  EXPECT_EQ(a.selection, b.selection);
  EXPECT_EQ(a.software_version, b.software_version);
  EXPECT_EQ(a.recovery_of, b.recovery_of);
}

TEST_F(ProjectTest, WriteThenReadGivesTheSameProject) {
  const Project project = FullProject(dir_);
  WriteProject(Path("p.swarmproj"), project);
  const Project read = ReadProject(Path("p.swarmproj"));
  ExpectEqual(read, project);
  EXPECT_EQ(read.reconstruction.joint.epipolar_weight, 0.1 + 0.2);  // exact, not 0.3
  EXPECT_FALSE(fs::exists(Path("p.swarmproj.tmp0")));
}

TEST_F(ProjectTest, StoresPathsRelativeToTheProjectFile) {
  WriteProject(Path("p.swarmproj"), FullProject(dir_));
  std::ifstream in(Path("p.swarmproj"));
  const json root = json::parse(in);
  EXPECT_EQ(root["inputs"]["rig"], "data/rig.yml");
  EXPECT_EQ(root["inputs"]["left"]["path"], "data/left");
  EXPECT_EQ(root["inputs"]["left"]["frame_offset"], 3);
  EXPECT_EQ(root["tracks"], "p.tracks.csv");
  EXPECT_EQ(root["version"], 1);
  EXPECT_EQ(root["reconstruction"]["method"], "trs");
  EXPECT_EQ(root["reconstruction"]["rt"]["tracker"]["max_displacement"], 0.05);
  EXPECT_EQ(root["detection"]["polarity"], "bright");
  EXPECT_EQ(root["reconstruction"]["joint"].size(), ReconstructionOptionsTable().Keys().size());
  EXPECT_EQ(root["detection"].size(), DetectionOptionsTable().Keys().size());

  // A moved folder resolves to its new place.
  fs::create_directories(dir_ / "moved");
  fs::copy_file(Path("p.swarmproj"), Path("moved/p.swarmproj"));
  const Project moved = ReadProject(Path("moved/p.swarmproj"));
  EXPECT_EQ(moved.rig, (dir_ / "moved" / "data" / "rig.yml").string());
  EXPECT_EQ(moved.tracks, (dir_ / "moved" / "p.tracks.csv").string());
}

TEST_F(ProjectTest, PathsOutsideTheFolderAndAbsolutePathsResolve) {
  Project project;
  project.rig = (dir_ / "data" / "rig.yml").string();
  fs::create_directories(dir_ / "sub" / "deeper");
  WriteProject(Path("sub/deeper/p.swarmproj"), project);
  std::ifstream in(Path("sub/deeper/p.swarmproj"));
  EXPECT_EQ(json::parse(in)["inputs"]["rig"], "../../data/rig.yml");
  EXPECT_EQ(ReadProject(Path("sub/deeper/p.swarmproj")).rig, project.rig);

  WriteText(Path("abs.swarmproj"),
            Edited([](json& root) { root["inputs"]["rig"] = "/abs/rig.yml"; }));
  EXPECT_EQ(ReadProject(Path("abs.swarmproj")).rig, "/abs/rig.yml");
}

TEST_F(ProjectTest, MinimalProjectTakesDefaults) {
  WriteText(Path("min.swarmproj"), Edited([](json&) {}));
  const Project project = ReadProject(Path("min.swarmproj"));
  EXPECT_TRUE(project.left.path.empty());
  EXPECT_EQ(project.rig, Path("rig.yml"));
  EXPECT_EQ(project.tracks, Path("tracks.csv"));
  EXPECT_EQ(project.reconstruction.method, ReconstructionMethod::kJoint);
  EXPECT_EQ(project.current_frame, 0);
  EXPECT_EQ(DetectionOptionsTable().ToJson(project.detection),
            DetectionOptionsTable().ToJson(DetectionOptions()));
}

TEST_F(ProjectTest, NewerFormatIsRefusedWithAClearMessage) {
  WriteText(Path("project.swarmproj"), Edited([](json& root) {
              root["version"] = 3;
              root["inputs"] = "something a newer version understands";
            }));
  try {
    ReadProject(Path("project.swarmproj"));
    FAIL() << "a newer format was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kUnsupportedVersion);
    EXPECT_EQ(error.message(),
              "project.swarmproj was written by a newer SwarmTrack (format 3); this version "
              "reads format 1");
    EXPECT_EQ(error.location().file, Path("project.swarmproj"));
    EXPECT_EQ(error.location().key, "version");
  }
}

TEST_F(ProjectTest, SyntaxErrorNamesTheLine) {
  WriteText(Path("bad.swarmproj"),
            "{\n  \"format\": \"swarmtrack-project\",\n  \"version\": 1,,\n}\n");
  try {
    ReadProject(Path("bad.swarmproj"));
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
    EXPECT_EQ(error.location().file, Path("bad.swarmproj"));
    EXPECT_EQ(error.location().line, 3);
  }
  // nlohmann's out_of_range for a number beyond double (found by tracks_json_fuzzer
  // in the same JSON parser): a located parse error too.
  WriteText(Path("overflow.swarmproj"),
            "{\n  \"format\": \"swarmtrack-project\",\n"
            "  \"version\": -2e83687345\n}\n");
  try {
    ReadProject(Path("overflow.swarmproj"));
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
    EXPECT_EQ(error.location().line, 3);
    EXPECT_NE(error.message().find("number overflow"), std::string::npos) << error.what();
  }
  WriteText(Path("empty.swarmproj"), "");
  EXPECT_THROW(ReadProject(Path("empty.swarmproj")), Error);
  try {
    ReadProject(Path("missing.swarmproj"));
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kFileNotFound);
  }
}

struct BadCase {
  const char* name;
  std::function<void(json&)> edit;
  const char* key;  // expected location key
  ErrorCode code;
};

TEST_F(ProjectTest, BrokenInputsGiveLocatedErrors) {
  const std::vector<BadCase> cases = {
      {"not an object", [](json& r) { r = json::array(); }, "", ErrorCode::kParse},
      {"wrong format name", [](json& r) { r["format"] = "swarmtrack-tracks"; }, "format",
       ErrorCode::kParse},
      {"missing format", [](json& r) { r.erase("format"); }, "format", ErrorCode::kParse},
      {"version is a string", [](json& r) { r["version"] = "1"; }, "version", ErrorCode::kParse},
      {"version 0", [](json& r) { r["version"] = 0; }, "version", ErrorCode::kParse},
      {"missing inputs", [](json& r) { r.erase("inputs"); }, "inputs", ErrorCode::kParse},
      {"inputs not an object", [](json& r) { r["inputs"] = 5; }, "inputs", ErrorCode::kParse},
      {"missing rig", [](json& r) { r["inputs"].erase("rig"); }, "inputs.rig", ErrorCode::kParse},
      {"rig is a number", [](json& r) { r["inputs"]["rig"] = 3; }, "inputs.rig", ErrorCode::kParse},
      {"empty path", [](json& r) { r["tracks"] = ""; }, "tracks", ErrorCode::kParse},
      {"missing tracks", [](json& r) { r.erase("tracks"); }, "tracks", ErrorCode::kParse},
      {"source without path", [](json& r) { r["inputs"]["left"] = json::object(); },
       "inputs.left.path", ErrorCode::kParse},
      {"negative offset",
       [](json& r) {
         r["inputs"]["left"] = {{"path", "l"}, {"frame_offset", -1}};
       },
       "inputs.left.frame_offset", ErrorCode::kParse},
      {"unknown top-level key", [](json& r) { r["trakcs"] = "x.csv"; }, "trakcs",
       ErrorCode::kParse},
      {"unknown input", [](json& r) { r["inputs"]["middle"] = nullptr; }, "inputs.middle",
       ErrorCode::kParse},
      {"unknown parameter",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"num_slot", 3}};
       },
       "reconstruction.joint.num_slot", ErrorCode::kParse},
      {"unknown method options", [](json& r) { r["reconstruction"]["goa"] = json::object(); },
       "reconstruction.goa", ErrorCode::kParse},
      {"parameter of wrong type",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"num_slots", "many"}};
       },
       "reconstruction.joint.num_slots", ErrorCode::kParse},
      {"integer parameter given as a fraction",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"commit_delay", 2.5}};
       },
       "reconstruction.joint.commit_delay", ErrorCode::kParse},
      {"integer given in exponent form",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"num_slots", 1e12}};
       },  // a float
       "reconstruction.joint.num_slots", ErrorCode::kParse},
      {"nested parameter of wrong type",
       [](json& r) {
         r["reconstruction"]["tr"] = {{"tracker", {{"min_observed", "x"}}}};
       },
       "reconstruction.tr.tracker.min_observed", ErrorCode::kParse},
      {"nested table not an object",
       [](json& r) {
         r["reconstruction"]["rt"] = {{"tracker", 3}};
       },
       "reconstruction.rt.tracker", ErrorCode::kParse},
      {"huge integer", [](json& r) { r["detection"]["min_area"] = 5000000000LL; },
       "detection.min_area", ErrorCode::kParse},
      {"boolean given as number", [](json& r) { r["detection"]["mark_merged"] = 1; },
       "detection.mark_merged", ErrorCode::kParse},
      {"unknown kinetic model",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"kinetic_model", "cv"}};
       },
       "reconstruction.joint.kinetic_model", ErrorCode::kParse},
      {"unknown polarity", [](json& r) { r["detection"]["polarity"] = "darker"; },
       "detection.polarity", ErrorCode::kParse},
      {"unknown method", [](json& r) { r["reconstruction"]["method"] = "magic"; },
       "reconstruction.method", ErrorCode::kParse},
      {"detection fails Validate", [](json& r) { r["detection"]["min_area"] = 0; }, "detection",
       ErrorCode::kValidation},
      {"reconstruction fails Validate",
       [](json& r) {
         r["reconstruction"]["joint"] = {{"epipolar_threshold_px", -1}};
       },
       "reconstruction.joint", ErrorCode::kValidation},
      {"baseline fails Validate",
       [](json& r) {
         r["reconstruction"]["trs"] = {{"max_gap", -1}};
       },
       "reconstruction.trs", ErrorCode::kValidation},
      {"detection not an object", [](json& r) { r["detection"] = json::array(); }, "detection",
       ErrorCode::kParse},
      {"negative frame",
       [](json& r) {
         r["view"] = {{"current_frame", -4}};
       },
       "view.current_frame", ErrorCode::kParse},
      {"selection not an array",
       [](json& r) {
         r["view"] = {{"selection", 3}};
       },
       "view.selection", ErrorCode::kParse},
      {"selection of strings",
       [](json& r) {
         r["view"] = {{"selection", {"a"}}};
       },
       "view.selection[0]", ErrorCode::kParse},
  };
  for (const BadCase& bad : cases) {
    SCOPED_TRACE(bad.name);
    WriteText(Path("bad.swarmproj"), Edited(bad.edit));
    try {
      ReadProject(Path("bad.swarmproj"));
      ADD_FAILURE() << "accepted: " << bad.name;
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), bad.code) << error.what();
      EXPECT_EQ(error.location().key, bad.key) << error.what();
      EXPECT_EQ(error.location().file, Path("bad.swarmproj"));
      EXPECT_FALSE(error.message().empty());
    }
  }
}

TEST_F(ProjectTest, ValidationMessageNamesTheProblem) {
  WriteText(Path("bad.swarmproj"), Edited([](json& r) { r["detection"]["min_area"] = 0; }));
  try {
    ReadProject(Path("bad.swarmproj"));
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("minimum area"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("bad.swarmproj"), std::string::npos);
  }
}

TEST_F(ProjectTest, WritingInvalidOptionsIsRefused) {
  Project project;
  project.reconstruction.joint.num_assignments = 0;
  EXPECT_THROW(ProjectToJsonText(project, Path("p.swarmproj")), Error);
  EXPECT_THROW(WriteProject(Path("p.swarmproj"), project), Error);
  EXPECT_FALSE(fs::exists(Path("p.swarmproj")));
}

TEST_F(ProjectTest, EveryOptionFieldRoundTrips) {
  // Changing any one field in the JSON changes what is read back to exactly that value.
  const json defaults = json::parse(ReconstructionOptionsTable().ToJson({}).dump());
  for (const std::string& key : ReconstructionOptionsTable().Keys()) {
    SCOPED_TRACE(key);
    json object = defaults;
    json& value = object[key];
    if (value.is_number_integer()) {
      value = value.get<int>() + 1;
    } else if (value.is_number()) {
      value = value.get<double>() * 1.5 + 0.125;
    } else if (value.is_string()) {
      value = key == "kinetic_model" ? "imnn" : "none";
    }
    const ReconstructionOptions read = ReconstructionOptionsTable().FromJson(object, "f", "r");
    EXPECT_EQ(json::parse(ReconstructionOptionsTable().ToJson(read).dump()), object);
  }
  const json detection_defaults = json::parse(DetectionOptionsTable().ToJson({}).dump());
  for (const std::string& key : DetectionOptionsTable().Keys()) {
    SCOPED_TRACE(key);
    json object = detection_defaults;
    json& value = object[key];
    if (value.is_boolean()) {
      value = !value.get<bool>();
    } else if (value.is_number_integer()) {
      value = key == "last_frame" ? 10 : value.get<int>() + 1;
    } else if (value.is_number()) {
      value = value.get<double>() + 0.5;
    } else if (key == "polarity") {
      value = "bright";
    } else if (key == "bad_frames") {
      value = "skip";
    } else {
      value = "absolute";
    }
    const DetectionOptions read = DetectionOptionsTable().FromJson(object, "f", "d");
    EXPECT_EQ(json::parse(DetectionOptionsTable().ToJson(read).dump()), object);
  }
}

// The simulation folder that WriteSimulationFolder writes opens as a project
// through LoadProjectData, with and without rendered frames.
TEST_F(ProjectTest, SimulationFolderOpensAsAProject) {
  SimulationOptions options;
  options.num_objects = 6;
  options.frames = 4;
  options.seed = 2;
  const SimulationResult sim = Simulate(options);
  const std::string plain = (dir_ / "plain").string();
  ASSERT_EQ(WriteSimulationFolder(plain, sim, options), RunStatus::kSuccess);
  Project project = ProjectFromSimulationFolder(plain);
  EXPECT_TRUE(project.left.path.empty());  // no frames rendered
  ProjectData data = LoadProjectData(project);
  ASSERT_TRUE(data.rig && data.left_detections && data.right_detections && data.tracks &&
              data.ground_truth);
  EXPECT_EQ(data.left_detections->TotalCount(), sim.left.TotalCount());
  EXPECT_EQ(*data.ground_truth, sim.truth);
  EXPECT_EQ(*data.tracks, sim.truth);  // the truth stands as the tracks
  EXPECT_FALSE(data.rig_mismatch);

  options.render = true;
  const std::string rendered = (dir_ / "rendered").string();
  ASSERT_EQ(WriteSimulationFolder(rendered, sim, options), RunStatus::kSuccess);
  project = ProjectFromSimulationFolder(rendered);
  EXPECT_EQ(project.left.path, (fs::path(rendered) / "left").string());
  data = LoadProjectData(project);
  ASSERT_TRUE(data.left && data.right);
  EXPECT_EQ(data.left->FrameCount(), 4);
  EXPECT_FALSE(data.rig_mismatch);

  // A folder without its files: the reader's located error.
  fs::remove(fs::path(plain) / "right.csv");
  try {
    LoadProjectData(ProjectFromSimulationFolder(plain));
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("right.csv"), std::string::npos) << error.what();
  }
}

TEST_F(ProjectTest, NestedDefaultsComeFromTheEnclosingStruct) {
  // TrOptions tracks on the image plane: a partial "tracker" keeps those defaults.
  const json object = json::parse(R"({"tr": {"tracker": {"max_cost": 0.25}}})");
  const ReconstructionRunOptions read = ReconstructionRunOptionsTable().FromJson(object, "f", "r");
  EXPECT_EQ(read.tr.tracker.max_cost, 0.25);
  EXPECT_EQ(read.tr.tracker.max_displacement, ImagePlaneGoaOptions().max_displacement);
  EXPECT_NE(ImagePlaneGoaOptions().max_displacement, GoaOptions().max_displacement);
}

// Track 5 with one 3D point at frame 2.
TrackSet OnePointTrack() {
  TrackSet tracks;
  Track track;
  track.id = 5;
  TrackPoint point;
  point.frame = 2;
  point.position = Eigen::Vector3d(0.5, 0.5, 0.5);
  track.points.push_back(point);
  tracks.Add(track);
  return tracks;
}

TEST_F(ProjectTest, LoadProjectDataReadsEverythingOrNothing) {
  const StereoRig rig = MakeProtocolRig();
  WriteRig(Path("data/rig.yml"), rig);
  const TrackSet tracks = OnePointTrack();
  WriteTracksCsv(Path("data/tracks.csv"), tracks);

  Project project;
  project.rig = Path("data/rig.yml");
  project.tracks = Path("data/tracks.csv");
  const ProjectData data = LoadProjectData(project);
  ASSERT_TRUE(data.rig && data.tracks);
  EXPECT_EQ(*data.tracks, tracks);
  EXPECT_EQ(data.rig->left.width, rig.left.width);
  EXPECT_FALSE(data.left || data.ground_truth || data.left_detections);

  project.ground_truth = Path("data/missing.csv");
  try {
    LoadProjectData(project);
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.csv"), std::string::npos) << error.what();
  }

  // Images that do not match the rig are read all the same, with the
  // mismatch reported (the GUI opens such a project read-only).
  project.ground_truth.clear();
  fs::create_directories(dir_ / "data" / "left");
  cv::imwrite(Path("data/left/000000.png"), cv::Mat(16, 24, CV_8U, cv::Scalar(200)));
  project.left.path = Path("data/left");
  const ProjectData mismatched = LoadProjectData(project);
  ASSERT_TRUE(mismatched.left && mismatched.tracks);
  ASSERT_TRUE(mismatched.rig_mismatch.has_value());
  EXPECT_EQ(mismatched.rig_mismatch->code(), ErrorCode::kValidation);
  EXPECT_EQ(mismatched.rig_mismatch->location().file, Path("data/rig.yml"));
  const std::string& message = mismatched.rig_mismatch->message();
  EXPECT_NE(message.find("24x16"), std::string::npos) << message;
  EXPECT_NE(message.find(Path("data/left")), std::string::npos) << message;
  EXPECT_FALSE(data.rig_mismatch.has_value()) << "no sources, nothing to mismatch";
}

TEST_F(ProjectTest, SaveProjectDataMirrorsLoadProjectData) {
  const StereoRig rig = MakeProtocolRig();
  WriteRig(Path("data/rig.yml"), rig);
  const TrackSet tracks = OnePointTrack();
  DetectionSequence left;
  left.frames.resize(3);
  left.frames[1].push_back(Detection{10.5, 20.25, 4.0, 0.5, false});
  DetectionSequence right = left;

  // The rig's file exists and is referred to; the rest is only in memory and
  // goes beside the project; the ground-truth path whose data is gone is dropped.
  Project project;
  project.rig = Path("data/rig.yml");
  project.ground_truth = Path("data/old-truth.csv");
  project.reconstruction.joint.merged_epipolar_margin_px = 2.5;
  project.current_frame = 1;
  ProjectDataToSave data;
  data.rig = &rig;
  data.left_detections = &left;
  data.right_detections = &right;
  data.tracks = &tracks;
  const std::string file = Path("p.swarmproj");
  const Project saved = SaveProjectData(file, project, data);
  EXPECT_EQ(saved.rig, Path("data/rig.yml"));
  EXPECT_EQ(saved.left_detections, ProjectSidecarPath(file, ProjectSidecar::kLeftDetections));
  EXPECT_EQ(saved.left_detections, Path("p.left-detections.csv"));
  EXPECT_EQ(saved.tracks, Path("p.tracks.csv"));
  EXPECT_TRUE(saved.ground_truth.empty());

  const Project read = ReadProject(file);
  EXPECT_EQ(read.reconstruction.joint.merged_epipolar_margin_px, 2.5);
  EXPECT_EQ(read.current_frame, 1);
  const ProjectData loaded = LoadProjectData(read);
  ASSERT_TRUE(loaded.rig && loaded.tracks && loaded.left_detections && loaded.right_detections);
  EXPECT_EQ(*loaded.tracks, tracks);
  // Trailing empty frames have no rows in a detections file.
  ASSERT_GE(loaded.left_detections->frames.size(), 2u);
  ASSERT_EQ(loaded.left_detections->frames[1].size(), 1u);
  EXPECT_EQ(loaded.left_detections->frames[1][0].x, 10.5);
  EXPECT_EQ(loaded.left_detections->frames[1][0].y, 20.25);
  EXPECT_FALSE(loaded.ground_truth.has_value());

  // A rig only in memory is written beside the project.
  project.rig.clear();
  EXPECT_EQ(SaveProjectData(file, project, data).rig, Path("p.rig.yml"));
  EXPECT_EQ(ReadRig(Path("p.rig.yml")).left.width, rig.left.width);

  // All or nothing: invalid options leave the project and its data files as they were.
  const std::string tracks_before = [&] {
    std::ifstream in(Path("p.tracks.csv"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const Project before = ReadProject(file);
  project.detection.min_area = -1;
  TrackSet other;
  data.tracks = &other;
  EXPECT_THROW(SaveProjectData(file, project, data), Error);
  std::ifstream in(Path("p.tracks.csv"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), tracks_before);
  EXPECT_EQ(ProjectToJsonText(ReadProject(file), file), ProjectToJsonText(before, file));
}

}  // namespace
}  // namespace swarmtrack
