#include "core/tracks/track_export.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"
#include "core/io/csv.h"
#include "core/tracks/dltdv_io.h"
#include "core/tracks/tracks_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "swarmtrack_track_export_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path) << text;
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TrackPoint Point(const StereoRig& rig, FrameIndex frame, const Eigen::Vector3d& position,
                 uint8_t flags = 0) {
  TrackPoint point;
  point.frame = frame;
  point.position = position;
  point.left = rig.left.Project(position);
  point.right = rig.right.Project(position);
  point.flags = flags;
  return point;
}

class TrackExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_ = MakeProtocolRig();
    Track a{3, "fly, big", {}};
    for (FrameIndex f : {1, 2, 3, 6}) {
      a.points.push_back(Point(rig_, f, Eigen::Vector3d(0.3 + 0.01 * f, 0.4, 0.5 - 0.02 * f),
                               f == 2 ? kFlagVerified : 0));
    }
    a.points[0].left_index = 4;
    a.points[1].flags |= kFlagManual;
    Track b{8, "", {}};
    for (FrameIndex f = 0; f < 5; ++f) {
      b.points.push_back(Point(rig_, f, Eigen::Vector3d(0.7, 0.6 - 0.03 * f, 0.45), kFlagVerified));
    }
    tracks_.Add(a);
    tracks_.Add(b);
    metadata_.software_version = "0.1.0";
    metadata_.units = "m";
    metadata_.rig = rig_;
    metadata_.parameters = {{"eps_k", 0.05}, {"model", "SM"}};
  }

  // Tracks as DLTdv keeps them: ids 0.. in column order, no label, flags or indices.
  TrackSet AsDltdv(const TrackSet& tracks) const {
    TrackSet result;
    TrackId id = 0;
    for (const Track& track : tracks.tracks()) {
      Track copy{id++, "", track.points};
      for (TrackPoint& point : copy.points) {
        point.flags = 0;
        point.left_index = point.right_index = -1;
      }
      result.Add(copy);
    }
    return result;
  }

  // Expects `request` to throw `code` at `line` with `words` in the message.
  void ExpectImportError(const std::string& path, TracksFormat format, ErrorCode code, int line,
                         const std::string& words) {
    TrackSet target = tracks_;
    try {
      target = ImportTracks(path, format, &rig_);
      ADD_FAILURE() << "importing " << path << " must fail";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), code) << error.what();
      EXPECT_EQ(error.location().line, line) << error.what();
      EXPECT_EQ(error.location().file, path);
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
    EXPECT_EQ(target, tracks_) << "a failed import must leave the target unchanged";
  }

  StereoRig rig_;
  TrackSet tracks_;
  TracksMetadata metadata_;
};

TEST_F(TrackExportTest, CsvRoundTripWithSelections) {
  const std::string path = TempPath("all.csv");
  ExportTracks(path, TracksFormat::kCsv, tracks_, {}, metadata_);
  EXPECT_EQ(ImportTracks(path, TracksFormat::kCsv, nullptr), tracks_);

  ExportTracks(path, TracksFormat::kCsv, tracks_, TrackSelection::Parse("ids:8"), metadata_);
  const TrackSet only8 = ImportTracks(path, TracksFormat::kCsv, nullptr);
  ASSERT_EQ(only8.size(), 1u);
  EXPECT_EQ(only8.tracks()[0], *tracks_.Find(8));

  ExportTracks(path, TracksFormat::kCsv, tracks_, TrackSelection::Parse("verified"), metadata_);
  const TrackSet verified = ImportTracks(path, TracksFormat::kCsv, nullptr);
  ASSERT_EQ(verified.size(), 2u);
  EXPECT_EQ(verified.Find(3)->size(), 1u);
  EXPECT_EQ(verified.Find(3)->points[0], tracks_.Find(3)->points[1]);
  EXPECT_EQ(*verified.Find(8), *tracks_.Find(8));
}

