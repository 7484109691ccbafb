#include "core/tracks/tracks_csv.h"

#include "core/base/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/detections.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace swarmtrack {
namespace {

constexpr uint8_t kKnownFlags = kFlagManual | kFlagInterpolated | kFlagOneView | kFlagVerified;

// Column indices of an optional group of number columns, e.g. x,y,z.
template <int N>
struct ColumnGroup {
  int columns[N];
  bool present = false;
};

template <int N>
ColumnGroup<N> FindGroup(const CsvReader& csv, const char* const (&names)[N]) {
  ColumnGroup<N> group;
  int found = 0;
  for (int i = 0; i < N; ++i) {
    group.columns[i] = csv.FindColumn(names[i]);
    if (group.columns[i] >= 0) ++found;
  }
  if (found > 0 && found < N) {
    for (int i = 0; i < N; ++i) {
      if (group.columns[i] < 0) csv.RequireColumn(names[i]);  // throws, naming the column
    }
  }
  group.present = found == N;
  return group;
}

// Reads a group's values: all empty gives NaN, all numbers gives them.
template <int N>
Eigen::Matrix<double, N, 1> ReadGroup(const CsvReader& csv, const ColumnGroup<N>& group) {
  Eigen::Matrix<double, N, 1> value =
      Eigen::Matrix<double, N, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!group.present) return value;
  int empty = 0;
  for (int i = 0; i < N; ++i) {
    if (csv.IsEmpty(group.columns[i])) ++empty;
  }
  if (empty == N) return value;
  for (int i = 0; i < N; ++i) {
    if (csv.IsEmpty(group.columns[i])) {
      csv.Fail(group.columns[i],
               "expected a number: the other coordinates of this group are "
               "given (leave all of them empty, or none)");
    }
    value[i] = csv.GetDouble(group.columns[i]);
  }
  return value;
}

uint8_t ParseFlags(const CsvReader& csv, int column) {
  uint8_t flags = 0;
  if (column < 0 || csv.IsEmpty(column)) return flags;
  std::string_view text = csv.GetString(column);
  while (true) {
    const size_t bar = text.find('|');
    std::string_view word = text.substr(0, bar);
    while (!word.empty() && word.front() == ' ') word.remove_prefix(1);
    while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
    if (const std::optional<PointFlag> flag = ParsePointFlag(word)) {
      flags |= *flag;
    } else {
      csv.Fail(column, "unknown flag '" + std::string(word) + "'; expected words " +
                           PointFlagWordList() + " separated by '|'");
    }
    if (bar == std::string_view::npos) break;
    text.remove_prefix(bar + 1);
  }
  return flags;
}

int ReadIndex(const CsvReader& csv, int column, bool has_position, const char* position_name) {
  const std::optional<int64_t> index = csv.GetOptionalInt(column);
  if (!index) return -1;
  if (*index < 0 || *index > std::numeric_limits<int>::max()) {
    csv.Fail(column, "expected a detection index >= 0 (or empty), found " + std::to_string(*index));
  }
  if (!has_position) {
    csv.Fail(column, std::string("a detection index needs the image position ") + position_name);
  }
  return static_cast<int>(*index);
}

}  // namespace

TrackSet ReadTracksCsv(const std::string& path) {
  CsvReader csv(path);
  const int id_column = csv.RequireColumn("track_id");
  const int frame_column = csv.RequireColumn("frame");
  const ColumnGroup<3> position_columns = FindGroup(csv, {"x", "y", "z"});
  const ColumnGroup<2> left_columns = FindGroup(csv, {"left_x", "left_y"});
  const ColumnGroup<2> right_columns = FindGroup(csv, {"right_x", "right_y"});
  if (!position_columns.present && !left_columns.present && !right_columns.present) {
    throw Error(ErrorCode::kParse,
                "the header has no position columns; expected x,y,z and/or left_x,left_y "
                "and/or right_x,right_y",
                {path, 1, ""});
  }
  const int label_column = csv.FindColumn("label");
  const int flags_column = csv.FindColumn("flags");
  const int left_index_column = csv.FindColumn("left_index");
  const int right_index_column = csv.FindColumn("right_index");

  TrackSet result;
  Track current;
  bool have_current = false;
  int label_line = 0;
  const auto flush = [&] {
    if (have_current) result.Add(std::move(current));
    current = Track();
  };
  while (csv.Next()) {
    const TrackId id = csv.GetInt(id_column);
    const int64_t frame = csv.GetInt(frame_column);
    if (frame < 0 || frame > kMaxFrameIndex) {
      csv.Fail(frame_column, "expected a frame index in [0, " + std::to_string(kMaxFrameIndex) +
                                 "], found " + std::to_string(frame));
    }
    const std::string label(csv.GetString(label_column));
    if (have_current && id == current.id) {
      const FrameIndex previous = current.points.back().frame;
      if (frame == previous) {
        csv.Fail(frame_column, "duplicate row for track " + std::to_string(id) + " at frame " +
                                   std::to_string(frame));
      }
      if (frame < previous) {
        csv.Fail(frame_column, "rows must be sorted by track_id, then frame: frame " +
                                   std::to_string(frame) + " of track " + std::to_string(id) +
                                   " follows frame " + std::to_string(previous));
      }
      if (label != current.label) {
        csv.Fail(label_column, "label '" + label + "' differs from the label '" + current.label +
                                   "' of this track on line " + std::to_string(label_line));
      }
    } else {
      if (have_current && id < current.id) {
        csv.Fail(id_column, "rows must be sorted by track_id, then frame: track " +
                                std::to_string(id) + " follows track " +
                                std::to_string(current.id));
      }
      flush();
      have_current = true;
      current.id = id;
      current.label = label;
      label_line = csv.line();
    }

    TrackPoint point;
    point.frame = static_cast<FrameIndex>(frame);
    point.position = ReadGroup(csv, position_columns);
    point.left = ReadGroup(csv, left_columns);
    point.right = ReadGroup(csv, right_columns);
    if (!point.HasPosition() && !point.HasLeft() && !point.HasRight()) {
      csv.Fail(
          "the row has neither a 3D position (x,y,z) nor an image position "
          "(left_x,left_y or right_x,right_y)");
    }
    point.left_index = ReadIndex(csv, left_index_column, point.HasLeft(), "left_x,left_y");
    point.right_index = ReadIndex(csv, right_index_column, point.HasRight(), "right_x,right_y");
    point.flags = ParseFlags(csv, flags_column);
    current.points.push_back(point);
  }
  flush();
  return result;
}

