#pragma once

#include "core/geometry/protocol_rig.h"
#include "core/geometry/stereo_rig.h"

namespace swarmtrack {

// The protocol rig with lens distortion on both cameras, for tests.
inline StereoRig MakeDistortedProtocolRig() {
  StereoRig rig = MakeProtocolRig();
  rig.left.dist << -0.35, 0.12, 0.0015, -0.001, -0.02;
  rig.right.dist << 0.22, -0.05, -0.0007, 0.0012, 0.01;
  rig.right.K(0, 0) = 1580.0;
  rig.right.K(1, 1) = 1590.0;
  rig.right.K(0, 2) = 402.0;
  rig.UpdateFundamental();
  return rig;
}

}  // namespace swarmtrack