TEST_F(TrackExportTest, SelectionParsingAndErrors) {
  EXPECT_EQ(TrackSelection::Parse("all").kind, TrackSelection::Kind::kAll);
  EXPECT_EQ(TrackSelection::Parse("ids:1,2,30").ids, (std::vector<TrackId>{1, 2, 30}));
  for (const char* bad : {"ids:", "ids:1,,2", "ids:-1", "ids:x", "some", ""}) {
    EXPECT_THROW(TrackSelection::Parse(bad), Error) << bad;
  }
  EXPECT_THROW(SelectTracks(tracks_, TrackSelection::Parse("ids:3,4")), Error);
}

TEST_F(TrackExportTest, XyptsFollowsTheDltdvLayoutAndRoundTrips) {
  const std::string path = TempPath("tracks_xypts.csv");
  ExportTracks(path, TracksFormat::kXypts, tracks_, {}, metadata_);
  std::istringstream text(ReadText(path));
  std::string header, row0;
  std::getline(text, header);
  std::getline(text, row0);
  EXPECT_EQ(header,
            "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,pt2_cam1_X,pt2_cam1_Y,pt2_cam2_X,"
            "pt2_cam2_Y");
  // Frame 0: track 3 is absent, track 8 present; y counts up from the bottom.
  const TrackPoint& p = tracks_.Find(8)->points[0];
  EXPECT_EQ(row0, "NaN,NaN,NaN,NaN," + FormatDouble(p.left.x()) + "," +
                      FormatDouble(800 - p.left.y()) + "," + FormatDouble(p.right.x()) + "," +
                      FormatDouble(800 - p.right.y()));
  int rows = 0;
  for (std::string line; std::getline(text, line);) ++rows;
  EXPECT_EQ(rows, 6);  // frames 1..6

  const TrackSet imported = ImportTracks(path, TracksFormat::kXypts, &rig_);
  const TrackSet expected = AsDltdv(tracks_);
  ASSERT_EQ(imported.size(), expected.size());
  for (size_t k = 0; k < imported.size(); ++k) {
    const Track& got = imported.tracks()[k];
    const Track& want = expected.tracks()[k];
    EXPECT_EQ(got.id, want.id);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got.points[i].frame, want.points[i].frame);
      EXPECT_LT((got.points[i].left - want.points[i].left).norm(), 1e-9);
      EXPECT_LT((got.points[i].right - want.points[i].right).norm(), 1e-9);
      EXPECT_LT((got.points[i].position - want.points[i].position).norm(), 1e-7);
    }
  }
  EXPECT_THROW(ExportTracks(path, TracksFormat::kXypts, tracks_, {}, TracksMetadata{}), Error);
}

TEST_F(TrackExportTest, DltdvPrefixDropsWhatTheUserTypedOfDltdvsNames) {
  for (const char* typed :
       {"out/run1", "out/run1.csv", "out/run1_xypts.csv", "out/run1_xyzpts.csv",
        "out/run1-xypts.csv", "out/run1xypts.csv", "out/run1_track_ids.csv", "out/run1_offsets"}) {
    EXPECT_EQ(DltdvPrefix(typed), "out/run1") << typed;
  }
  EXPECT_EQ(DltdvPrefix("xypts.d/run1.csv"), "xypts.d/run1") << "folders are left alone";
  EXPECT_EQ(DltdvPrefix("run.final"), "run.final");
  const DltdvFiles files = DltdvFileNames("out/run1");
  EXPECT_EQ(files.xypts, "out/run1_xypts.csv");
  EXPECT_EQ(files.xyzpts, "out/run1_xyzpts.csv");
  EXPECT_EQ(files.xyzres, "out/run1_xyzres.csv");
  EXPECT_EQ(files.offsets, "out/run1_offsets.csv");
  EXPECT_EQ(files.track_ids, "out/run1_track_ids.csv");
  EXPECT_EQ(DltdvFileNames(DltdvPrefix("out/xypts.csv")).xypts, "out/xypts.csv");
}

