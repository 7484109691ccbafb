#include "core/tracks/tracks_csv.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace swarmtrack {
namespace {

std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("swarmtrack_tracks_csv_test_") + info->name());
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string WriteText(const std::string& text) {
  const std::string path = TempPath("tracks.csv");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TrackSet MakeVariedSet() {
  TrackSet set;
  Track full;
  full.id = 7;
  full.label = "fly, \"big\" one";
  for (FrameIndex frame : {120, 121, 125}) {  // a gap 122..124
    TrackPoint point;
    point.frame = frame;
    point.position = Eigen::Vector3d(0.4123, 1.0 / 3.0, 0.1 + 0.2 * frame);
    point.left = Eigen::Vector2d(401.2, 388.9 + frame);
    point.right = Eigen::Vector2d(377.0, 392.4);
    point.left_index = frame - 120;
    point.right_index = 3;
    point.flags = frame == 121 ? kFlagManual | kFlagInterpolated | kFlagVerified : kFlagVerified;
    full.points.push_back(point);
  }
  set.Add(full);
  Track weak;  // weak calibration: image positions only, one view missing on a frame
  weak.id = 12;
  weak.label = "multi\nline";
  TrackPoint point;
  point.frame = 0;
  point.left = Eigen::Vector2d(-3.5e-7, 799.99);
  point.right = Eigen::Vector2d(10, 20);
  weak.points.push_back(point);
  point.frame = 1;
  point.right = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  point.left_index = 0;
  weak.points.push_back(point);
  set.Add(weak);
  Track plain;
  plain.id = 13;
  TrackPoint only_3d;
  only_3d.frame = 4;
  only_3d.position = Eigen::Vector3d(-1e300, 5e-324, 123456.789);
  plain.points.push_back(only_3d);
  set.Add(plain);
  return set;
}

TEST(TracksCsv, RoundTripIsExactAndStable) {
  const TrackSet set = MakeVariedSet();
  const std::string path = TempPath("round_trip.csv");
  WriteTracksCsv(path, set);
  const TrackSet read = ReadTracksCsv(path);
  EXPECT_EQ(read, set);
  ASSERT_NE(read.Find(7), nullptr);
  EXPECT_EQ(read.Find(7)->label, "fly, \"big\" one");
  EXPECT_EQ(read.Find(7)->At(121)->flags, kFlagManual | kFlagInterpolated | kFlagVerified);
  EXPECT_EQ(read.Find(7)->At(122), nullptr);
  EXPECT_FALSE(read.Find(12)->At(0)->HasPosition());
  EXPECT_FALSE(read.Find(12)->At(1)->HasRight());
  // Writing what was read gives the same bytes.
  const std::string again = TempPath("again.csv");
  WriteTracksCsv(again, read);
  EXPECT_EQ(ReadText(path), ReadText(again));
}

TEST(TracksCsv, StreamingWriterWritesTheSameBytes) {
  const TrackSet set = MakeVariedSet();
  const std::string whole = TempPath("whole.csv");
  WriteTracksCsv(whole, set);
  std::ostringstream streamed;
  TracksCsvWriter writer(streamed, "streamed.csv");
  for (const Track& track : set.tracks()) writer.Write(track);
  EXPECT_EQ(writer.tracks_written(), 3);
  EXPECT_EQ(streamed.str(), ReadText(whole));
}

TEST(TracksCsv, StreamingWriterRefusesOrderAndBadTracks) {
  const TrackSet set = MakeVariedSet();
  std::ostringstream out;
  TracksCsvWriter writer(out, "out.csv");
  writer.Write(*set.Find(12));
  try {
    writer.Write(*set.Find(7));  // id 7 after 12: the reader would refuse the file
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(error.what()).find("increasing id order"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("out.csv"), std::string::npos) << error.what();
  }
  EXPECT_THROW(writer.Write(*set.Find(12)), Error);  // the same id again
  Track empty;
  empty.id = 20;
  EXPECT_THROW(writer.Write(empty), Error);
  Track no_position;
  no_position.id = 21;
  no_position.points.push_back(TrackPoint());
  no_position.points.back().frame = 3;
  EXPECT_THROW(writer.Write(no_position), Error);
  writer.Write(*set.Find(13));  // refusals write nothing: the file stays readable
  const std::string path = TempPath("after_refusals.csv");
  std::ofstream(path, std::ios::binary) << out.str();
  const TrackSet read = ReadTracksCsv(path);
  EXPECT_EQ(read.size(), 2u);
}

TEST(TracksCsv, WritesTheDocumentedColumns) {
  TrackSet set;
  Track track;
  track.id = 7;
  TrackPoint point;
  point.frame = 120;
  point.position = Eigen::Vector3d(0.4123, 0.331, 0.6021);
  point.left = Eigen::Vector2d(401.2, 388.9);
  point.right = Eigen::Vector2d(377, 392.4);
  track.points.push_back(point);
  set.Add(track);
  const std::string path = TempPath("documented.csv");
  WriteTracksCsv(path, set);
  EXPECT_EQ(ReadText(path),
            "track_id,frame,x,y,z,left_x,left_y,right_x,right_y,label,flags,left_index,"
            "right_index\n7,120,0.4123,0.331,0.6021,401.2,388.9,377,392.4,,,,\n");
}

TEST(TracksCsv, ReadsTheFormatsExampleAndWeakRows) {
  const TrackSet read =
      ReadTracksCsv(WriteText("track_id,frame,x,y,z,left_x,left_y,right_x,right_y,label,flags\n"
                              "7,120,0.4123,0.3310,0.6021,401.2,388.9,377.0,392.4,,\n"
                              "7,122,,,,401.2,388.9,,,,manual|verified\n"
                              "8,0,1,2,3,,,,,\"a,b\",\n"));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_DOUBLE_EQ(read.Find(7)->At(120)->position.z(), 0.6021);
  EXPECT_EQ(read.Find(7)->At(122)->flags, kFlagManual | kFlagVerified);
  EXPECT_FALSE(read.Find(7)->At(122)->HasPosition());
  EXPECT_EQ(read.Find(7)->At(122)->left_index, -1);
  EXPECT_EQ(read.Find(8)->label, "a,b");
  // Only 3D columns, as another tool might export.
  const TrackSet minimal = ReadTracksCsv(WriteText("track_id,frame,x,y,z\n1,0,1,2,3\n"));
  EXPECT_EQ(minimal.PointCount(), 1);
}

struct BadInput {
  const char* name;
  const char* rows;  // after the full header
  int line;
  const char* message_part;
};

TEST(TracksCsv, RejectsBadRowsNamingLineAndProblem) {
  const std::string header =
      "track_id,frame,x,y,z,left_x,left_y,right_x,right_y,label,flags,left_index,right_index\n";
  const BadInput cases[] = {
      {"bad number", "1,0,1,2,3\n1,1,1,abc,3\n", 3, "expected a finite number, found 'abc'"},
      {"non-finite", "1,0,1,2,inf\n", 2, "expected a finite number"},
      {"bad id", "x1,0,1,2,3\n", 2, "expected an integer"},
      {"fractional frame", "1,0.5,1,2,3\n", 2, "expected an integer"},
      {"negative frame", "1,-1,1,2,3\n", 2, "frame index in [0"},
      {"unknown flag", "1,0,1,2,3,,,,,,manual|checked\n", 2, "unknown flag 'checked'"},
      {"empty flag word", "1,0,1,2,3,,,,,,manual|\n", 2, "unknown flag ''"},
      {"duplicate frame", "1,0,1,2,3\n1,1,1,2,3\n1,1,1,2,3\n", 4, "duplicate row for track 1"},
      {"frames unsorted", "1,5,1,2,3\n1,3,1,2,3\n", 3, "sorted by track_id, then frame"},
      {"ids unsorted", "2,0,1,2,3\n1,1,1,2,3\n", 3, "track 1 follows track 2"},
      {"partial xyz", "1,0,1,,3\n", 2, "leave all of them empty"},
      {"partial left", "1,0,,,,5,,,\n", 2, "leave all of them empty"},
      {"no position", "1,0,,,,,,,,label\n", 2, "neither a 3D position"},
      {"label changes", "1,0,1,2,3,,,,,a\n1,1,1,2,3,,,,,b\n", 3, "differs from the label"},
      {"negative index", "1,0,1,2,3,4,5,,,,,-2\n", 2, "detection index >= 0"},
      {"index without position", "1,0,1,2,3,,,,,,,,4\n", 2, "needs the image position"},
      {"too many fields", "1,0,1,2,3,,,,,,,,,9\n", 2, "fields"},
      {"unclosed quote", "1,0,1,2,3,,,,,\"abc\n", 2, "not closed"},
  };
  for (const BadInput& bad : cases) {
    try {
      ReadTracksCsv(WriteText(header + bad.rows));
      ADD_FAILURE() << bad.name << ": accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kParse) << bad.name;
      EXPECT_EQ(error.location().line, bad.line) << bad.name << ": " << error.what();
      EXPECT_NE(std::string(error.what()).find(bad.message_part), std::string::npos)
          << bad.name << ": " << error.what();
      EXPECT_NE(std::string(error.what()).find("tracks.csv:" + std::to_string(bad.line)),
                std::string::npos)
          << bad.name << ": " << error.what();
    }
  }
}

TEST(TracksCsv, RejectsBadHeaders) {
  const char* headers[] = {
      "frame,x,y,z\n0,1,2,3\n",         // no track_id
      "track_id,x,y,z\n0,1,2,3\n",      // no frame
      "track_id,frame,x,y\n0,1,2,3\n",  // x,y without z
      "track_id,frame,label\n0,1,a\n",  // no position columns at all
      "",                               // empty file
  };
  for (const char* text : headers) {
    try {
      ReadTracksCsv(WriteText(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& error) {
      EXPECT_EQ(error.location().line, 1) << error.what();
    }
  }
  EXPECT_THROW(ReadTracksCsv(TempPath("missing.csv")), Error);
}

TEST(TracksCsv, WriterRefusesWhatTheReaderWouldReject) {
  TrackSet set = MakeVariedSet();
  set.Find(7)->points[0].position.y() = std::numeric_limits<double>::quiet_NaN();
  const std::string path = TempPath("refused.csv");
  EXPECT_THROW(WriteTracksCsv(path, set), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  set = MakeVariedSet();
  set.Find(13)->points[0].flags = 16;  // no flag has this bit
  EXPECT_THROW(WriteTracksCsv(path, set), Error);
  set = MakeVariedSet();
  set.Find(12)->points[1].right_index = 2;  // right position is unknown
  EXPECT_THROW(WriteTracksCsv(path, set), Error);
  set = MakeVariedSet();
  set.Find(13)->points.clear();
  EXPECT_THROW(WriteTracksCsv(path, set), Error);
}

}  // namespace
}  // namespace swarmtrack
