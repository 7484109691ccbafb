#include "core/tracks/dltdv_io.h"

#include "core/base/error.h"
#include "core/geometry/triangulation.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/detections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace swarmtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool IsMissing(std::string_view text) {
  text = Trim(text);
  return text.empty() || text == "NaN" || text == "nan" || text == "NAN";
}

// Checks the header against `expected(i)` for every column; the column
// count must be a positive multiple of `group`.
template <typename Expected>
int CheckHeader(const CsvReader& csv, int group, const char* example, Expected expected) {
  const std::vector<std::string>& header = csv.header();
  const int columns = static_cast<int>(header.size());
  for (int i = 0; i < columns; ++i) {
    const std::string name = expected(i);
    if (Trim(header[i]) != name) {
      throw Error(ErrorCode::kParse,
                  "header column " + std::to_string(i + 1) + " is '" + header[i] + "', expected '" +
                      name + "' (DLTdv columns " + example + ")",
                  {csv.source(), 1, header[i]});
    }
  }
  if (columns == 0 || columns % group != 0) {
    throw Error(ErrorCode::kParse,
                "the header has " + std::to_string(columns) + " columns, expected a multiple of " +
                    std::to_string(group) + " (DLTdv columns " + example + ")",
                {csv.source(), 1, ""});
  }
  return columns / group;
}

// Reads `n` values starting at `first`: all missing gives NaN, all numbers gives them.
template <int N>
Eigen::Matrix<double, N, 1> ReadValues(const CsvReader& csv, int first) {
  int missing = 0;
  for (int i = 0; i < N; ++i) {
    if (IsMissing(csv.GetString(first + i))) ++missing;
  }
  Eigen::Matrix<double, N, 1> value = Eigen::Matrix<double, N, 1>::Constant(kNaN);
  if (missing == N) return value;
  for (int i = 0; i < N; ++i) {
    if (IsMissing(csv.GetString(first + i))) {
      csv.Fail(first + i,
               "expected a number: the other coordinates of this point are given (all NaN, or "
               "none)");
    }
    value[i] = csv.GetDouble(first + i);
  }
  return value;
}

// Reads rows into tracks 0..points-1; `fill` sets a point from the row.
template <typename Fill>
TrackSet ReadRows(CsvReader& csv, int points, Fill fill) {
  std::vector<Track> tracks(points);
  for (int k = 0; k < points; ++k) tracks[k].id = k;
  const int columns = static_cast<int>(csv.header().size());
  int64_t frame = -1;
  while (csv.Next()) {
    ++frame;
    if (frame > kMaxFrameIndex) {
      csv.Fail("more than " + std::to_string(kMaxFrameIndex) + " frames");
    }
    if (csv.field_count() != columns) {
      csv.Fail("expected " + std::to_string(columns) + " fields (one per header column), found " +
               std::to_string(csv.field_count()));
    }
    for (int k = 0; k < points; ++k) {
      TrackPoint point;
      point.frame = static_cast<FrameIndex>(frame);
      if (fill(k, &point)) tracks[k].points.push_back(point);
    }
  }
  TrackSet result;
  for (Track& track : tracks) {
    if (!track.empty()) result.Add(std::move(track));
  }
  return result;
}

void CheckWritable(const std::string& path, const TrackSet& tracks) {
  const std::vector<std::string> problems = tracks.CheckInvariants();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front(), {path, 0, ""});
  if (tracks.MaxFrame() > kMaxFrameIndex) {
    throw Error(ErrorCode::kInvalidArgument, "a frame is beyond " + std::to_string(kMaxFrameIndex),
                {path, 0, ""});
  }
}

void WriteValue(CsvWriter& csv, double value) {
  if (std::isnan(value)) {
    csv.Field(std::string_view("NaN"));
  } else {
    csv.Field(value);
  }
}