TEST_F(TrackExportTest, XyptsExportWritesDltdvsFileSetAndTheTrackIds) {
  const std::string typed = TempPath("set1.csv");
  const std::string prefix = TempPath("set1");
  for (const char* name :
       {"_xypts.csv", "_xyzpts.csv", "_xyzres.csv", "_offsets.csv", "_track_ids.csv"}) {
    fs::remove(prefix + name);
  }
  const std::vector<std::string> written =
      ExportTracks(typed, TracksFormat::kXypts, tracks_, {}, metadata_);
  EXPECT_EQ(written, (std::vector<std::string>{prefix + "_xypts.csv", prefix + "_xyzpts.csv",
                                               prefix + "_xyzres.csv", prefix + "_offsets.csv",
                                               prefix + "_track_ids.csv"}));
  EXPECT_FALSE(fs::exists(typed)) << "the name as typed is not written";
  // pt1 is track 3 (label with a comma, quoted), pt2 track 8.
  EXPECT_EQ(ReadText(prefix + "_track_ids.csv"),
            "point,track_id,label\npt1,3,\"fly, big\"\npt2,8,\n");
  // The same rows as xypts: frames 0..6.
  const std::string offsets = ReadText(prefix + "_offsets.csv");
  EXPECT_EQ(offsets.substr(0, offsets.find('\n')), "cam1_offset,cam2_offset");
  EXPECT_EQ(std::count(offsets.begin(), offsets.end(), '\n'), 8);
  EXPECT_NE(offsets.find("\n0,0\n"), std::string::npos);
  // Residuals: exact projections give 0; NaN where the track is absent.
  std::istringstream res(ReadText(prefix + "_xyzres.csv"));
  std::string header, row0, row1;
  std::getline(res, header);
  std::getline(res, row0);
  std::getline(res, row1);
  EXPECT_EQ(header, "pt1_dltres,pt2_dltres");
  EXPECT_EQ(row0.substr(0, 4), "NaN,") << row0;
  const double residual = std::stod(row1.substr(0, row1.find(',')));
  EXPECT_LT(residual, 1e-6);
  // The xyzpts file of the set reads back as the xyzpts export does.
  EXPECT_EQ(ImportTracks(prefix + "_xyzpts.csv", TracksFormat::kXyzpts, &rig_), AsDltdv(tracks_));
  // A moved image point has its distance as residual.
  TrackSet moved = tracks_;
  Track track = *moved.Find(8);
  track.points[0].left += Eigen::Vector2d(3, 4);  // 5 px in the left view, 0 in the right
  moved.Remove(8);
  moved.Add(track);
  WriteDltdvXyzres(prefix + "_xyzres.csv", moved, &rig_);
  std::istringstream moved_res(ReadText(prefix + "_xyzres.csv"));
  std::getline(moved_res, header);
  std::getline(moved_res, row0);
  EXPECT_NEAR(std::stod(row0.substr(row0.find(',') + 1)), std::sqrt(25.0 / 2), 1e-9);
  WriteDltdvXyzres(prefix + "_xyzres.csv", moved, nullptr);
  EXPECT_EQ(ReadText(prefix + "_xyzres.csv").find("0."), std::string::npos) << "no rig: NaN";
}

TEST_F(TrackExportTest, XyzptsExportWritesTheTrackIdsBeside) {
  const std::string prefix = TempPath("set2");
  const std::vector<std::string> written =
      ExportTracks(prefix + "_xyzpts.csv", TracksFormat::kXyzpts, tracks_,
                   TrackSelection::Parse("ids:8"), metadata_);
  EXPECT_EQ(written, (std::vector<std::string>{prefix + "_xyzpts.csv", prefix + "_track_ids.csv"}));
  EXPECT_EQ(ReadText(prefix + "_track_ids.csv"), "point,track_id,label\npt1,8,\n");
  EXPECT_FALSE(fs::exists(prefix + "_xyzpts_xyzpts.csv"));
}

TEST_F(TrackExportTest, DltPixelConventionMatchesTheCalibrationDoc) {
  // y_top = height - v (docs/calibration-formats.md); x unchanged.
  EXPECT_EQ(ToDltPixel(Eigen::Vector2d(10.25, 0.0), 800), Eigen::Vector2d(10.25, 800.0));
  EXPECT_EQ(ToDltPixel(Eigen::Vector2d(3.0, 799.0), 800), Eigen::Vector2d(3.0, 1.0));
  EXPECT_EQ(FromDltPixel(ToDltPixel(Eigen::Vector2d(5.5, 123.5), 600), 600),
            Eigen::Vector2d(5.5, 123.5));
}

