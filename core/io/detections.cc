#include "core/io/detections.h"

#include "core/base/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

#include <cmath>

namespace swarmtrack {

int64_t DetectionSequence::TotalCount() const {
  int64_t count = 0;
  for (const auto& frame : frames) count += static_cast<int64_t>(frame.size());
  return count;
}

DetectionSequence ReadDetectionsCsv(const std::string& path) {
  CsvReader csv(path);
  const int frame_column = csv.RequireColumn("frame");
  const int x_column = csv.RequireColumn("x");
  const int y_column = csv.RequireColumn("y");
  const int area_column = csv.FindColumn("area");
  const int intensity_column = csv.FindColumn("intensity");
  const int merged_column = csv.FindColumn("merged");

  DetectionSequence result;
  int64_t previous_frame = -1;
  while (csv.Next()) {
    const int64_t frame = csv.GetInt(frame_column);
    if (frame < 0)
      csv.Fail(frame_column, "expected a frame index >= 0, found " + std::to_string(frame));
    if (frame > kMaxFrameIndex) {
      csv.Fail(frame_column, "frame index " + std::to_string(frame) + " exceeds the maximum " +
                                 std::to_string(kMaxFrameIndex));
    }
    if (frame < previous_frame) {
      csv.Fail(frame_column, "rows must be sorted by frame: frame " + std::to_string(frame) +
                                 " follows frame " + std::to_string(previous_frame));
    }
    previous_frame = frame;

    Detection detection;
    detection.x = csv.GetDouble(x_column);
    detection.y = csv.GetDouble(y_column);
    if (const auto area = csv.GetOptionalDouble(area_column)) {
      if (*area < 0) csv.Fail(area_column, "expected an area >= 0, found " + FormatDouble(*area));
      detection.area = *area;
    }
    if (const auto intensity = csv.GetOptionalDouble(intensity_column)) {
      if (*intensity < 0 || *intensity > 1) {
        csv.Fail(intensity_column,
                 "expected an intensity in [0, 1], found " + FormatDouble(*intensity));
      }
      detection.intensity = *intensity;
    }
    if (const auto merged = csv.GetOptionalInt(merged_column)) {
      if (*merged != 0 && *merged != 1) {
        csv.Fail(merged_column, "expected 0 or 1, found " + std::to_string(*merged));
      }
      detection.merged = *merged == 1;
    }
    if (static_cast<int64_t>(result.frames.size()) <= frame) result.frames.resize(frame + 1);
    result.frames[frame].push_back(detection);
  }
  return result;
}

namespace {

void CheckWritable(const std::string& path, size_t frame, const Detection& detection) {
  const auto fail = [&](const std::string& what) {
    throw Error(ErrorCode::kInvalidArgument,
                "detection in frame " + std::to_string(frame) + " has " + what, {path, 0, ""});
  };
  if (!std::isfinite(detection.x) || !std::isfinite(detection.y)) fail("a non-finite position");
  if (!std::isnan(detection.area) && !(detection.area >= 0 && std::isfinite(detection.area))) {
    fail("an area that is negative or infinite");
  }
  if (!std::isnan(detection.intensity) && !(detection.intensity >= 0 && detection.intensity <= 1)) {
    fail("an intensity outside [0, 1]");
  }
}

}  // namespace

void WriteDetectionsCsv(const std::string& path, const DetectionSequence& detections) {
  if (detections.frames.size() > static_cast<size_t>(kMaxFrameIndex) + 1) {
    throw Error(ErrorCode::kInvalidArgument, "too many frames for the detections format",
                {path, 0, ""});
  }
  for (size_t f = 0; f < detections.frames.size(); ++f) {
    for (const Detection& detection : detections.frames[f]) CheckWritable(path, f, detection);
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    CsvWriter csv(out);
    csv.Field("frame").Field("x").Field("y").Field("area").Field("intensity").Field("merged");
    csv.EndRow();
    for (size_t f = 0; f < detections.frames.size(); ++f) {
      for (const Detection& detection : detections.frames[f]) {
        csv.Field(static_cast<int64_t>(f)).Field(detection.x).Field(detection.y);
        if (std::isnan(detection.area)) {
          csv.EmptyField();
        } else {
          csv.Field(detection.area);
        }
        if (std::isnan(detection.intensity)) {
          csv.EmptyField();
        } else {
          csv.Field(detection.intensity);
        }
        csv.Field(detection.merged ? 1 : 0);
        csv.EndRow();
      }
    }
  });
}

}  // namespace swarmtrack