namespace {

template <int N>
void CheckWritableGroup(const std::string& path, const Track& track, const TrackPoint& point,
                        const Eigen::Matrix<double, N, 1>& value, const char* name) {
  const bool all_nan = value.array().isNaN().all();
  const bool all_finite = value.allFinite();
  if (!all_nan && !all_finite) {
    throw Error(ErrorCode::kInvalidArgument,
                "track " + std::to_string(track.id) + " frame " + std::to_string(point.frame) +
                    ": " + name + " is partly unknown or infinite",
                {path, 0, ""});
  }
}

// What the reader would reject in one track (its own invariants included).
void CheckWritableTrack(const std::string& path, const Track& track) {
  const std::vector<std::string> problems = track.CheckInvariants();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front(), {path, 0, ""});
  if (track.empty()) {
    throw Error(ErrorCode::kInvalidArgument,
                "track " + std::to_string(track.id) + " has no points; the CSV cannot hold it",
                {path, 0, ""});
  }
  for (const TrackPoint& point : track.points) {
    const std::string where =
        "track " + std::to_string(track.id) + " frame " + std::to_string(point.frame) + ": ";
    CheckWritableGroup(path, track, point, point.position, "the 3D position");
    CheckWritableGroup(path, track, point, point.left, "the left image position");
    CheckWritableGroup(path, track, point, point.right, "the right image position");
    if (point.frame > kMaxFrameIndex) {
      throw Error(ErrorCode::kInvalidArgument, where + "frame too large", {path, 0, ""});
    }
    if (!point.HasPosition() && !point.HasLeft() && !point.HasRight()) {
      throw Error(ErrorCode::kInvalidArgument, where + "the point has no position at all",
                  {path, 0, ""});
    }
    if ((point.left_index >= 0 && !point.HasLeft()) ||
        (point.right_index >= 0 && !point.HasRight())) {
      throw Error(ErrorCode::kInvalidArgument,
                  where + "a detection index is set without its image position", {path, 0, ""});
    }
    if ((point.flags & ~kKnownFlags) != 0) {
      throw Error(ErrorCode::kInvalidArgument, where + "unknown flag bits", {path, 0, ""});
    }
  }
}

void CheckWritable(const std::string& path, const TrackSet& tracks) {
  const std::vector<std::string> problems = tracks.CheckInvariants();
  if (!problems.empty()) throw Error(ErrorCode::kInvalidArgument, problems.front(), {path, 0, ""});
  for (const Track& track : tracks.tracks()) CheckWritableTrack(path, track);
}

template <int N>
void WriteGroup(CsvWriter& csv, const Eigen::Matrix<double, N, 1>& value) {
  for (int i = 0; i < N; ++i) {
    if (std::isnan(value[i])) {
      csv.EmptyField();
    } else {
      csv.Field(value[i]);
    }
  }
}

void WriteIndex(CsvWriter& csv, int index) {
  if (index < 0) {
    csv.EmptyField();
  } else {
    csv.Field(index);
  }
}

}  // namespace

TracksCsvWriter::TracksCsvWriter(std::ostream& out, std::string path)
    : csv_(std::make_unique<CsvWriter>(out)), path_(std::move(path)) {
  for (const char* name : {"track_id", "frame", "x", "y", "z", "left_x", "left_y", "right_x",
                           "right_y", "label", "flags", "left_index", "right_index"}) {
    csv_->Field(name);
  }
  csv_->EndRow();
}

TracksCsvWriter::~TracksCsvWriter() = default;

void TracksCsvWriter::Write(const Track& track) {
  CheckWritableTrack(path_, track);
  if (tracks_ > 0 && track.id <= last_id_) {
    throw Error(ErrorCode::kInvalidArgument,
                "track " + std::to_string(track.id) + " comes after track " +
                    std::to_string(last_id_) + ": the CSV holds tracks in increasing id order",
                {path_, 0, ""});
  }
  WriteRows(track);
}

void TracksCsvWriter::WriteRows(const Track& track) {
  CsvWriter& csv = *csv_;
  for (const TrackPoint& point : track.points) {
    csv.Field(track.id).Field(point.frame);
    WriteGroup(csv, point.position);
    WriteGroup(csv, point.left);
    WriteGroup(csv, point.right);
    csv.Field(track.label).Field(FormatPointFlags(point.flags));
    WriteIndex(csv, point.left_index);
    WriteIndex(csv, point.right_index);
    csv.EndRow();
  }
  last_id_ = track.id;
  ++tracks_;
}

void WriteTracksCsv(const std::string& path, const TrackSet& tracks) {
  CheckWritable(path, tracks);
  WriteFileAtomically(path, [&](std::ostream& out) {
    TracksCsvWriter writer(out, path);
    for (const Track& track : tracks.tracks()) writer.WriteRows(track);
  });
}

}  // namespace swarmtrack
