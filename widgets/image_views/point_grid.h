#pragma once

#include <QPointF>
#include <QRectF>

#include <cmath>
#include <limits>
#include <vector>

namespace swarmtrack {

// A uniform grid over image points for nearest-point queries, so hover and
// click stay O(1) with thousands of markers on screen.
class PointGrid {
 public:
  // Points outside `bounds` are clamped into the border cells.
  void Reset(const QRectF& bounds, double cell_size);
  void Insert(const QPointF& point, int index);
  // Index of the nearest point within `radius`, or -1.
  int Nearest(const QPointF& query, double radius) const;
  bool empty() const { return points_.empty(); }

 private:
  int CellOf(double value, double origin, int cells) const;

  QRectF bounds_;
  double cell_size_ = 32;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::vector<int>> cells_;  // entries index into points_
  std::vector<QPointF> points_;
  std::vector<int> indices_;
};

}  // namespace swarmtrack