TEST_F(TrackExportTest, XyzptsRoundTripsTheThreeDPositions) {
  const std::string path = TempPath("tracks_xyzpts.csv");
  ExportTracks(path, TracksFormat::kXyzpts, tracks_, {}, metadata_);
  EXPECT_EQ(ReadText(path).substr(0, 52), "pt1_X,pt1_Y,pt1_Z,pt2_X,pt2_Y,pt2_Z\nNaN,NaN,NaN,0.7,");
  // Projected with the rig: the same image positions, bit for bit.
  EXPECT_EQ(ImportTracks(path, TracksFormat::kXyzpts, &rig_), AsDltdv(tracks_));
  const TrackSet no_rig = ImportTracks(path, TracksFormat::kXyzpts, nullptr);
  EXPECT_EQ(no_rig.Find(0)->points[0].position, tracks_.Find(3)->points[0].position);
  EXPECT_FALSE(no_rig.Find(0)->points[0].HasLeft());
}

TEST_F(TrackExportTest, JsonRoundTripsTracksAndMetadataExactly) {
  const std::string path = TempPath("tracks.json");
  Track weak_point{20, "2d only", {}};
  TrackPoint point;
  point.frame = 4;
  point.left = Eigen::Vector2d(1.0 / 3.0, 2.5);
  weak_point.points.push_back(point);
  tracks_.Add(weak_point);
  ExportTracks(path, TracksFormat::kJson, tracks_, {}, metadata_);
  const TracksJson read = ReadTracksJson(path);
  EXPECT_EQ(read.tracks, tracks_);
  EXPECT_EQ(read.metadata.software_version, "0.1.0");
  EXPECT_EQ(read.metadata.units, "m");
  EXPECT_EQ(read.metadata.parameters, metadata_.parameters);
  ASSERT_TRUE(read.metadata.rig.has_value());
  EXPECT_EQ(read.metadata.rig->left.K, rig_.left.K);
  EXPECT_EQ(read.metadata.rig->right.R, rig_.right.R);
  EXPECT_EQ(read.metadata.rig->right.t, rig_.right.t);
  EXPECT_EQ(read.metadata.rig->F, rig_.F);
  EXPECT_EQ(read.metadata.rig->left.height, 800);
  const nlohmann::json json = nlohmann::json::parse(ReadText(path));
  EXPECT_EQ(json.at("format"), "swarmtrack-tracks");
  EXPECT_EQ(json.at("tracks")[0].at("points")[1].at("flags"),
            nlohmann::json::array({"manual", "verified"}));
  EXPECT_TRUE(json.at("tracks")[2].at("points")[0].at("position").is_null());
}

TEST_F(TrackExportTest, MalformedXyptsImportsAreRefusedWithTheLine) {
  const std::string header = "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y\n";
  ExpectImportError(WriteText("bad_header.csv", "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_Y,pt1_cam2_X\n"),
                    TracksFormat::kXypts, ErrorCode::kParse, 1, "expected 'pt1_cam2_X'");
  ExpectImportError(WriteText("bad_count.csv", "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X\n1,2,3\n"),
                    TracksFormat::kXypts, ErrorCode::kParse, 1, "multiple of 4");
  ExpectImportError(
      WriteText("three_cams.csv",
                "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,pt1_cam3_X,pt1_cam3_Y\n"),
      TracksFormat::kXypts, ErrorCode::kParse, 1, "more than two cameras");
  ExpectImportError(WriteText("bad_number.csv", header + "NaN,NaN,NaN,NaN\n1,2,abc,4\n"),
                    TracksFormat::kXypts, ErrorCode::kParse, 3, "pt1_cam2_X");
  ExpectImportError(WriteText("half_pair.csv", header + "1,2,3,4\n1,2,3,4\n5,NaN,3,4\n"),
                    TracksFormat::kXypts, ErrorCode::kParse, 4, "other coordinates");
  ExpectImportError(WriteText("short_row.csv", header + "400,400\n"), TracksFormat::kXypts,
                    ErrorCode::kParse, 2, "expected 4 fields");
  ExpectImportError(WriteText("infinite.csv", header + "inf,400,400,400\n"), TracksFormat::kXypts,
                    ErrorCode::kParse, 2, "pt1_cam1_X");
  // The point behind both cameras of the protocol rig.
  const Eigen::Vector3d behind(0.5, 0.5 - 6.0, 0.5);
  const Eigen::Vector2d l = ToDltPixel(rig_.left.Project(behind), 800);
  const Eigen::Vector2d r = ToDltPixel(rig_.right.Project(behind), 800);
  ExpectImportError(
      WriteText("behind.csv", header + "NaN,NaN,NaN,NaN\n" + FormatDouble(l.x()) + "," +
                                  FormatDouble(l.y()) + "," + FormatDouble(r.x()) + "," +
                                  FormatDouble(r.y()) + "\n"),
      TracksFormat::kXypts, ErrorCode::kValidation, 3, "do not triangulate");
}

