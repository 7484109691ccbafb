#pragma once

// Scoring of detections against synthetic ground truth, shared by the
// detection tests.

#include "core/detection/synthetic_blobs.h"
#include "core/io/detections.h"

#include <cmath>
#include <vector>

namespace swarmtrack::testing {

struct DetectionScore {
  int isolated = 0;          // isolated true blobs
  int found = 0;             // isolated true blobs with a detection within 1 px
  int detections = 0;        // all detections
  int false_detections = 0;  // detections with no true blob within 2 radii
  double sum_squared_error = 0;

  double Recall() const { return isolated == 0 ? 0 : static_cast<double>(found) / isolated; }
  double FalseRate() const {
    return detections == 0 ? 0 : static_cast<double>(false_detections) / detections;
  }
  double RmsError() const { return found == 0 ? 0 : std::sqrt(sum_squared_error / found); }
};

inline DetectionScore ScoreDetections(const std::vector<SyntheticFrame>& truth,
                                      const DetectionSequence& detections, double radius,
                                      int first_frame = 0) {
  DetectionScore score;
  for (size_t f = first_frame; f < truth.size() && f < detections.frames.size(); ++f) {
    const auto& found = detections.frames[f];
    score.detections += static_cast<int>(found.size());
    for (const SyntheticBlob& blob : truth[f].blobs) {
      if (!blob.isolated) continue;
      ++score.isolated;
      double best = 1.0;  // match radius, pixels
      for (const Detection& detection : found) {
        best = std::min(best, std::hypot(detection.x - blob.x, detection.y - blob.y));
      }
      if (best < 1.0) {
        ++score.found;
        score.sum_squared_error += best * best;
      }
    }
    for (const Detection& detection : found) {
      bool near_truth = false;
      for (const SyntheticBlob& blob : truth[f].blobs) {
        if (std::hypot(detection.x - blob.x, detection.y - blob.y) < 2 * radius) {
          near_truth = true;
          break;
        }
      }
      if (!near_truth) ++score.false_detections;
    }
  }
  return score;
}

inline std::vector<cv::Mat> Images(const std::vector<SyntheticFrame>& frames) {
  std::vector<cv::Mat> images;
  for (const SyntheticFrame& frame : frames) images.push_back(frame.image);
  return images;
}

}  // namespace swarmtrack::testing
