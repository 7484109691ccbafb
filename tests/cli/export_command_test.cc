#include "core/calibration/rig_io.h"
#include "core/geometry/protocol_rig.h"
#include "core/tracks/dltdv_io.h"
#include "core/tracks/tracks_csv.h"
#include "core/tracks/tracks_json.h"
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
  const fs::path dir = fs::temp_directory_path() / "swarmtrack_cli_export_test";
  fs::create_directories(dir);
  return dir;
}

Output RunExport(const std::string& arguments) {
  return ::swarmtrack::cli_test::RunSwarmtrack("export " + arguments, TempDir());
}

class ExportCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_ = MakeProtocolRig();
    rig_path_ = (TempDir() / "rig.yml").string();
    WriteRig(rig_path_, rig_);
    for (TrackId id : {2, 5, 9}) {
      Track track{id, id == 5 ? "queen" : "", {}};
      for (FrameIndex f = id; f < id + 6; ++f) {
        TrackPoint point;
        point.frame = f;
        point.position = Eigen::Vector3d(0.2 + 0.05 * id, 0.3 + 0.01 * f, 0.5);
        point.left = rig_.left.Project(point.position);
        point.right = rig_.right.Project(point.position);
        if (id == 5) point.flags = kFlagVerified;
        track.points.push_back(point);
      }
      tracks_.Add(track);
    }
    tracks_path_ = (TempDir() / "tracks.csv").string();
    WriteTracksCsv(tracks_path_, tracks_);
  }

  std::string Out(const std::string& name) const { return (TempDir() / name).string(); }

  StereoRig rig_;
  std::string rig_path_, tracks_path_;
  TrackSet tracks_;
};

TEST_F(ExportCommandTest, WritesEachFormat) {
  Output output = RunExport("--tracks " + tracks_path_ +
                            " --format csv --selection ids:5,9 --out " + Out("sel.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_NE(output.out.find("wrote 2 tracks (12 points)"), std::string::npos) << output.out;
  const TrackSet selected = ReadTracksCsv(Out("sel.csv"));
  ASSERT_EQ(selected.size(), 2u);
  EXPECT_EQ(*selected.Find(5), *tracks_.Find(5));

  output = RunExport("--tracks " + tracks_path_ + " --format csv --selection verified --out " +
                     Out("verified.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_EQ(ReadTracksCsv(Out("verified.csv")).size(), 1u);

  output = RunExport("--tracks " + tracks_path_ + " --format xypts --rig " + rig_path_ + " --out " +
                     Out("xypts.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  const TrackSet xy = ReadDltdvXypts(Out("xypts.csv"), rig_);
  ASSERT_EQ(xy.size(), 3u);
  EXPECT_LT((xy.Find(1)->points[0].left - tracks_.Find(5)->points[0].left).norm(), 1e-9);
  EXPECT_EQ(ReadFile(Out("xypts.csv")).substr(0, 11), "pt1_cam1_X,");

  // DLTdv8's name: the typed ".csv" becomes "_xyzpts.csv".
  output = RunExport("--tracks " + tracks_path_ + " --format xyzpts --out " + Out("xyz.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_EQ(ReadDltdvXyzpts(Out("xyz_xyzpts.csv")).Find(2)->points[3].position,
            tracks_.Find(9)->points[3].position);

  output = RunExport("--tracks " + tracks_path_ + " --format json --rig " + rig_path_ + " --out " +
                     Out("tracks.json"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  const TracksJson json = ReadTracksJson(Out("tracks.json"));
  EXPECT_EQ(json.tracks, tracks_);
  EXPECT_FALSE(json.metadata.software_version.empty());
  ASSERT_TRUE(json.metadata.rig.has_value());
  EXPECT_EQ(json.metadata.rig->right.K, rig_.right.K);

  // And back from JSON to the tracks CSV: the same tracks.
  output = RunExport("--tracks " + Out("tracks.json") + " --from json --format csv --out " +
                     Out("back.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  EXPECT_EQ(ReadTracksCsv(Out("back.csv")), tracks_);
}

TEST_F(ExportCommandTest, DltdvExportWritesDltdvsNamesAndTheTrackIds) {
  for (const char* name : {"trial1_xypts.csv", "trial1_xyzpts.csv", "trial1_xyzres.csv",
                           "trial1_offsets.csv", "trial1_track_ids.csv"}) {
    fs::remove(Out(name));
  }
  // The user typed DLTdv8's own suffix: it is not doubled.
  const Output output =
      RunExport("--tracks " + tracks_path_ + " --format xypts --rig " + rig_path_ +
                " --selection ids:5,9 --out " + Out("trial1_xypts.csv"));
  ASSERT_EQ(output.exit_code, 0) << output.err;
  for (const char* name : {"trial1_xypts.csv", "trial1_xyzpts.csv", "trial1_xyzres.csv",
                           "trial1_offsets.csv", "trial1_track_ids.csv"}) {
    EXPECT_TRUE(fs::exists(Out(name))) << name;
    EXPECT_NE(output.out.find(Out(name)), std::string::npos) << output.out;
  }
  EXPECT_FALSE(fs::exists(Out("trial1_xypts_xypts.csv")));
  // pt1 and pt2 are tracks 5 and 9; the xypts columns follow that order.
  EXPECT_EQ(ReadFile(Out("trial1_track_ids.csv")), "point,track_id,label\npt1,5,queen\npt2,9,\n");
  const TrackSet xy = ReadDltdvXypts(Out("trial1_xypts.csv"), rig_);
  ASSERT_EQ(xy.size(), 2u);
  EXPECT_LT((xy.Find(1)->points[0].left - tracks_.Find(9)->points[0].left).norm(), 1e-9);
  EXPECT_EQ(ReadFile(Out("trial1_offsets.csv")).substr(0, 24), "cam1_offset,cam2_offset\n");
  EXPECT_EQ(ReadFile(Out("trial1_xyzres.csv")).substr(0, 22), "pt1_dltres,pt2_dltres\n");
}

TEST_F(ExportCommandTest, BadInputExitsWithTwo) {
  std::ofstream(Out("broken.csv")) << "track_id,frame,x,y,z\n1,0,0,0,0\n1,0,1,1,1\n";
  const struct {
    std::string arguments;
    std::string words;
  } cases[] = {
      {"--tracks " + tracks_path_ + " --out " + Out("x.csv"), "--format is required"},
      {"--tracks " + tracks_path_ + " --format xypts --out " + Out("x.csv"), "needs --rig"},
      {"--tracks " + tracks_path_ + " --format csv --selection ids:7 --out " + Out("x.csv"),
       "no track 7"},
      {"--tracks " + tracks_path_ + " --format csv --selection some --out " + Out("x.csv"),
       "expected all, verified"},
      {"--tracks " + tracks_path_ + " --format tsv --out " + Out("x.csv"), "tsv"},
      {"--tracks " + Out("missing.csv") + " --format csv --out " + Out("x.csv"), "missing.csv"},
      {"--tracks " + Out("broken.csv") + " --format json --out " + Out("x.json"), ":3:"},
  };
  for (const auto& c : cases) {
    const Output output = RunExport(c.arguments);
    EXPECT_EQ(output.exit_code, 2) << c.arguments << "\n" << output.err;
    EXPECT_NE(output.err.find(c.words), std::string::npos) << c.arguments << "\n" << output.err;
  }
  EXPECT_FALSE(fs::exists(Out("x.csv")));
  EXPECT_FALSE(fs::exists(Out("x.json")));
}

}  // namespace
}  // namespace swarmtrack