TEST_F(TrackExportTest, MalformedXyzptsCsvAndJsonImportsAreRefused) {
  ExpectImportError(WriteText("xyz_partial.csv", "pt1_X,pt1_Y,pt1_Z\n1,2,3\n1,NaN,3\n"),
                    TracksFormat::kXyzpts, ErrorCode::kParse, 3, "other coordinates");
  ExpectImportError(WriteText("xyz_header.csv", "pt1_X,pt1_Z,pt1_Y\n"), TracksFormat::kXyzpts,
                    ErrorCode::kParse, 1, "expected 'pt1_Y'");
  ExpectImportError(WriteText("unsorted.csv", "track_id,frame,x,y,z\n1,5,0,0,0\n1,4,0,0,0\n"),
                    TracksFormat::kCsv, ErrorCode::kParse, 3, "sorted");
  ExpectImportError(WriteText("syntax.json",
                              "{\n \"format\": \"swarmtrack-tracks\",\n"
                              " \"version\": 1,\n \"tracks\": [\n  {\"id\": 1,,}\n"),
                    TracksFormat::kJson, ErrorCode::kParse, 5, "invalid JSON");
  // Found by tracks_json_fuzzer: nlohmann throws out_of_range, not parse_error,
  // for a number beyond the range of double.
  ExpectImportError(WriteText("overflow.json",
                              "{\n \"format\": \"swarmtrack-tracks\",\n \"version\": 1e999\n}\n"),
                    TracksFormat::kJson, ErrorCode::kParse, 3, "number overflow");

  // Well-formed JSON with wrong content: located by key.
  const std::string good = TempPath("good.json");
  ExportTracks(good, TracksFormat::kJson, tracks_, {}, metadata_);
  const nlohmann::json document = nlohmann::json::parse(ReadText(good));
  const auto expect_key = [&](const std::string& name, nlohmann::json broken, ErrorCode code,
                              const std::string& key) {
    const std::string path = WriteText(name, broken.dump(1));
    TrackSet target = tracks_;
    try {
      target = ImportTracks(path, TracksFormat::kJson, nullptr);
      ADD_FAILURE() << name << " must fail";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), code) << error.what();
      EXPECT_EQ(error.location().key, key) << error.what();
    }
    EXPECT_EQ(target, tracks_);
  };
  nlohmann::json broken = document;
  broken["tracks"][1]["points"][2]["frame"] = "two";
  expect_key("frame_type.json", broken, ErrorCode::kParse, "tracks[1].points[2].frame");
  broken = document;
  broken["tracks"][0]["points"][1]["frame"] = 1;
  expect_key("frame_order.json", broken, ErrorCode::kParse, "tracks[0].points[1].frame");
  broken = document;
  broken["tracks"][0]["points"][0]["flags"] = {"checked"};
  expect_key("flag.json", broken, ErrorCode::kParse, "tracks[0].points[0].flags");
  broken = document;
  broken["tracks"][1]["id"] = 3;
  expect_key("duplicate.json", broken, ErrorCode::kParse, "tracks[1].id");
  broken = document;
  broken["version"] = 2;
  expect_key("newer.json", broken, ErrorCode::kUnsupportedVersion, "version");
  broken = document;
  broken["rig"]["cameras"][1]["K"] = {1, 2, 3};
  expect_key("rig.json", broken, ErrorCode::kParse, "rig.cameras[1].K");
}

}  // namespace
}  // namespace swarmtrack
