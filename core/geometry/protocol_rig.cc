#include "core/geometry/protocol_rig.h"

#include <Eigen/Core>

#include <cmath>

namespace swarmtrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d ProtocolCameraCenter(double azimuth_deg, double elevation_deg) {
  const double azimuth = azimuth_deg * kPi / 180.0;
  const double elevation = elevation_deg * kPi / 180.0;
  // Azimuth rotates the -y direction about +z.
  const Eigen::Vector3d direction(std::cos(elevation) * std::sin(azimuth),
                                  -std::cos(elevation) * std::cos(azimuth), std::sin(elevation));
  return Eigen::Vector3d::Constant(0.5) + 3.0 * direction;
}

}  // namespace

StereoRig MakeProtocolRig() {
  const Eigen::Vector3d target = Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector2d principal_point(399.5, 399.5);
  StereoRig rig;
  rig.units = "m";
  rig.left = Camera::LookAt("left", 800, 800, 1600.0, principal_point,
                            ProtocolCameraCenter(-30.0, 20.0), target, up);
  rig.right = Camera::LookAt("right", 800, 800, 1600.0, principal_point,
                             ProtocolCameraCenter(30.0, 20.0), target, up);
  rig.UpdateFundamental();
  return rig;
}

}  // namespace swarmtrack
