#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace swarmtrack {

// One blob found in one image.
struct Detection {
  double x = 0;  // pixel centre, distorted image coordinates (x right)
  double y = 0;  // pixel centre, distorted image coordinates (y down)
  double area = std::numeric_limits<double>::quiet_NaN();  // pixels, NaN if unknown
  double intensity =
      std::numeric_limits<double>::quiet_NaN();  // mean contrast 0..1, NaN if unknown
  bool merged = false;                           // likely several objects seen as one blob
};

// The detections of one camera. frames[f] lists frame f's detections; the
// position in that vector is the detection index that tracks refer to.
struct DetectionSequence {
  std::vector<std::vector<Detection>> frames;

  int64_t TotalCount() const;
};

// Largest frame index the readers accept: 5.5 hours at 100 frames per
// second in one file. Guards against absurd allocations from a corrupt file:
// a detections file naming this frame costs 48 MB of empty frames (10 million
// cost 240 MB and over 2 s under AddressSanitizer, a fuzzing timeout).
constexpr int kMaxFrameIndex = 2'000'000;

// Reads the detections CSV of formats.md (`frame,x,y[,area,intensity][,merged]`).
// frames.size() is the last frame with a detection + 1: trailing frames
// without detections cannot be told apart from the end of the sequence.
// Throws Error(kParse) naming the line and column for unsorted frames, bad or
// non-finite numbers, frame < 0, area < 0, intensity outside [0, 1] and
// merged other than 0/1.
DetectionSequence ReadDetectionsCsv(const std::string& path);

// Writes the detections CSV with the optional `merged` column at the end,
// atomically (temporary file, then rename). Throws Error(kInvalidArgument) on
// values the reader would reject, and Error(kIo) on write failure.
void WriteDetectionsCsv(const std::string& path, const DetectionSequence& detections);

}  // namespace swarmtrack
