#include "core/reconstruction/frame_pairings.h"

#include "core/geometry/epipolar.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

// Cap on grid cells per axis, so scattered outliers cannot blow up memory.
constexpr int kMaxCellsPerAxis = 512;

// Right blobs bucketed into square cells (CSR layout).
class BlobGrid {
 public:
  BlobGrid(const std::vector<Eigen::Vector2d>& points, double min_cell) {
    if (points.empty()) return;
    lo_ = points.front();
    Eigen::Vector2d hi = lo_;
    for (const Eigen::Vector2d& p : points) {
      lo_ = lo_.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector2d extent = (hi - lo_).cwiseMax(1e-9);
    // About one blob per cell, but never thinner than the search band.
    const double typical = std::sqrt(extent.x() * extent.y() / points.size());
    cell_ = std::max({min_cell, typical, extent.maxCoeff() / kMaxCellsPerAxis});
    nx_ = std::min(kMaxCellsPerAxis, static_cast<int>(extent.x() / cell_) + 1);
    ny_ = std::min(kMaxCellsPerAxis, static_cast<int>(extent.y() / cell_) + 1);
    start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
    std::vector<int> cell_of(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      cell_of[i] = CellX(points[i].x()) + nx_ * CellY(points[i].y());
      ++start_[cell_of[i] + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(points.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < points.size(); ++i) items_[fill[cell_of[i]]++] = static_cast<int>(i);
  }

  // Calls visit(index) for every blob in a cell within `band` of the line
  // a x + b y + c = 0 (a^2 + b^2 = 1). May visit blobs slightly farther away.
  template <typename Visit>
  void VisitNearLine(const Eigen::Vector3d& line, double band, Visit visit) const {
    if (items_.empty()) return;
    const double a = line.x(), b = line.y(), c = line.z();
    // Walk along the axis the line is closer to, so each step covers few cells.
    const bool along_x = std::abs(b) >= std::abs(a);
    const int n_major = along_x ? nx_ : ny_;
    const int n_minor = along_x ? ny_ : nx_;
    const double major_lo = along_x ? lo_.x() : lo_.y();
    const double minor_lo = along_x ? lo_.y() : lo_.x();
    const double p = along_x ? a : b;  // coefficient of the major coordinate
    const double q = along_x ? b : a;  // coefficient of the minor coordinate (|q| >= 0.7)
    if (q == 0) return;
    const double half = band / std::abs(q);
    for (int i = 0; i < n_major; ++i) {
      const double u0 = major_lo + i * cell_;
      const double u1 = u0 + cell_;
      // Minor coordinate of the line at both ends of this column.
      const double v0 = -(p * u0 + c) / q;
      const double v1 = -(p * u1 + c) / q;
      const double v_lo = std::min(v0, v1) - half;
      const double v_hi = std::max(v0, v1) + half;
      const int j_lo = std::max(0, static_cast<int>(std::floor((v_lo - minor_lo) / cell_)));
      const int j_hi =
          std::min(n_minor - 1, static_cast<int>(std::floor((v_hi - minor_lo) / cell_)));
      for (int j = j_lo; j <= j_hi; ++j) {
        const int cell = along_x ? (i + nx_ * j) : (j + nx_ * i);
        for (int k = start_[cell]; k < start_[cell + 1]; ++k) visit(items_[k]);
      }
    }
  }

 private:
  int CellX(double x) const {
    return std::clamp(static_cast<int>((x - lo_.x()) / cell_), 0, nx_ - 1);
  }
  int CellY(double y) const {
    return std::clamp(static_cast<int>((y - lo_.y()) / cell_), 0, ny_ - 1);
  }

  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;
  std::vector<int> items_;
};

std::vector<Eigen::Vector2d> Undistort(const Camera& camera, const std::vector<Detection>& blobs,
                                       bool distorted) {
  std::vector<Eigen::Vector2d> ideal(blobs.size());
  for (size_t i = 0; i < blobs.size(); ++i) {
    const Eigen::Vector2d pixel(blobs[i].x, blobs[i].y);
    ideal[i] = distorted ? camera.UndistortPixel(pixel) : pixel;
  }
  return ideal;
}

// Linear triangulation, inhomogeneous form (Hartley & Zisserman, 12.2): the
// least-squares point of the four DLT equations with W = 1, by a 3x3 solve.
// Hundreds of pairings per frame make the 4x4 SVD of TriangulateLinear the
// costliest step of the reconstruction; the pairing point only feeds the
// kinetic terms (emitted tracks are triangulated again, refined). False for
// (near) parallel rays.
bool LinearPoint(const StereoRig& rig, const Eigen::Vector2d& left, const Eigen::Vector2d& right,
                 Eigen::Vector3d* point) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  const auto add = [&](const Camera& camera, const Eigen::Vector2d& x) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d row = x[i] * camera.R.row(2).transpose() - camera.R.row(i).transpose();
      const double value = camera.t[i] - x[i] * camera.t[2];
      normal += row * row.transpose();
      rhs += row * value;
    }
  };
  add(rig.left, left);
  add(rig.right, right);
  const double scale = normal.trace();
  if (!(std::abs(normal.determinant()) > 1e-10 * scale * scale * scale)) return false;
  *point = normal.inverse() * rhs;
  return point->allFinite();
}

}  // namespace

