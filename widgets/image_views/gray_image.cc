#include "widgets/image_views/gray_image.h"

namespace swarmtrack {

QImage GrayFrameToQImage(const cv::Mat& frame) {
  if (frame.empty()) return {};
  cv::Mat gray8 = frame;
  if (frame.depth() == CV_16U) frame.convertTo(gray8, CV_8U, 1.0 / 256.0);
  const QImage view(gray8.data, gray8.cols, gray8.rows, static_cast<int>(gray8.step),
                    QImage::Format_Grayscale8);
  return view.copy();
}

}  // namespace swarmtrack
