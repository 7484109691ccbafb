#pragma once

#include "core/geometry/stereo_rig.h"

namespace swarmtrack {

// The two-camera rig of docs/benchmark-protocol.md ("Cameras"): 800x800 px,
// f = 1600 px, principal point (399.5, 399.5), no distortion, centres 3.0 m
// from (0.5, 0.5, 0.5) at elevation 20 deg and azimuths -30 (left) / +30
// (right) deg about z measured from -y, looking at the cube centre, up +z.
StereoRig MakeProtocolRig();

}  // namespace swarmtrack
