#pragma once

#include <QImage>
#include <opencv2/core/mat.hpp>

namespace swarmtrack {

// A deep copy of a one-channel 8- or 16-bit frame (16-bit scaled to 8) as a
// Format_Grayscale8 image; null for an empty Mat. Frames from a source may
// live in its cache, so the copy is needed.
QImage GrayFrameToQImage(const cv::Mat& frame);

}  // namespace swarmtrack
