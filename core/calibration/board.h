#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {

enum class BoardPattern { kChessboard, kSymmetricCircles, kAsymmetricCircles };

const char* BoardPatternName(BoardPattern pattern);  // "chessboard", "circles", "acircles"
// Throws Error(kInvalidArgument) naming the accepted words.
BoardPattern ParseBoardPattern(const std::string& name);

// A calibration target. Sizes count inner corners (chessboard) or circles,
// as OpenCV does: a chessboard of 10 x 7 squares has 9 x 6 inner corners.
struct BoardSpec {
  BoardPattern pattern = BoardPattern::kChessboard;  // chessboard or circle grid
  int columns = 9;                                   // inner corners (or circles) along a row
  int rows = 6;                                      // inner corners (or circles) along a column
  double square_size = 0.025;  // corner spacing (circle spacing) in world units
  std::string units = "m";     // the unit of square_size, hence of the rig

  std::vector<std::string> Validate() const;
  int PointCount() const { return columns * rows; }
  // Board coordinates of the points, row by row, z = 0 (OpenCV's order).
  std::vector<cv::Point3f> ObjectPoints() const;
  // True when the pattern looks the same turned by 180 degrees, so the point
  // order found in two cameras may disagree.
  bool IsPointSymmetric() const;
};

// Parses "9x6" (columns x rows). Throws Error(kInvalidArgument).
void ParseBoardSize(const std::string& text, int* columns, int* rows);

struct BoardDetectionOptions {
  // Half size of the sub-pixel corner search window, in pixels.
  int subpixel_window = 5;
  // Detect on an image shrunk to at most this many pixels on its long side,
  // then refine at full size; 0 = never shrink (slow on large images).
  int detection_max_side = 1280;

  std::vector<std::string> Validate() const;
};

// Finds the board in a gray (8- or 16-bit) or colour image. Returns the
// points in ObjectPoints() order, refined to sub-pixel accuracy for a
// chessboard, or nullopt when the whole board is not visible. A chessboard
// may come out turned by 180 degrees (the list reversed): the stereo
// calibration aligns the right camera's order with the left's.
std::optional<std::vector<cv::Point2f>> DetectBoard(const cv::Mat& image, const BoardSpec& board,
                                                    const BoardDetectionOptions& options = {});

}  // namespace swarmtrack
