#include "core/io/detections.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace swarmtrack {
namespace {

std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("swarmtrack_detections_test_") + info->name());
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string WriteText(const std::string& text) {
  const std::string path = TempPath("input.csv");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

bool SameDetection(const Detection& a, const Detection& b) {
  const auto same = [](double u, double v) { return u == v || (std::isnan(u) && std::isnan(v)); };
  return a.x == b.x && a.y == b.y && same(a.area, b.area) && same(a.intensity, b.intensity) &&
         a.merged == b.merged;
}

TEST(DetectionsCsv, RoundTripIsExact) {
  DetectionSequence sequence;
  sequence.frames.resize(4);
  sequence.frames[0] = {{412.37, 88.02, 21, 0.83, false}, {0.1 + 0.2, 1.0 / 3.0, 5.5, 0, true}};
  // Frame 1 and 2 are empty: gaps between frames survive.
  Detection unknown;
  unknown.x = -0.5;
  unknown.y = 799.25;
  sequence.frames[3] = {unknown, {1e-300, 123456789.125, 0, 1, false}};
  const std::string path = TempPath("detections.csv");
  WriteDetectionsCsv(path, sequence);
  const DetectionSequence read = ReadDetectionsCsv(path);
  ASSERT_EQ(read.frames.size(), 4u);
  EXPECT_EQ(read.TotalCount(), 4);
  EXPECT_TRUE(read.frames[1].empty());
  EXPECT_TRUE(read.frames[2].empty());
  for (size_t f = 0; f < 4; ++f) {
    ASSERT_EQ(read.frames[f].size(), sequence.frames[f].size());
    for (size_t i = 0; i < read.frames[f].size(); ++i) {
      EXPECT_TRUE(SameDetection(read.frames[f][i], sequence.frames[f][i])) << f << " " << i;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp0"));
}

TEST(DetectionsCsv, ReadsMinimalColumnsAndEmptyOptionals) {
  const DetectionSequence read = ReadDetectionsCsv(WriteText("frame,x,y\n2,1,2\n2,3,4\n"));
  ASSERT_EQ(read.frames.size(), 3u);
  ASSERT_EQ(read.frames[2].size(), 2u);
  EXPECT_EQ(read.frames[2][1].x, 3);
  EXPECT_TRUE(std::isnan(read.frames[2][1].area));
  const DetectionSequence with_empty =
      ReadDetectionsCsv(WriteText("frame,x,y,area,intensity\n0,1,2,,\n"));
  EXPECT_TRUE(std::isnan(with_empty.frames[0][0].intensity));
}

struct BadInput {
  const char* text;
  int line;
  const char* message_part;
};

TEST(DetectionsCsv, RejectsBadInputWithLine) {
  const BadInput cases[] = {
      {"frame,x,y\n1,1,1\n0,1,1\n", 3, "sorted by frame"},
      {"frame,x,y\n0,abc,1\n", 2, "expected a finite number"},
      {"frame,x,y\n0,1,nan\n", 2, "expected a finite number"},
      {"frame,x,y\n0,1,inf\n", 2, "expected a finite number"},
      {"frame,x,y\n-1,1,1\n", 2, ">= 0"},
      {"frame,x,y\n0.5,1,1\n", 2, "expected an integer"},
      {"frame,x,y\n0,1,\n", 2, "empty field"},
      {"frame,x,y,area\n0,1,1,-2\n", 2, "area >= 0"},
      {"frame,x,y,area,intensity\n0,1,1,3,1.5\n", 2, "[0, 1]"},
      {"frame,x,y,merged\n0,1,1,2\n", 2, "0 or 1"},
      {"frame,x,y\n0,1,1,4\n", 2, "fields"},
      {"frame,x,y\n99999999999,1,1\n", 2, "maximum"},
      {"frame,x,y\n2000001,1,1\n", 2, "maximum"},
      {"frame,y\n0,1\n", 1, "missing required column 'x'"},
  };
  for (const BadInput& bad : cases) {
    try {
      ReadDetectionsCsv(WriteText(bad.text));
      ADD_FAILURE() << "accepted: " << bad.text;
    } catch (const Error& error) {
      EXPECT_EQ(error.location().line, bad.line) << bad.text;
      EXPECT_NE(std::string(error.what()).find(bad.message_part), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find("input.csv"), std::string::npos) << error.what();
    }
  }
}

// The last frame allowed costs 48 MB of empty frames, not the 240 MB that a
// bound of 10 million did (a fuzzing timeout under AddressSanitizer).
TEST(DetectionsCsv, AcceptsTheLastFrameIndex) {
  const DetectionSequence read = ReadDetectionsCsv(WriteText("frame,x,y\n2000000,1,1\n"));
  ASSERT_EQ(read.frames.size(), static_cast<size_t>(kMaxFrameIndex) + 1);
  EXPECT_EQ(read.frames.back().size(), 1u);
}

TEST(DetectionsCsv, MissingFileAndUnwritableValues) {
  EXPECT_THROW(ReadDetectionsCsv(TempPath("does_not_exist.csv")), Error);
  DetectionSequence sequence;
  sequence.frames.resize(1);
  sequence.frames[0].push_back({std::nan(""), 1, 1, 1, false});
  EXPECT_THROW(WriteDetectionsCsv(TempPath("bad.csv"), sequence), Error);
  EXPECT_FALSE(std::filesystem::exists(TempPath("bad.csv")));
}

}  // namespace
}  // namespace swarmtrack
