#include "widgets/image_views/point_grid.h"

#include <algorithm>

namespace swarmtrack {

void PointGrid::Reset(const QRectF& bounds, double cell_size) {
  bounds_ = bounds;
  cell_size_ = std::max(1.0, cell_size);
  columns_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_size_)));
  cells_.assign(static_cast<size_t>(columns_) * rows_, {});
  points_.clear();
  indices_.clear();
}

int PointGrid::CellOf(double value, double origin, int cells) const {
  return std::clamp(static_cast<int>(std::floor((value - origin) / cell_size_)), 0, cells - 1);
}

void PointGrid::Insert(const QPointF& point, int index) {
  if (cells_.empty() || !std::isfinite(point.x()) || !std::isfinite(point.y())) return;
  const int column = CellOf(point.x(), bounds_.left(), columns_);
  const int row = CellOf(point.y(), bounds_.top(), rows_);
  cells_[static_cast<size_t>(row) * columns_ + column].push_back(static_cast<int>(points_.size()));
  points_.push_back(point);
  indices_.push_back(index);
}

int PointGrid::Nearest(const QPointF& query, double radius) const {
  if (cells_.empty()) return -1;
  const int c0 = CellOf(query.x() - radius, bounds_.left(), columns_);
  const int c1 = CellOf(query.x() + radius, bounds_.left(), columns_);
  const int r0 = CellOf(query.y() - radius, bounds_.top(), rows_);
  const int r1 = CellOf(query.y() + radius, bounds_.top(), rows_);
  double best = radius * radius;
  int best_index = -1;
  for (int row = r0; row <= r1; ++row) {
    for (int column = c0; column <= c1; ++column) {
      for (int entry : cells_[static_cast<size_t>(row) * columns_ + column]) {
        const QPointF d = points_[entry] - query;
        const double distance = d.x() * d.x() + d.y() * d.y();
        if (distance <= best) {
          best = distance;
          best_index = indices_[entry];
        }
      }
    }
  }
  return best_index;
}

}  // namespace swarmtrack
