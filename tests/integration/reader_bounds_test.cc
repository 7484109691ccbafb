// Every reader of outside data, fed 1 MB of random bytes and a valid file of
// about 1 MB cut at 50 random places, returns or refuses with a located
// Error within a second (issue 23: no file can hang SwarmTrack).
#include "core/base/error.h"
#include "core/calibration/rig_file_storage.h"
#include "core/calibration/rig_io.h"
#include "core/geometry/test_rigs.h"
#include "core/io/csv.h"
#include "core/io/detections.h"
#include "core/project/project.h"
#include "core/tracks/dltdv_io.h"
#include "core/tracks/tracks_csv.h"
#include "core/tracks/tracks_json.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <string>

namespace swarmtrack {
namespace {

constexpr size_t kMegabyte = 1 << 20;
constexpr int kCuts = 50;

// The bound is for the shipped, optimized builds. Unoptimized Debug code
// (Eigen at -O0 in the triangulating DLTdv reader) is 5-10x slower, and the
// sanitizers slow it further: the Debug and asan stages of ./test check a
// looser bound, and docs/reliability.md gives the Release figures.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kBoundSeconds = 10.0;
#elif defined(__OPTIMIZE__)
constexpr double kBoundSeconds = 1.0;
#else
constexpr double kBoundSeconds = 5.0;
#endif

std::string TempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("reader_bounds_" + name)).string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

struct Reader {
  std::string name;
  std::string file_name;                          // the name the reader sees
  std::function<void(const std::string&)> write;  // writes a valid file of about 1 MB
  std::function<void(const std::string&)> read;   // reads a file
};

TrackSet ManyTracks(int tracks, int frames) {
  const StereoRig rig = MakeProtocolRig();
  TrackSet set;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  for (int id = 0; id < tracks; ++id) {
    Track track;
    track.id = id;
    track.label = id % 3 == 0 ? "fly " + std::to_string(id) : "";
    const Eigen::Vector3d start(offset(rng), offset(rng), 1.0 + offset(rng));
    for (int f = 0; f < frames; ++f) {
      TrackPoint point;
      point.frame = f;
      point.position = start + Eigen::Vector3d(0.001 * f, 0.0005 * f, 0.0);
      point.left = rig.left.Project(point.position);
      point.right = rig.right.Project(point.position);
      point.left_index = id;
      point.right_index = id;
      track.points.push_back(point);
    }
    set.Add(track);
  }
  return set;
}

// A native rig with an extra key of many numbers (readers ignore unknown
// keys), written by cv::FileStorage in the format of `extension`.
void WritePaddedRig(const std::string& path, int numbers) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  write(fs, std::string(), MakeDistortedProtocolRig());
  cv::Mat padding(numbers / 100, 100, CV_64F);
  cv::randu(padding, -1000.0, 1000.0);
  fs << "padding" << padding;
}

std::vector<Reader> EveryReader() {
  static const StereoRig rig = MakeProtocolRig();
  std::vector<Reader> readers;
  for (const char* extension : {"yml", "xml", "json"}) {
    readers.push_back({std::string("rig ") + extension, std::string("rig.") + extension,
                       [](const std::string& path) { WritePaddedRig(path, 45000); },
                       [](const std::string& path) { ReadRig(path); }});
  }
  readers.push_back(
      {"DLT coefficients", "dlt.csv",
       [](const std::string& path) {
         // easyWand writes one column per camera; 5,000 cameras make a megabyte.
         // DLT's image y grows upwards from the bottom edge of an 800 px image.
         Eigen::Matrix3d flip;
         flip << 1.0, 0.0, 0.0, 0.0, -1.0, 800.0, 0.0, 0.0, 1.0;
         const Matrix3x4d P = flip * rig.left.ProjectionMatrix();
         const Matrix3x4d Q = flip * rig.right.ProjectionMatrix();
         std::ofstream out(path);
         for (int row = 0; row < 11; ++row) {
           for (int camera = 0; camera < 5000; ++camera) {
             const Matrix3x4d& M = camera % 2 == 0 ? P : Q;
             const double value = M(row / 4, row % 4) / M(2, 3);
             out << (camera ? "," : "") << FormatDouble(value);
           }
           out << "\n";
         }
       },
       [](const std::string& path) { ImportDltCoefficients(path, 800, 800); }});
  readers.push_back({"detections CSV", "left.csv",
                     [](const std::string& path) {
                       DetectionSequence detections;
                       detections.frames.resize(360);
                       for (size_t f = 0; f < detections.frames.size(); ++f) {
                         for (int i = 0; i < 120; ++i) {
                           Detection d;
                           d.x = 1.25 * i + 0.01 * static_cast<double>(f);
                           d.y = 700.0 - 2.5 * i;
                           d.area = 12.0;
                           d.intensity = 0.5;
                           detections.frames[f].push_back(d);
                         }
                       }
                       WriteDetectionsCsv(path, detections);
                     },
                     [](const std::string& path) { ReadDetectionsCsv(path); }});
  readers.push_back(
      {"tracks CSV", "tracks.csv",
       [](const std::string& path) { WriteTracksCsv(path, ManyTracks(40, 200)); },
       [](const std::string& path) { ReadTracksCsv(path); }});
  readers.push_back({"tracks JSON", "tracks.json",
                     [](const std::string& path) {
                       TracksMetadata metadata;
                       metadata.rig = rig;
                       WriteTracksJson(path, ManyTracks(25, 150), metadata);
                     },
                     [](const std::string& path) { ReadTracksJson(path); }});
  readers.push_back(
      {"DLTdv xypts", "points_xypts.csv",
       [](const std::string& path) { WriteDltdvXypts(path, ManyTracks(70, 200), rig); },
       [](const std::string& path) { ReadDltdvXypts(path, rig); }});
  readers.push_back(
      {"DLTdv xyzpts", "points_xyzpts.csv",
       [](const std::string& path) { WriteDltdvXyzpts(path, ManyTracks(90, 200)); },
       [](const std::string& path) { ReadDltdvXyzpts(path, &rig); }});
  readers.push_back({"project", "p.swarmproj",
                     [](const std::string& path) {
                       Project project;
                       // A selection of many tracks makes a large project.
                       for (TrackId id = 0; id < 150000; ++id) project.selection.push_back(id);
                       WriteProject(path, project);
                     },
                     [](const std::string& path) { ReadProject(path); }});
  return readers;
}