// Writes one row per frame; `write` emits the fields of one track at a frame (point may be null).
template <typename Write>
void WriteRows(std::ostream& out, const TrackSet& tracks, const std::vector<std::string>& header,
               Write write) {
  CsvWriter csv(out);
  for (const std::string& name : header) csv.Field(name);
  csv.EndRow();
  std::vector<size_t> cursor(tracks.size(), 0);
  const FrameIndex last = tracks.MaxFrame();
  for (FrameIndex frame = 0; frame <= last; ++frame) {
    for (size_t k = 0; k < tracks.size(); ++k) {
      const Track& track = tracks.tracks()[k];
      const TrackPoint* point = nullptr;
      if (cursor[k] < track.size() && track.points[cursor[k]].frame == frame) {
        point = &track.points[cursor[k]++];
      }
      write(csv, point);
    }
    csv.EndRow();
  }
}

std::string XyName(int column) {
  return "pt" + std::to_string(column / 4 + 1) + "_cam" + std::to_string((column % 4) / 2 + 1) +
         (column % 2 == 0 ? "_X" : "_Y");
}

std::string XyzName(int column) {
  static const char* const kAxes[] = {"_X", "_Y", "_Z"};
  return "pt" + std::to_string(column / 3 + 1) + kAxes[column % 3];
}

}  // namespace

std::string DltdvPrefix(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  std::string prefix = path;
  const auto strip = [&](std::string_view suffix) {
    if (prefix.size() - name_start < suffix.size()) return false;
    if (prefix.compare(prefix.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
    prefix.resize(prefix.size() - suffix.size());
    return true;
  };
  strip(".csv");
  for (const char* name : {"xypts", "xyzpts", "xyzres", "offsets", "track_ids"}) {
    if (strip(name)) {
      if (!strip("_")) strip("-");
      break;
    }
  }
  return prefix;
}

DltdvFiles DltdvFileNames(const std::string& prefix) {
  // A bare folder ("out/") gets DLTdv8's own names without a separator.
  const bool bare = prefix.empty() || prefix.back() == '/';
  const std::string start = bare ? prefix : prefix + "_";
  return {start + "xypts.csv", start + "xyzpts.csv", start + "xyzres.csv", start + "offsets.csv",
          start + "track_ids.csv"};
}

Eigen::Vector2d ToDltPixel(const Eigen::Vector2d& pixel, int image_height) {
  return {pixel.x(), image_height - pixel.y()};
}

Eigen::Vector2d FromDltPixel(const Eigen::Vector2d& dlt_pixel, int image_height) {
  return {dlt_pixel.x(), image_height - dlt_pixel.y()};
}

void WriteDltdvXypts(const std::string& path, const TrackSet& tracks, const StereoRig& rig) {
  CheckWritable(path, tracks);
  std::vector<std::string> header;
  for (int i = 0; i < static_cast<int>(tracks.size()) * 4; ++i) header.push_back(XyName(i));
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteRows(out, tracks, header, [&](CsvWriter& csv, const TrackPoint* point) {
      const auto write = [&](bool known, const Eigen::Vector2d& pixel, int height) {
        const Eigen::Vector2d dlt =
            known ? ToDltPixel(pixel, height) : Eigen::Vector2d::Constant(kNaN);
        WriteValue(csv, dlt.x());
        WriteValue(csv, dlt.y());
      };
      write(point != nullptr && point->HasLeft(), point ? point->left : Eigen::Vector2d(),
            rig.left.height);
      write(point != nullptr && point->HasRight(), point ? point->right : Eigen::Vector2d(),
            rig.right.height);
    });
  });
}

void WriteDltdvXyzpts(const std::string& path, const TrackSet& tracks) {
  CheckWritable(path, tracks);
  std::vector<std::string> header;
  for (int i = 0; i < static_cast<int>(tracks.size()) * 3; ++i) header.push_back(XyzName(i));
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteRows(out, tracks, header, [&](CsvWriter& csv, const TrackPoint* point) {
      for (int i = 0; i < 3; ++i) WriteValue(csv, point != nullptr ? point->position[i] : kNaN);
    });
  });
}

