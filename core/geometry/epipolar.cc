#include "core/geometry/epipolar.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack {
namespace {

// Bisection steps to place a curve end on the image border (1e-9 of a step).
constexpr int kBorderBisections = 32;
// Border samples used to bound the ideal-pixel region that maps into the image.
constexpr int kBorderSamplesPerEdge = 64;

Eigen::Vector3d Homogeneous(const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 1.0); }

Eigen::Vector3d NormalizeLine(const Eigen::Vector3d& line) {
  const double norm = line.head<2>().norm();
  // A pixel at the epipole has no epipolar line; the zero line gives distance 0.
  return norm > 0.0 ? Eigen::Vector3d(line / norm) : Eigen::Vector3d::Zero();
}

// Bounding box, in ideal pixels, of the distorted image border (lens
// distortion moves the border, so the ideal line must be sampled beyond it).
void IdealImageBox(const Camera& camera, Eigen::Vector2d* min_corner, Eigen::Vector2d* max_corner) {
  const Eigen::Vector2d lo(-0.5, -0.5);
  const Eigen::Vector2d hi(camera.width - 0.5, camera.height - 0.5);
  *min_corner = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  *max_corner = -*min_corner;
  for (int i = 0; i <= kBorderSamplesPerEdge; ++i) {
    const double f = static_cast<double>(i) / kBorderSamplesPerEdge;
    const Eigen::Vector2d along = lo + f * (hi - lo);
    for (const Eigen::Vector2d& border :
         {Eigen::Vector2d(along.x(), lo.y()), Eigen::Vector2d(along.x(), hi.y()),
          Eigen::Vector2d(lo.x(), along.y()), Eigen::Vector2d(hi.x(), along.y())}) {
      const Eigen::Vector2d ideal = camera.UndistortPixel(border);
      *min_corner = min_corner->cwiseMin(ideal);
      *max_corner = max_corner->cwiseMax(ideal);
    }
  }
}

}  // namespace

Eigen::Vector3d EpipolarLine(const StereoRig& rig, View from, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d ideal = Homogeneous(CameraOf(rig, from).UndistortPixel(pixel));
  return NormalizeLine(from == View::kLeft ? Eigen::Vector3d(rig.F * ideal)
                                           : Eigen::Vector3d(rig.F.transpose() * ideal));
}

double EpipolarDistance(const StereoRig& rig, View from, const Eigen::Vector2d& from_pixel,
                        const Eigen::Vector2d& to_pixel) {
  const Eigen::Vector3d line = EpipolarLine(rig, from, from_pixel);
  const Eigen::Vector2d to_ideal = CameraOf(rig, OtherView(from)).UndistortPixel(to_pixel);
  return std::abs(line.dot(Homogeneous(to_ideal)));
}

double PairingCost(const StereoRig& rig, const Eigen::Vector2d& left_pixel,
                   const Eigen::Vector2d& right_pixel) {
  return PairingCostIdeal(rig.F, rig.left.UndistortPixel(left_pixel),
                          rig.right.UndistortPixel(right_pixel));
}

double PairingCostIdeal(const Eigen::Matrix3d& F, const Eigen::Vector2d& left_ideal,
                        const Eigen::Vector2d& right_ideal) {
  const Eigen::Vector3d left = Homogeneous(left_ideal);
  const Eigen::Vector3d right = Homogeneous(right_ideal);
  const Eigen::Vector3d line_in_right = F * left;
  const Eigen::Vector3d line_in_left = F.transpose() * right;
  // Both distances share the numerator x_r^T F x_l.
  const double algebraic = std::abs(right.dot(line_in_right));
  const double norm_right = line_in_right.head<2>().norm();
  const double norm_left = line_in_left.head<2>().norm();
  const double distance_right = norm_right > 0.0 ? algebraic / norm_right : 0.0;
  const double distance_left = norm_left > 0.0 ? algebraic / norm_left : 0.0;
  return 0.5 * (distance_right + distance_left);
}

std::vector<Eigen::Vector2d> EpipolarCurve(const StereoRig& rig, View from,
                                           const Eigen::Vector2d& pixel, double step_px) {
  std::vector<Eigen::Vector2d> best;
  const Eigen::Vector3d line = EpipolarLine(rig, from, pixel);
  const Camera& to = CameraOf(rig, OtherView(from));
  if (line.head<2>().norm() == 0.0 || !(step_px > 0.0) || to.width <= 0 || to.height <= 0) {
    return best;
  }
  Eigen::Vector2d box_min, box_max;
  IdealImageBox(to, &box_min, &box_max);
  const Eigen::Vector2d box_center = 0.5 * (box_min + box_max);
  const double half_length = 0.5 * (box_max - box_min).norm() + 2.0 * step_px;
  const Eigen::Vector2d normal = line.head<2>();
  const Eigen::Vector2d direction(-normal.y(), normal.x());
  // Foot of the perpendicular from the box centre onto the line.
  const Eigen::Vector2d foot = box_center - line.dot(Homogeneous(box_center)) * normal;
  auto curve_at = [&](double s) { return to.DistortPixel(foot + s * direction); };
  auto border_between = [&](double inside_s, double outside_s) {
    for (int i = 0; i < kBorderBisections; ++i) {
      const double mid = 0.5 * (inside_s + outside_s);
      (to.IsInImage(curve_at(mid)) ? inside_s : outside_s) = mid;
    }
    return curve_at(inside_s);
  };

  // Strong distortion can fold far-away parts of the line back into the
  // image; the longest inside run is the physical curve.
  std::vector<Eigen::Vector2d> run;
  const int samples = static_cast<int>(std::ceil(2.0 * half_length / step_px));
  double previous_s = -half_length;
  bool previous_inside = false;
  for (int i = 0; i <= samples; ++i) {
    const double s = -half_length + i * (2.0 * half_length / samples);
    const Eigen::Vector2d point = curve_at(s);
    const bool inside = to.IsInImage(point);
    if (inside && !previous_inside && i > 0) run.push_back(border_between(s, previous_s));
    if (inside) run.push_back(point);
    if (!inside && previous_inside) run.push_back(border_between(previous_s, s));
    if ((!inside || i == samples) && !run.empty()) {
      if (run.size() > best.size()) best.swap(run);
      run.clear();
    }
    previous_s = s;
    previous_inside = inside;
  }
  return best;
}

}  // namespace swarmtrack
