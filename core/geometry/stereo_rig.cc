#include "core/geometry/stereo_rig.h"

#include <Eigen/LU>

namespace swarmtrack {
namespace {

Eigen::Matrix3d CrossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d RelativeRotationOf(const Camera& left, const Camera& right) {
  return right.R * left.R.transpose();
}

Eigen::Vector3d RelativeTranslationOf(const Camera& left, const Camera& right) {
  return right.t - RelativeRotationOf(left, right) * left.t;
}

}  // namespace

Eigen::Matrix3d FundamentalFromCameras(const Camera& left, const Camera& right) {
  const Eigen::Matrix3d essential =
      CrossMatrix(RelativeTranslationOf(left, right)) * RelativeRotationOf(left, right);
  const Eigen::Matrix3d fundamental = right.K.inverse().transpose() * essential * left.K.inverse();
  const double norm = fundamental.norm();
  return norm > 0.0 ? Eigen::Matrix3d(fundamental / norm) : fundamental;
}

void StereoRig::UpdateFundamental() { F = FundamentalFromCameras(left, right); }

Eigen::Matrix3d StereoRig::Essential() const {
  return CrossMatrix(RelativeTranslation()) * RelativeRotation();
}

Eigen::Matrix3d StereoRig::RelativeRotation() const { return RelativeRotationOf(left, right); }

Eigen::Vector3d StereoRig::RelativeTranslation() const {
  return RelativeTranslationOf(left, right);
}

double StereoRig::Baseline() const { return (right.Center() - left.Center()).norm(); }

}  // namespace swarmtrack
