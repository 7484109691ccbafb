#include "core/reconstruction/stereo_detection_source.h"

#include "core/base/error.h"
#include "core/io/csv.h"

#include <algorithm>
#include <optional>

namespace swarmtrack {

DetectionSequenceSource::DetectionSequenceSource(const DetectionSequence& left,
                                                 const DetectionSequence& right)
    : left_(left), right_(right) {}

int64_t DetectionSequenceSource::FrameCount() const {
  return static_cast<int64_t>(std::max(left_.frames.size(), right_.frames.size()));
}

bool DetectionSequenceSource::Next(StereoFrame* frame) {
  if (next_ >= FrameCount()) return false;
  const auto at = [this](const DetectionSequence& sequence) {
    return next_ < static_cast<int64_t>(sequence.frames.size()) ? sequence.frames[next_]
                                                                : std::vector<Detection>{};
  };
  frame->left = at(left_);
  frame->right = at(right_);
  ++next_;
  return true;
}

// One detections CSV read one row ahead, so that a frame's rows can be
// collected without reading the whole file.
class DetectionCsvSource::Stream {
 public:
  explicit Stream(const std::string& path) : csv_(path) {
    frame_column_ = csv_.RequireColumn("frame");
    x_column_ = csv_.RequireColumn("x");
    y_column_ = csv_.RequireColumn("y");
    area_column_ = csv_.FindColumn("area");
    intensity_column_ = csv_.FindColumn("intensity");
    merged_column_ = csv_.FindColumn("merged");
    Advance();
  }

  bool AtEnd() const { return !pending_frame_.has_value(); }

  // Moves the rows of `frame` into *out (empty when the file has none).
  void Take(int64_t frame, std::vector<Detection>* out) {
    out->clear();
    while (pending_frame_ && *pending_frame_ == frame) {
      out->push_back(pending_);
      Advance();
    }
  }

 private:
  void Advance() {
    if (!csv_.Next()) {
      pending_frame_.reset();
      return;
    }
    const int64_t frame = csv_.GetInt(frame_column_);
    if (frame < 0) {
      csv_.Fail(frame_column_, "expected a frame index >= 0, found " + std::to_string(frame));
    }
    if (frame > kMaxFrameIndex) {
      csv_.Fail(frame_column_, "frame index " + std::to_string(frame) + " exceeds the maximum " +
                                   std::to_string(kMaxFrameIndex));
    }
    if (frame < previous_frame_) {
      csv_.Fail(frame_column_, "rows must be sorted by frame: frame " + std::to_string(frame) +
                                   " follows frame " + std::to_string(previous_frame_));
    }
    previous_frame_ = frame;
    Detection detection;
    detection.x = csv_.GetDouble(x_column_);
    detection.y = csv_.GetDouble(y_column_);
    if (const auto area = csv_.GetOptionalDouble(area_column_)) {
      if (*area < 0) csv_.Fail(area_column_, "expected an area >= 0, found " + FormatDouble(*area));
      detection.area = *area;
    }
    if (const auto intensity = csv_.GetOptionalDouble(intensity_column_)) {
      if (*intensity < 0 || *intensity > 1) {
        csv_.Fail(intensity_column_,
                  "expected an intensity in [0, 1], found " + FormatDouble(*intensity));
      }
      detection.intensity = *intensity;
    }
    if (const auto merged = csv_.GetOptionalInt(merged_column_)) {
      if (*merged != 0 && *merged != 1) {
        csv_.Fail(merged_column_, "expected 0 or 1, found " + std::to_string(*merged));
      }
      detection.merged = *merged == 1;
    }
    pending_ = detection;
    pending_frame_ = frame;
  }

  CsvReader csv_;
  int frame_column_ = -1, x_column_ = -1, y_column_ = -1;
  int area_column_ = -1, intensity_column_ = -1, merged_column_ = -1;
  int64_t previous_frame_ = -1;
  std::optional<int64_t> pending_frame_;
  Detection pending_;
};

DetectionCsvSource::DetectionCsvSource(const std::string& left_path, const std::string& right_path)
    : left_(std::make_unique<Stream>(left_path)), right_(std::make_unique<Stream>(right_path)) {}

DetectionCsvSource::~DetectionCsvSource() = default;

bool DetectionCsvSource::Next(StereoFrame* frame) {
  if (left_->AtEnd() && right_->AtEnd()) return false;
  left_->Take(next_, &frame->left);
  right_->Take(next_, &frame->right);
  ++next_;
  return true;
}

}  // namespace swarmtrack