void WriteDltdvXyzres(const std::string& path, const TrackSet& tracks, const StereoRig* rig) {
  CheckWritable(path, tracks);
  std::vector<std::string> header;
  for (size_t k = 0; k < tracks.size(); ++k)
    header.push_back("pt" + std::to_string(k + 1) + "_dltres");
  const bool metric = rig != nullptr && rig->HasMetric();
  WriteFileAtomically(path, [&](std::ostream& out) {
    WriteRows(out, tracks, header, [&](CsvWriter& csv, const TrackPoint* point) {
      double residual = kNaN;
      if (metric && point != nullptr && point->HasPosition() && point->HasLeft() &&
          point->HasRight() && rig->left.IsInFront(point->position) &&
          rig->right.IsInFront(point->position)) {
        const double left = (rig->left.Project(point->position) - point->left).squaredNorm();
        const double right = (rig->right.Project(point->position) - point->right).squaredNorm();
        residual = std::sqrt((left + right) / 2);
      }
      WriteValue(csv, residual);
    });
  });
}

void WriteDltdvOffsets(const std::string& path, const TrackSet& tracks) {
  CheckWritable(path, tracks);
  WriteFileAtomically(path, [&](std::ostream& out) {
    CsvWriter csv(out);
    csv.Field(std::string_view("cam1_offset")).Field(std::string_view("cam2_offset"));
    csv.EndRow();
    for (FrameIndex frame = 0; frame <= tracks.MaxFrame(); ++frame) {
      csv.Field(0).Field(0);
      csv.EndRow();
    }
  });
}

void WriteDltdvTrackIds(const std::string& path, const TrackSet& tracks) {
  CheckWritable(path, tracks);
  WriteFileAtomically(path, [&](std::ostream& out) {
    CsvWriter csv(out);
    csv.Field(std::string_view("point")).Field(std::string_view("track_id"));
    csv.Field(std::string_view("label"));
    csv.EndRow();
    int k = 0;
    for (const Track& track : tracks.tracks()) {
      csv.Field("pt" + std::to_string(++k)).Field(static_cast<int64_t>(track.id));
      csv.Field(track.label);
      csv.EndRow();
    }
  });
}

TrackSet ReadDltdvXypts(const std::string& path, const StereoRig& rig) {
  CsvReader csv(path);
  const std::vector<std::string>& header = csv.header();
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i].find("_cam3_") != std::string::npos) {
      throw Error(ErrorCode::kParse,
                  "the file has more than two cameras ('" + header[i] +
                      "'); SwarmTrack reads exactly two (cam1 = left, cam2 = right)",
                  {path, 1, header[i]});
    }
  }
  const int points = CheckHeader(csv, 4, "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y,...", XyName);
  return ReadRows(csv, points, [&](int k, TrackPoint* point) {
    const Eigen::Vector2d left = ReadValues<2>(csv, 4 * k);
    const Eigen::Vector2d right = ReadValues<2>(csv, 4 * k + 2);
    if (!left.hasNaN()) point->left = FromDltPixel(left, rig.left.height);
    if (!right.hasNaN()) point->right = FromDltPixel(right, rig.right.height);
    if (!point->HasLeft() && !point->HasRight()) return false;
    if (rig.HasMetric() && point->HasLeft() && point->HasRight()) {
      const Triangulation triangulation = Triangulate(rig, point->left, point->right);
      if (!triangulation.ok || triangulation.behind_camera) {
        throw Error(ErrorCode::kValidation,
                    "point " + std::to_string(k + 1) +
                        ": the two image positions do not triangulate to a point in front of "
                        "both cameras (wrong rig or swapped cameras?)",
                    {path, csv.line(), XyName(4 * k)});
      }
      point->position = triangulation.point;
    }
    return true;
  });
}

TrackSet ReadDltdvXyzpts(const std::string& path, const StereoRig* rig) {
  CsvReader csv(path);
  const int points = CheckHeader(csv, 3, "pt1_X,pt1_Y,pt1_Z,...", XyzName);
  const bool project = rig != nullptr && rig->HasMetric();
  return ReadRows(csv, points, [&](int k, TrackPoint* point) {
    point->position = ReadValues<3>(csv, 3 * k);
    if (!point->HasPosition()) return false;
    if (project && rig->left.IsInFront(point->position) && rig->right.IsInFront(point->position)) {
      point->left = rig->left.Project(point->position);
      point->right = rig->right.Project(point->position);
    }
    return true;
  });
}

}  // namespace swarmtrack