FramePairings FindPairings(const StereoRig& rig, int64_t frame, std::vector<Detection> left,
                           std::vector<Detection> right, double epipolar_threshold_px,
                           double merged_margin_px) {
  FramePairings result;
  result.frame = frame;
  result.left = std::move(left);
  result.right = std::move(right);
  const bool metric = rig.HasMetric();
  result.left_ideal = Undistort(rig.left, result.left, metric && rig.left.HasDistortion());
  result.right_ideal = Undistort(rig.right, result.right, metric && rig.right.HasDistortion());

  const double band = 2.0 * (epipolar_threshold_px + merged_margin_px);
  const BlobGrid grid(result.right_ideal, band);
  const Eigen::Matrix3d left_from_ideal =
      metric ? Eigen::Matrix3d(rig.left.K.inverse()) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d right_from_ideal =
      metric ? Eigen::Matrix3d(rig.right.K.inverse()) : Eigen::Matrix3d::Identity();
  std::vector<int> near;
  for (int l = 0; l < static_cast<int>(result.left.size()); ++l) {
    const Eigen::Vector2d& xl = result.left_ideal[l];
    Eigen::Vector3d line = rig.F * Eigen::Vector3d(xl.x(), xl.y(), 1.0);
    const double norm = line.head<2>().norm();
    if (!(norm > 0)) continue;
    line /= norm;
    near.clear();
    grid.VisitNearLine(line, band, [&](int r) { near.push_back(r); });
    std::sort(near.begin(), near.end());
    for (int r : near) {
      double cost = PairingCostIdeal(rig.F, xl, result.right_ideal[r]);
      if (result.left[l].merged || result.right[r].merged) {
        cost *= epipolar_threshold_px / (epipolar_threshold_px + merged_margin_px);
      }
      if (!(cost < epipolar_threshold_px)) continue;
      Pairing pairing;
      pairing.left = l;
      pairing.right = r;
      pairing.cost = cost;
      if (metric) {
        const Eigen::Vector3d nl = left_from_ideal * Eigen::Vector3d(xl.x(), xl.y(), 1.0);
        const Eigen::Vector3d nr =
            right_from_ideal *
            Eigen::Vector3d(result.right_ideal[r].x(), result.right_ideal[r].y(), 1.0);
        Eigen::Vector3d point;
        if (!LinearPoint(rig, nl.head<2>() / nl.z(), nr.head<2>() / nr.z(), &point)) {
          continue;
        }
        if (!rig.left.IsInFront(point) || !rig.right.IsInFront(point)) continue;
        pairing.point = point;
      }
      result.pairings.push_back(pairing);
    }
  }
  return result;
}

}  // namespace swarmtrack
