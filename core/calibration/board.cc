#include "core/calibration/board.h"

#include "core/base/error.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace swarmtrack {

const char* BoardPatternName(BoardPattern pattern) {
  switch (pattern) {
    case BoardPattern::kChessboard:
      return "chessboard";
    case BoardPattern::kSymmetricCircles:
      return "circles";
    case BoardPattern::kAsymmetricCircles:
      return "acircles";
  }
  return "chessboard";
}

BoardPattern ParseBoardPattern(const std::string& name) {
  for (BoardPattern pattern : {BoardPattern::kChessboard, BoardPattern::kSymmetricCircles,
                               BoardPattern::kAsymmetricCircles}) {
    if (name == BoardPatternName(pattern)) return pattern;
  }
  throw Error(ErrorCode::kInvalidArgument,
              "unknown board pattern '" + name + "': expected chessboard, circles or acircles");
}

std::vector<std::string> BoardSpec::Validate() const {
  std::vector<std::string> problems;
  const int minimum = pattern == BoardPattern::kChessboard ? 3 : 2;
  if (columns < minimum || rows < minimum) {
    std::ostringstream text;
    text << "board size " << columns << "x" << rows << ": both counts must be at least " << minimum
         << (pattern == BoardPattern::kChessboard ? " inner corners" : " circles");
    problems.push_back(text.str());
  }
  if (columns > 200 || rows > 200) problems.push_back("board size: at most 200 points per side");
  if (!(square_size > 0) || !std::isfinite(square_size)) {
    problems.push_back("square size must be a positive length");
  }
  if (units.empty()) problems.push_back("units must not be empty");
  return problems;
}

std::vector<cv::Point3f> BoardSpec::ObjectPoints() const {
  std::vector<cv::Point3f> points;
  points.reserve(PointCount());
  const float s = static_cast<float>(square_size);
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      if (pattern == BoardPattern::kAsymmetricCircles) {
        points.emplace_back((2 * column + row % 2) * s, row * s, 0.0f);
      } else {
        points.emplace_back(column * s, row * s, 0.0f);
      }
    }
  }
  return points;
}

bool BoardSpec::IsPointSymmetric() const {
  if (pattern == BoardPattern::kAsymmetricCircles) return false;
  return columns % 2 == rows % 2;
}

void ParseBoardSize(const std::string& text, int* columns, int* rows) {
  const size_t x = text.find_first_of("xX");
  size_t used_columns = 0, used_rows = 0;
  bool ok = x != std::string::npos && x > 0 && x + 1 < text.size();
  if (ok) {
    try {
      *columns = std::stoi(text.substr(0, x), &used_columns);
      *rows = std::stoi(text.substr(x + 1), &used_rows);
      ok = used_columns == x && used_rows == text.size() - x - 1;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw Error(ErrorCode::kInvalidArgument,
                "board size '" + text + "': expected COLUMNSxROWS of inner corners, e.g. 9x6");
  }
}

std::vector<std::string> BoardDetectionOptions::Validate() const {
  std::vector<std::string> problems;
  if (subpixel_window < 1 || subpixel_window > 50) {
    problems.push_back("subpixel_window must be between 1 and 50 pixels");
  }
  if (detection_max_side != 0 && detection_max_side < 320) {
    problems.push_back("detection_max_side must be 0 (never shrink) or at least 320 pixels");
  }
  return problems;
}

namespace {

cv::Mat ToGray8(const cv::Mat& image) {
  cv::Mat gray = image;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  }
  if (gray.depth() != CV_8U) {
    cv::Mat scaled;
    cv::normalize(gray, scaled, 0, 255, cv::NORM_MINMAX, CV_8U);
    gray = scaled;
  }
  return gray;
}

bool FindPattern(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* points) {
  const cv::Size size(board.columns, board.rows);
  switch (board.pattern) {
    case BoardPattern::kChessboard:
      // The sector-based detector fails in a bounded time (about 0.2 s at
      // 640x480); the classic one can take seconds on each frame that shows
      // a partial board or a board of another size.
      return cv::findChessboardCornersSB(gray, size, *points, cv::CALIB_CB_NORMALIZE_IMAGE);
    case BoardPattern::kSymmetricCircles:
      return cv::findCirclesGrid(gray, size, *points, cv::CALIB_CB_SYMMETRIC_GRID);
    case BoardPattern::kAsymmetricCircles:
      return cv::findCirclesGrid(gray, size, *points, cv::CALIB_CB_ASYMMETRIC_GRID);
  }
  return false;
}

}  // namespace

std::optional<std::vector<cv::Point2f>> DetectBoard(const cv::Mat& image, const BoardSpec& board,
                                                    const BoardDetectionOptions& options) {
  if (image.empty()) return std::nullopt;
  const cv::Mat gray = ToGray8(image);
  const int long_side = std::max(gray.cols, gray.rows);
  double scale = 1.0;
  cv::Mat search = gray;
  if (options.detection_max_side > 0 && long_side > options.detection_max_side) {
    scale = static_cast<double>(options.detection_max_side) / long_side;
    cv::resize(gray, search, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  std::vector<cv::Point2f> points;
  if (!FindPattern(search, board, &points) ||
      static_cast<int>(points.size()) != board.PointCount()) {
    return std::nullopt;
  }
  if (scale != 1.0) {
    for (cv::Point2f& point : points) {
      // Pixel centres: (x + 0.5) / scale - 0.5 maps the shrunk grid back.
      point.x = static_cast<float>((point.x + 0.5) / scale - 0.5);
      point.y = static_cast<float>((point.y + 0.5) / scale - 0.5);
    }
  }
  if (board.pattern == BoardPattern::kChessboard) {
    // The window must stay inside one square, or it locks onto a neighbour.
    double spacing = 1e9;
    for (int row = 0; row < board.rows; ++row) {
      for (int column = 0; column + 1 < board.columns; ++column) {
        const int i = row * board.columns + column;
        spacing = std::min(spacing, static_cast<double>(cv::norm(points[i + 1] - points[i])));
      }
    }
    const int window =
        std::max(1, std::min(options.subpixel_window, static_cast<int>(spacing * 0.4)));
    cv::cornerSubPix(gray, points, cv::Size(window, window), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 40, 0.001));
  }
  return points;
}

}  // namespace swarmtrack