// The slowest read of each reader, printed for docs/reliability.md.
std::map<std::string, double>& SlowestRead() {
  static std::map<std::string, double> slowest;
  return slowest;
}

void PrintSlowestReads(const std::string& test) {
  for (const auto& [name, seconds] : SlowestRead()) {
    std::cout << test << ": slowest read of " << name << ": " << seconds * 1000.0 << " ms\n";
  }
  SlowestRead().clear();
}

// Reads the file; fails on anything but success or an Error that names it,
// and on taking longer than the bound.
void ExpectBoundedRead(const Reader& reader, const std::string& path, const std::string& what) {
  SCOPED_TRACE(reader.name + ": " + what);
  const auto start = std::chrono::steady_clock::now();
  try {
    reader.read(path);
  } catch (const Error& e) {
    EXPECT_NE(e.code(), ErrorCode::kInternal) << e.what();
    EXPECT_FALSE(e.message().empty());
    // Errors about the file's content name it.
    if (e.code() == ErrorCode::kParse || e.code() == ErrorCode::kValidation) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an swarmtrack::Error: " << e.what();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, kBoundSeconds);
  SlowestRead()[reader.name] = std::max(SlowestRead()[reader.name], seconds);
}

TEST(ReaderBounds, RandomMegabyteIsRefusedQuickly) {
  std::mt19937 rng(23);
  for (const Reader& reader : EveryReader()) {
    const std::string path = TempPath(reader.file_name);
    for (int trial = 0; trial < 3; ++trial) {
      std::string bytes(kMegabyte, '\0');
      for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
      // Also without NUL bytes, which most readers refuse at once, and as
      // text that looks like the format's first line.
      if (trial >= 1) {
        for (char& c : bytes) {
          if (c == '\0') c = '\n';
        }
      }
      if (trial == 2) {
        const std::string valid_start = [&] {
          reader.write(path);
          return ReadText(path).substr(0, 64);
        }();
        bytes.replace(0, valid_start.size(), valid_start);
      }
      WriteText(path, bytes);
      ExpectBoundedRead(reader, path, "random bytes, trial " + std::to_string(trial));
    }
  }
  PrintSlowestReads("random");
}

TEST(ReaderBounds, ValidMegabyteCutAnywhereIsBounded) {
  std::mt19937 rng(2312);
  for (const Reader& reader : EveryReader()) {
    const std::string path = TempPath(reader.file_name);
    reader.write(path);
    const std::string valid = ReadText(path);
    ASSERT_GT(valid.size(), kMegabyte * 9 / 10) << reader.name;
    ASSERT_LT(valid.size(), kMegabyte * 3) << reader.name;
    ExpectBoundedRead(reader, path, "the whole valid file");
    for (int cut = 0; cut < kCuts; ++cut) {
      const size_t length = rng() % valid.size();
      WriteText(path, valid.substr(0, length));
      ExpectBoundedRead(reader, path, "cut at byte " + std::to_string(length));
    }
  }
  PrintSlowestReads("cut");
}

}  // namespace
}  // namespace swarmtrack
