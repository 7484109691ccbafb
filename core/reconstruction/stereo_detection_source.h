#pragma once

#include "core/io/detections.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace swarmtrack {

class CsvReader;

// The detections of both cameras at one frame.
struct StereoFrame {
  std::vector<Detection> left, right;
};

// Frames in order, one at a time, so a recording never has to fit in memory.
class StereoDetectionSource {
 public:
  virtual ~StereoDetectionSource() = default;
  // Number of frames, or -1 when unknown (a stream).
  virtual int64_t FrameCount() const = 0;
  // Fills the next frame; false at the end.
  virtual bool Next(StereoFrame* frame) = 0;
};

// Frames of two in-memory detection sequences; the shorter one is padded
// with empty frames.
class DetectionSequenceSource : public StereoDetectionSource {
 public:
  // Keeps references: both sequences must outlive the source.
  DetectionSequenceSource(const DetectionSequence& left, const DetectionSequence& right);
  int64_t FrameCount() const override;
  bool Next(StereoFrame* frame) override;

 private:
  const DetectionSequence& left_;
  const DetectionSequence& right_;
  int64_t next_ = 0;
};

// Streams two detection CSV files (formats.md) frame by frame, with the same
// checks as ReadDetectionsCsv; memory does not grow with the recording.
// Throws Error(kFileNotFound / kParse) naming the file, line and column.
class DetectionCsvSource : public StereoDetectionSource {
 public:
  DetectionCsvSource(const std::string& left_path, const std::string& right_path);
  ~DetectionCsvSource() override;
  int64_t FrameCount() const override { return -1; }
  bool Next(StereoFrame* frame) override;

 private:
  class Stream;
  std::unique_ptr<Stream> left_, right_;
  int64_t next_ = 0;
};

}  // namespace swarmtrack
