#pragma once

#include "core/reconstruction/cost_terms.h"
#include "core/reconstruction/frame_pairings.h"
#include "core/reconstruction/reconstruction_options.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace swarmtrack {

// Spatial hash of a frame's pairings on their kinetic positions: 3D points
// for NN/SM, left-image positions for IMNN/IMSM (the left term alone is a
// lower bound of the image-plane distance). Cells are eps_k wide, so every
// pairing within eps_k of a query lies in the 3^d cells around it.
class PairingIndex {
 public:
  PairingIndex(KineticModel model, const FramePairings& frame, double cell)
      : model_(model), dims_(IsMetricModel(model) ? 3 : 2), cell_(cell) {
    const int count = static_cast<int>(frame.pairings.size());
    positions_.resize(count);
    entries_.resize(count);
    for (int p = 0; p < count; ++p) {
      positions_[p] = KineticPositionOf(model, frame, p);
      entries_[p] = {Key(Cell(positions_[p])), p};
    }
    std::sort(entries_.begin(), entries_.end());
  }

  const KineticPosition& position(int pairing) const { return positions_[pairing]; }

  // Calls visit(pairing, distance) for every pairing within `radius` (<= cell) of `center`.
  template <typename Visit>
  void VisitNear(const KineticPosition& center, double radius, Visit visit) const {
    const Eigen::Vector3i base = Cell(center);
    const int dz_range = dims_ == 3 ? 1 : 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -dz_range; dz <= dz_range; ++dz) {
          const int64_t key = Key(base + Eigen::Vector3i(dx, dy, dz));
          auto it = std::lower_bound(entries_.begin(), entries_.end(),
                                     std::make_pair(key, std::numeric_limits<int>::min()));
          for (; it != entries_.end() && it->first == key; ++it) {
            const double distance = KineticDistance(model_, positions_[it->second], center);
            if (distance <= radius) visit(it->second, distance);
          }
        }
      }
    }
  }

 private:
  static constexpr int kCellBias = 1 << 20;

  Eigen::Vector3i Cell(const KineticPosition& position) const {
    Eigen::Vector3i cell = Eigen::Vector3i::Zero();
    for (int d = 0; d < dims_; ++d) {
      const double scaled = std::floor(position[d] / cell_);
      cell[d] = static_cast<int>(std::clamp(scaled, -double(kCellBias - 2), double(kCellBias - 2)));
    }
    return cell;
  }
  static int64_t Key(const Eigen::Vector3i& cell) {
    return (int64_t(cell.x() + kCellBias) << 42) | (int64_t(cell.y() + kCellBias) << 21) |
           int64_t(cell.z() + kCellBias);
  }

  KineticModel model_;
  int dims_;
  double cell_;
  std::vector<KineticPosition> positions_;
  std::vector<std::pair<int64_t, int>> entries_;  // (cell key, pairing), sorted
};

}  // namespace swarmtrack
